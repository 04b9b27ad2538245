// The ceiling of the make-coffee experiments over scripted skills: the right skill for the
// current subtask (read from the state's subtask one-hot) with the right z (from the layout the
// family's seed drew) must make coffee in the five calls of the high-level horizon. If this
// fails, no high-level policy can succeed with these skills.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "mlps_hps/experiment.h"
#include "mlps_sim/families/coffee_smooth.h"
#include "mlps_sim/families/make_coffee.h"

namespace mlps_hps {
namespace {

const std::string kFile = std::string(MLPS_HPS_FIXTURES) +
                          "/../../../../config/hps/gripper_make_coffee_scripted/base.yaml";

// z in [-1, 1]^2 of the scripted coffee skills: target = center + z * half_range, with the
// controllers' default ranges (those of config/families/coffee_{push,button,pull}.yaml).
std::vector<double> unit(const Eigen::Vector2d& p, const Eigen::Vector2d& center,
                         const Eigen::Vector2d& half) {
  const Eigen::Vector2d u = (p - center).cwiseQuotient(half);
  return {u.x(), u.y()};
}

struct CoffeeOracleRun {
  bool success = false;
  int subtasks = 0, decisions = 0;
  double ret = 0.0;
  std::string log;
};

CoffeeOracleRun runCoffeeOracle(std::uint64_t layout_seed, bool shuffle) {
  torch::set_num_threads(1);
  Experiment e = loadExperiment(kFile);
  e.family_config["seed"] = layout_seed;
  e.family_config["shuffle_order"] = shuffle;
  auto tp = makeTpamdp(e);
  const auto& fam = dynamic_cast<const mlps_sim::MakeCoffeeFamily&>(tp->env().family());
  const mlps_sim::MakeCoffeeSetup& setup = fam.setup();
  const auto& labels = mlps_sim::MakeCoffeeFamily::subtaskLabels();
  std::vector<double> s = tp->reset(experimentTask(e, fam), 7);
  CoffeeOracleRun out;
  HighLevelStep h;
  while (!tp->done()) {
    // State: hand (3), mug (3), subtask one-hot over `labels`, subtasks_done, decisions; the
    // skills are listed in the labels' order.
    int k = 0;
    for (int i = 1; i < static_cast<int>(labels.size()); ++i)
      if (s.at(6 + i) > s.at(6 + k)) k = i;
    std::vector<double> z;
    if (labels[k] == "push") z = unit(setup.push_goal, {0.0, 0.745}, {0.1, 0.045});
    if (labels[k] == "button") z = unit(setup.push_goal, {0.0, 0.67}, {0.1, 0.09});
    if (labels[k] == "pull") z = unit(setup.pull_goal, {0.0, 0.60}, {0.1, 0.05});
    h = tp->step(k, z);
    out.ret += h.reward;
    s = h.state;
    char line[200];
    std::snprintf(line, sizeof line, "  %s: reward %.0f, %d low steps, subtasks %d, %s\n",
                  labels[k].c_str(), h.reward, h.low_steps, h.subtasks_completed, h.reason.c_str());
    out.log += line;
  }
  out.success = h.success;
  out.subtasks = h.subtasks_completed;
  out.decisions = tp->decisions();
  return out;
}

TEST(CoffeeOracle, RightSkillAndZPerSubtaskMakesCoffeeInFiveCalls) {
  for (std::uint64_t seed : {0u, 1u, 2u, 3u, 4u}) {
    for (bool shuffle : {false, true}) {
      CoffeeOracleRun r = runCoffeeOracle(seed, shuffle);
      if (std::getenv("MLPS_ORACLE_LOG")) std::printf("seed %lu\n%s", seed, r.log.c_str());
      EXPECT_TRUE(r.success) << "layout seed " << seed << (shuffle ? " shuffled" : "") << ": "
                             << r.subtasks << " subtasks\n"
                             << r.log;
      EXPECT_EQ(r.decisions, 5) << r.log;
      EXPECT_DOUBLE_EQ(r.ret, 5 * 5.0 + 100.0) << r.log;
    }
  }
}

// coffee_smooth: push (even subtasks) and pull (odd) to the family's 12 fixed targets, one call
// each, in the 12 calls of the horizon: the ceiling of the smoothness experiment.
TEST(CoffeeOracle, PushAndPullToEachTargetSolveCoffeeSmoothInTwelveCalls) {
  torch::set_num_threads(1);
  const std::string file = std::string(MLPS_HPS_FIXTURES) +
                           "/../../../../config/hps/gripper_coffee_smooth_scripted/base.yaml";
  Experiment e = loadExperiment(file);
  auto tp = makeTpamdp(e);
  const auto& fam = dynamic_cast<const mlps_sim::CoffeeSmoothFamily&>(tp->env().family());
  tp->reset(experimentTask(e, fam), 7);
  double ret = 0;
  std::string log;
  HighLevelStep h;
  for (int i = 0; !tp->done(); ++i) {
    const bool push = i % 2 == 0;
    const Eigen::Vector3d t = fam.target(i);
    const std::vector<double> z = push ? unit(t.head<2>(), {0.0, 0.745}, {0.1, 0.045})
                                       : unit(t.head<2>(), {0.0, 0.60}, {0.1, 0.05});
    h = tp->step(push ? 0 : 1, z);
    ret += h.reward;
    char line[200];
    std::snprintf(line, sizeof line, "  %d %s to (%.3f, %.3f): reward %.0f, subtasks %d, %s\n", i,
                  push ? "push" : "pull", t.x(), t.y(), h.reward, h.subtasks_completed,
                  h.reason.c_str());
    log += line;
  }
  if (std::getenv("MLPS_ORACLE_LOG")) std::printf("coffee_smooth\n%s", log.c_str());
  EXPECT_TRUE(h.success) << h.subtasks_completed << " subtasks\n" << log;
  EXPECT_EQ(tp->decisions(), 12) << log;
  EXPECT_DOUBLE_EQ(ret, 12 * 5.0 + 100.0) << log;
}

}  // namespace
}  // namespace mlps_hps
