// skills.ros_call_overhead_ratio and skills.calls_per_s against a running graph
// (bench/skills_ros.sh starts roscore, a lockstep sim_node and skill_server serving a 2 x 300
// synthetic artifact):
//   skills_ros_client <action server> <sim ns> <sim config> <artifact dir> [name suffix]
// (the suffix, e.g. _nodelet, is appended to every BENCH name: bench/skills_ros.sh runs the
// client once per graph).
// Ratio = wall time of a 300-step call through ROS / the same 300 steps in-process (same
// artifact, same env, SkillRun), medians of 21 interleaved repetitions (_best: the fastest of
// each); target <= 2.0. calls_per_s: back-to-back 5-step calls.
#include <actionlib/client/simple_action_client.h>
#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/ResetEnv.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "mlps_sim/sim_config.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/skill_runner.h"

using Clock = std::chrono::steady_clock;
using Client = actionlib::SimpleActionClient<mlps_msgs::ExecuteSkillAction>;

namespace {

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Sim time only moves when the sim steps: every deadline here is wall-clock.
bool waitResult(Client& c, double wall_s) {
  const auto t0 = Clock::now();
  while (seconds(t0) < wall_s && ros::ok())
    if (c.waitForResult(ros::Duration(0.05))) return true;
  return false;
}

std::vector<double> z;  // zeros of the skill's z dim

bool call(Client& c, int steps) {
  mlps_msgs::ExecuteSkillGoal g;
  g.z = z;
  g.max_steps = static_cast<std::uint32_t>(steps);
  c.sendGoal(g);
  if (!waitResult(c, 60.0)) return false;
  const auto r = c.getResult();
  return r && r->outcome == mlps_msgs::ExecuteSkillResult::TIMED_OUT &&
         r->steps == static_cast<unsigned>(steps);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "skills_ros_client", ros::init_options::AnonymousName);
  if (argc < 5) {
    std::fprintf(
        stderr,
        "usage: skills_ros_client <action server> <sim ns> <sim config> <artifact> [suffix]\n");
    return 2;
  }
  const std::string server = argv[1], sim = argv[2], config = argv[3], artifact = argv[4];
  const char* sfx = argc > 5 ? argv[5] : "";
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::NodeHandle nh;
  auto reset = nh.serviceClient<mlps_msgs::ResetEnv>(sim + "/reset");
  mlps_msgs::ResetEnv srv;
  if (!reset.waitForExistence(ros::Duration(60)) || !reset.call(srv)) return 1;
  // The action client waits for a valid time, i.e. a /clock message: sim_node publishes one per
  // step or reset (not latched), so reset until one has reached us.
  for (const auto t0 = Clock::now(); !ros::Time::isValid(); ros::WallDuration(0.05).sleep()) {
    if (seconds(t0) > 60 || !reset.call(srv)) {
      std::fprintf(stderr, "skills_ros_client: no /clock from %s\n", sim.c_str());
      return 1;
    }
  }
  mlps_skills::LearnedSkill skill({"", artifact, 0, true, 0});
  z.assign(skill.info().z_dim, 0.0);
  Client c(server, false);
  for (const auto t0 = Clock::now(); !c.waitForServer(ros::Duration(0.1));) {
    if (seconds(t0) > 60) {
      std::fprintf(stderr, "skills_ros_client: no action server %s\n", server.c_str());
      return 1;
    }
  }
  const int steps = 300, reps = 21;
  for (int i = 0; i < 3; ++i)
    if (!call(c, steps)) {
      std::fprintf(
          stderr, "skills_ros_client: warm-up call failed (not TIMED_OUT after %d steps)\n", steps);
      return 1;
    }
  auto cfg = mlps_sim::loadSimConfigFile(config);
  cfg.family_config["horizon"] = 1000000;
  auto env = mlps_sim::makeSimEnv(cfg);
  env->reset(mlps_sim::initialTaskParams(cfg, env->family()), cfg.seed);
  skill.bind(env->layout());
  mlps_skills::CheckedGoal g;
  g.ok = true;
  g.k = 0;
  g.z = z;
  g.max_steps = steps;
  mlps_skills::runInProcess(*env, skill, g);  // warm-up
  // Interleaved, so that both sides see the same load (the machine is shared); medians (and the
  // best of each, the least disturbed) rather than means, which one descheduling can dominate.
  std::vector<double> ros_t, local_t;
  for (int i = 0; i < reps; ++i) {
    auto t0 = Clock::now();
    if (!call(c, steps)) return 1;
    ros_t.push_back(seconds(t0));
    t0 = Clock::now();
    mlps_skills::runInProcess(*env, skill, g);
    local_t.push_back(seconds(t0));
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double ros_s = median(ros_t), local_s = median(local_t);
  const double ros_best = *std::min_element(ros_t.begin(), ros_t.end());
  const double local_best = *std::min_element(local_t.begin(), local_t.end());

  const int short_calls = 200;
  const auto t0 = Clock::now();
  for (int i = 0; i < short_calls; ++i)
    if (!call(c, 5)) return 1;
  const double cps = short_calls / seconds(t0);
  std::printf("BENCH skills.ros_call_300_steps_ms%s %.2f ms\n", sfx, ros_s * 1e3);
  std::printf("BENCH skills.inprocess_300_steps_ms%s %.2f ms\n", sfx, local_s * 1e3);
  std::printf("BENCH skills.ros_call_overhead_ratio%s %.2f x\n", sfx, ros_s / local_s);
  std::printf("BENCH skills.ros_call_overhead_ratio_best%s %.2f x\n", sfx, ros_best / local_best);
  std::printf("BENCH skills.calls_per_s%s %.1f calls/s\n", sfx, cps);
  return 0;
}
