// Simulator throughput: for each {robot, family} entry, env steps per second through Env::step
// and its overhead over a raw control step (ctrl copy + frameSkip mj_step) on the same compiled
// model. The two are interleaved step by step from the identical state (the raw mjData is a copy
// of the env's before each step), so they do the same physics under the same machine load; the
// ratio is of the per-step medians, robust to other processes on a shared machine. Prints
//   BENCH sim.<robot>.env_steps_per_s <v> steps/s
//   BENCH sim.<robot>.raw_steps_per_s <v> steps/s
//   BENCH sim.<robot>.overhead_ratio <v> ratio      (target <= 1.10)
// and the Ant's median step time on the 10b-3c course over an open plane (the `forward` family):
// as shipped (collision culling + the floor plane + merged static boxes), without merging,
// without the floor plane either (floor boxes only), and without any of them:
//   BENCH sim.ant.course_step_time_over_plane <v> ratio   (target <= 1.3)
//   BENCH sim.ant.course_unmerged_step_time_over_plane <v> ratio
//   BENCH sim.ant.course_box_floor_step_time_over_plane <v> ratio
//   BENCH sim.ant.course_unculled_step_time_over_plane <v> ratio
// Not a test: it never fails on a slow figure.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_sim/mujoco_handles.h"

namespace {

using Clock = std::chrono::steady_clock;

struct BenchCase {
  const char* label;  // names the BENCH lines
  const char* robot;
  const char* family;
  const char* family_yaml;
  const char* robot_yaml = "{}";
  double culling_margin = mlps_sim::CollisionCulling::kDefaultMargin;  // <= 0: off
};

// The paper's 10b-3c (config/families/course_10b3c_one_coin.yaml) for the Ant's course cost.
constexpr const char* kCourse10b3c =
    "{families: [goal, bridge, gather_one_coin], n_barriers: 10, seed: 0, reward: sparse}";

constexpr const char* kUnmerged = "{merge_static_boxes: false}";
constexpr const char* kBoxFloor = "{floor_plane: false, merge_static_boxes: false}";

// Extend here (one line per robot or scene).
const BenchCase kCases[] = {
    {"ant", "ant", "goal", "{}"},
    {"point", "point", "goal", "{}"},
    {"gripper", "gripper", "coffee_push", "{}"},
    {"ant_plane", "ant", "forward", "{}"},
    {"ant_course", "ant", "course", kCourse10b3c},
    {"ant_course_unmerged", "ant", "course", kCourse10b3c, kUnmerged},
    {"ant_course_box_floor", "ant", "course", kCourse10b3c, kBoxFloor},
    {"ant_course_unculled", "ant", "course", kCourse10b3c, kBoxFloor, 0.0},
};

constexpr double kSecondsPerCase = 2.0;

// A smooth open-loop action: keeps the ant moving (contacts change) without flipping it.
void actionAt(int t, int dim, std::vector<double>& a) {
  for (int i = 0; i < dim; ++i) a[i] = 0.3 * std::sin(0.2 * t + 1.3 * i);
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Returns the median env step time (s).
double run(const BenchCase& c) {
  auto env =
      mlps_sim::makeEnv(c.robot, mlps_sim::ConfigReader::fromString(c.robot_yaml, "robot"),
                        c.family, mlps_sim::ConfigReader::fromString(c.family_yaml, "family"));
  env->setCollisionCullingMargin(c.culling_margin);
  std::uint64_t seed = 1;
  env->resetSampled(seed);
  // Resets keep the task, so that the compiled model (and the raw mjData for it) stays the same.
  const mlps_sim::TaskParams params = env->params();
  const mjModel* m = env->model();
  mlps_sim::DataPtr raw = mlps_sim::makeData(m);
  const int skip = env->robot().frameSkip();
  const int dim = env->actionDim();
  std::vector<double> a(dim), env_t, raw_t;
  double total = 0.0;
  for (int t = 0; total < kSecondsPerCase; ++t) {
    if (env->done()) {
      env->reset(params, ++seed);
      if (env->model() != m) throw std::logic_error("bench_sim: the compiled model changed");
    }
    actionAt(t, dim, a);
    mj_copyData(raw.get(), m, env->data());
    auto raw_step = [&] {
      auto t0 = Clock::now();
      for (int i = 0; i < m->nu && i < dim; ++i) raw->ctrl[i] = a[i];
      for (int s = 0; s < skip; ++s) mj_step(m, raw.get());
      raw_t.push_back(seconds(t0, Clock::now()));
    };
    auto env_step = [&] {
      auto t0 = Clock::now();
      env->step(a);
      env_t.push_back(seconds(t0, Clock::now()));
    };
    // Alternate which goes first, so that neither gets the warmer caches.
    if (t % 2) {
      raw_step();
      env_step();
    } else {
      env_step();
      raw_step();
    }
    total += raw_t.back() + env_t.back();
  }
  const double env_sum = std::accumulate(env_t.begin(), env_t.end(), 0.0);
  const double raw_sum = std::accumulate(raw_t.begin(), raw_t.end(), 0.0);
  std::printf("BENCH sim.%s.env_steps_per_s %.0f steps/s\n", c.label, env_t.size() / env_sum);
  std::printf("BENCH sim.%s.raw_steps_per_s %.0f steps/s\n", c.label, raw_t.size() / raw_sum);
  std::printf("BENCH sim.%s.overhead_ratio %.3f ratio\n", c.label, median(env_t) / median(raw_t));
  std::fflush(stdout);
  return median(env_t);
}

}  // namespace

// bench_sim [LABEL...]: only the named cases (for a profiler); the ratios need all of them.
int main(int argc, char** argv) {
  const std::vector<std::string> only(argv + 1, argv + argc);
  std::map<std::string, double> step_time;
  for (const auto& c : kCases) {
    if (only.empty() || std::find(only.begin(), only.end(), c.label) != only.end())
      step_time[c.label] = run(c);
  }
  if (!only.empty()) return 0;
  // The Ant's cost of a corridor course against an open plane (issue target <= 1.3).
  std::printf("BENCH sim.ant.course_step_time_over_plane %.3f ratio\n",
              step_time["ant_course"] / step_time["ant_plane"]);
  // Unmerged static boxes (robot merge_static_boxes: false), also floor boxes only (floor_plane:
  // false), and none of the three (collision_culling.h, merged_boxes.h): what each saves.
  std::printf("BENCH sim.ant.course_unmerged_step_time_over_plane %.3f ratio\n",
              step_time["ant_course_unmerged"] / step_time["ant_plane"]);
  std::printf("BENCH sim.ant.course_box_floor_step_time_over_plane %.3f ratio\n",
              step_time["ant_course_box_floor"] / step_time["ant_plane"]);
  std::printf("BENCH sim.ant.course_unculled_step_time_over_plane %.3f ratio\n",
              step_time["ant_course_unculled"] / step_time["ant_plane"]);
  return 0;
}
