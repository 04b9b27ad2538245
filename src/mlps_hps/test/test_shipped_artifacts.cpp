// Every shipped HPS policy (artifacts/hps/<name>/) against the experiment it was trained with
// (kExperimentOf below; the artifact names are the experiment files' names before config/hps/ was
// split into folders): its metadata must match the skills that file loads today (names,
// kinds, z dims, bounds, durations; a retrained skill changes its bounds, and hps_node would then
// refuse the artifact), and it must still solve its course in-process, as hps_eval measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "mlps_hps/artifact.h"
#include "mlps_hps/experiment.h"
#include "mlps_hps/tpamdp.h"
#include "mlps_hps/trainer.h"
#include "test_helpers.h"

namespace fs = std::filesystem;

namespace mlps_hps {
namespace {

const fs::path kRoot = test::kRepoRoot;

// config/hps/<file> of each shipped policy.
const std::map<std::string, std::string> kExperimentOf = {
    {"gripper_make_coffee_scripted_layout1", "gripper_make_coffee_scripted/layout1.yaml"},
    {"gripper_make_coffee_learned_layout3", "gripper_make_coffee_learned/layout3.yaml"},
    {"point_course_10b3c_learned_epsgreedy_h20", "point_10b3c/epsgreedy_h20.yaml"},
    {"point_course_10b3c_one_coin_learned_epsgreedy_h20_g90", "point_10b3c_one_coin/base.yaml"},
    {"point_course_10b3c_scripted", "point_10b3c_scripted/base.yaml"},
    {"point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle",
     "point_15b4c_one_coin_gentle/base.yaml"},
    {"point_course_2b_learned", "point_2b/learned.yaml"},
    {"point_course_2b_learned_ros", "point_2b/learned.yaml"},  // through the ROS path
};

std::vector<fs::path> shippedArtifacts() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kRoot / "artifacts" / "hps"))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedHpsArtifacts, MatchTheirExperimentAndSolveTheirCourse) {
  torch::set_num_threads(1);
  const std::vector<fs::path> dirs = shippedArtifacts();
  ASSERT_GE(dirs.size(), 8u);
  for (const fs::path& dir : dirs) {
    const std::string name = dir.filename().string();
    SCOPED_TRACE(name);
    ASSERT_TRUE(kExperimentOf.count(name)) << "no experiment file named for " << name;
    const fs::path config = kRoot / "config" / "hps" / kExperimentOf.at(name);
    ASSERT_TRUE(fs::exists(config)) << "no experiment file " << config;
    ExperimentRun run = openExperiment(config.string());  // as hps_eval opens it
    const Experiment& e = run.experiment;
    auto& tp = run.tpamdp;
    const ArtifactMeta meta = readArtifactMeta(dir.string());
    EXPECT_EQ(meta.algorithm, e.algorithm);
    EXPECT_NO_THROW(checkArtifact(meta, e.tpamdp.state, tp->stateDim(), tp->skills().infos()));
    auto agent = loadArtifact(dir.string(), run);
    // hps_eval's 20 episodes and seeds (the measure) and its target 0.9. The 15b-4c
    // policy scored 0.95 on them and the others 1.0 (artifacts/hps/README.md); 10 episodes
    // would put the 15b-4c one exactly on the threshold (0.9).
    const EvalResult r = evaluate(*tp, *agent, run.task, 20, 12345, false);
    EXPECT_GE(r.success_rate, 0.9);
    EXPECT_LE(r.mean_decisions, e.tpamdp.max_decisions);
  }
}

}  // namespace
}  // namespace mlps_hps
