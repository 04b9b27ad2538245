// The ceiling of the scripted-skill course experiments: the right skill with the right z for the
// current barrier (read from the course family's hidden parameters) must solve the course within
// the high-level horizon. If this fails, no high-level policy can succeed with these skills.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "mlps_hps/experiment.h"
#include "mlps_sim/families/course.h"

namespace mlps_hps {
namespace {

const std::string kConfigDir = std::string(MLPS_HPS_FIXTURES) + "/../../../../config/hps/";

// (k, z in [-1, 1]) for a barrier: skill order doorway, bridge, gather, box as in the configs;
// the scripted skills map z to door x = 10 z, wind = 3 z, coin x = 4.5 z.
std::pair<int, std::vector<double>> oracle(const mlps_sim::CourseBarrierSpec& b) {
  if (b.family == "goal") return {0, {b.params[0] / 10.0}};
  if (b.family == "bridge") return {1, {b.params[0] / 3.0}};
  if (b.family == "gather") return {2, {b.params[0] / 4.5, b.params[1] / 4.5}};
  if (b.family == "box") return {3, {}};
  throw std::logic_error("no oracle for barrier family " + b.family);
}

struct OracleRun {
  bool success = false;
  int barriers = 0, decisions = 0;
  double ret = 0.0;
  std::string log;
};

OracleRun runOracle(const std::string& file, std::uint64_t seed) {
  torch::set_num_threads(1);
  Experiment e = loadExperiment(kConfigDir + file);
  auto tp = makeTpamdp(e);
  const auto& course = dynamic_cast<const mlps_sim::CourseFamily&>(tp->env().family());
  auto s = tp->reset(experimentTask(e, course), seed);
  OracleRun out;
  HighLevelStep h;
  while (!tp->done()) {
    const auto& b = course.barriers().at(static_cast<std::size_t>(s[2]));
    auto [k, z] = oracle(b);
    h = tp->step(k, z);
    out.ret += h.reward;
    s = h.state;
    char line[256];
    std::string params;
    for (double p : b.params) params += (params.empty() ? "" : ", ") + std::to_string(p);
    std::snprintf(line, sizeof line,
                  "  %s (%s) k %d: reward %.0f, %d low steps, barriers %d, x %.2f, y %.2f, %s\n",
                  b.family.c_str(), params.c_str(), k, h.reward, h.low_steps, h.subtasks_completed,
                  s[0], s[1], h.reason.c_str());
    out.log += line;
  }
  out.success = h.success;
  out.barriers = h.subtasks_completed;
  out.decisions = tp->decisions();
  return out;
}

TEST(CourseOracle, RightSkillAndZPerBarrierSolves10b3cInTenDecisions) {
  for (std::uint64_t seed : {0u, 1u}) {
    OracleRun r = runOracle("point_10b3c_scripted/base.yaml", seed);
    if (std::getenv("MLPS_ORACLE_LOG")) std::printf("%s", r.log.c_str());
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.barriers << " barriers\n" << r.log;
    EXPECT_EQ(r.decisions, 10) << r.log;
    EXPECT_DOUBLE_EQ(r.ret, 10 * 5.0 + 100.0) << r.log;
  }
}

TEST(CourseOracle, RightSkillAndZPerBarrierSolves15b4cInFifteenDecisions) {
  OracleRun r = runOracle("point_15b4c/scripted.yaml", 0);
  if (std::getenv("MLPS_ORACLE_LOG")) std::printf("%s", r.log.c_str());
  EXPECT_TRUE(r.success) << r.barriers << " barriers\n" << r.log;
  EXPECT_EQ(r.decisions, 15) << r.log;
  EXPECT_DOUBLE_EQ(r.ret, 15 * 5.0 + 100.0) << r.log;
}

}  // namespace
}  // namespace mlps_hps
