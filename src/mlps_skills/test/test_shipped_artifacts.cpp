// The skill artifacts shipped under artifacts/point/ (see artifacts/README.md): each loads, matches
// the config it was trained from (robot, family, kind, z dim, encoder inputs, the env's observation
// layout and action dim), records its provenance, and acts with finite actions on a real
// observation. Catches an artifact left stale by a config or layout change.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/artifacts/artifact_tools.h"
#include "mlps_skills/mlps_config.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/skill_library.h"
#include "rank_correlation.h"
#include "repo_root.h"

namespace fs = std::filesystem;

namespace mlps_skills {
namespace {

// The robots whose skills ship (artifacts/<robot>/), and the prefix of their training configs in
// config/skills/ (<prefix><skill name>.yaml).
const std::vector<std::pair<std::string, std::string>> kShippedRobots = {{"point", "point_"},
                                                                         {"gripper", "coffee_"}};

std::vector<fs::path> shippedArtifacts(const std::string& robot) {
  std::vector<fs::path> out;
  const fs::path dir = test::kRepoRoot / "artifacts" / robot;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (fs::exists(e.path() / "skill.yaml")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> shippedArtifacts() { return shippedArtifacts("point"); }

TEST(ShippedArtifacts, EveryPointSkillOfThePaperIsShipped) {
  std::vector<std::string> names;
  for (const auto& d : shippedArtifacts()) names.push_back(d.filename().string());
  for (const char* want : {"goal", "goal_opml", "bridge", "gather", "box"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want << " missing";
}

// `skill_dir:=artifacts/point` alone holds several artifacts per skill name (goal, goal_600, ...):
// refused naming the folders; the README's skill_order (the skills make demo serves) loads.
TEST(ShippedArtifacts, TheWholeDirectoryIsRefusedNamingFoldersAndTheReadmeOrderServes) {
  const std::string dir = (test::kRepoRoot / "artifacts" / "point").string();
  try {
    loadArtifactLibrary(dir);
    FAIL() << "artifacts/point served several skills of one name";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'box' in folders box, box_gentle"), std::string::npos)
        << e.what();
  }
  const SkillLibrary lib = loadArtifactLibrary(dir, {"goal", "bridge", "gather", "box"});
  EXPECT_EQ(lib.names(), (std::vector<std::string>{"goal", "bridge", "gather", "box"}));
}

TEST(ShippedArtifacts, MatchTheirConfigsAndTheEnvAndAct) {
  int checked = 0;
  for (const auto& [robot, prefix] : kShippedRobots) {
    for (const fs::path& dir : shippedArtifacts(robot)) {
      SCOPED_TRACE(dir.string());
      ++checked;
      const Artifact a = loadArtifact(dir.string());
      EXPECT_EQ(a.meta.robot, robot);
      const fs::path cfg_file =
          test::kRepoRoot / "config" / "skills" / (prefix + a.meta.name + ".yaml");
      ASSERT_TRUE(fs::exists(cfg_file)) << cfg_file;
      const SkillTrainConfig cfg = readSkillTrainConfig(cfg_file.string(), "fast");
      EXPECT_EQ(a.meta.robot, cfg.robot);
      EXPECT_EQ(a.meta.family, cfg.family);
      EXPECT_EQ(a.meta.z_dim, cfg.mlps.latent_dim);
      EXPECT_EQ(a.meta.kind, cfg.mlps.latent_dim > 0 ? "parameterized" : "discrete");
      if (!cfg.mlps.policy_dims.empty()) {
        EXPECT_EQ(a.meta.policy_inputs, cfg.mlps.policy_dims);
      }
      // The course's HPS calls these skills at every barrier: none may read the course-wide
      // entries, whose values grow along a course and are never seen in single-family training.
      for (const char* course_wide : {"y_course", "barriers"}) {
        EXPECT_EQ(std::count(a.meta.policy_inputs.begin(), a.meta.policy_inputs.end(), course_wide),
                  0)
            << course_wide;
      }
      if (cfg.mlps.latent_dim > 0) {
        EXPECT_EQ(a.meta.encoder_inputs, cfg.mlps.encoder_dims);
        // OPML artifacts are the same config without the smoothness loss.
        const bool opml = dir.filename().string().find("_opml") != std::string::npos;
        ASSERT_TRUE(a.meta.hyperparameters["beta"]) << "beta not recorded";
        EXPECT_EQ(a.meta.hyperparameters["beta"].as<double>() == 0.0, opml || cfg.mlps.beta == 0.0);
      }
      // The env-side action scale in the weights is the one the training ran with.
      const YAML::Node scale = a.meta.hyperparameters["action_scale"];
      EXPECT_FLOAT_EQ(EigenTanhGaussianPolicy(a.weights).actionScale(),
                      scale ? scale.as<float>() : 1.0f);
      EXPECT_FALSE(a.meta.provenance.git_commit.empty());
      EXPECT_EQ(a.meta.provenance.metrics.count("meta_test_success"), 1u);

      auto env = mlps_sim::makeEnv(cfg.robot, mlps_sim::ConfigReader(cfg.robot_config, "robot"),
                                   cfg.family, mlps_sim::ConfigReader(cfg.family_config, "family"));
      mlps_sim::Rng rng(1);
      const std::vector<double> obs = env->reset(env->family().sample(rng), 1);
      EXPECT_EQ(a.meta.layout(), env->layout());
      EXPECT_EQ(a.meta.action_dim, env->actionDim());

      LearnedSkillConfig lc;
      lc.artifact = dir.string();
      LearnedSkill skill(lc);
      skill.bind(env->layout());
      std::vector<double> z(static_cast<size_t>(a.meta.z_dim));
      for (int k = 0; k < a.meta.z_dim; ++k) {
        z[k] = 0.5 * (a.meta.bounds.lower[k] + a.meta.bounds.upper[k]);
      }
      skill.begin(z);
      std::vector<double> action;
      skill.act(obs, action);
      ASSERT_EQ(static_cast<int>(action.size()), env->actionDim());
      for (double v : action) EXPECT_TRUE(std::isfinite(v) && std::abs(v) <= 1.0) << v;
    }
  }
  EXPECT_GE(checked, 12);
}

// mlps_eval's protocol on n unseen tasks of its default seed (12345), from the artifact alone.
MetaTestResult metaTestOnUnseenTasks(const Artifact& a, int n_tasks) {
  auto env = makeArtifactEnv(a.meta);
  const MlpsConfig m = artifactMlpsConfig(a.meta);
  EigenTanhGaussianPolicy policy(a.weights);
  const ArtifactEncoder enc = loadArtifactEncoder(a);
  const std::uint64_t seed = 12345;
  mlps_sim::Rng rng(seed);
  std::vector<mlps_sim::TaskParams> tasks;
  for (int i = 0; i < n_tasks; ++i) tasks.push_back(env->family().sample(rng));
  return metaTest(*env, policy, enc.net.get(), enc.spec, m.meta_test, tasks, seed,
                  a.meta.policyIndices());
}

// The paper's embedding claim as a check on a shipped skill: the posterior mean that the encoder
// infers from two context episodes of an unseen task orders the tasks by the hidden parameter
// (door position, coin position), and the skill then solves the task. mlps_eval's protocol and
// tasks
// (`mlps_eval --artifact artifacts/point/<dir> --tasks 20`), deterministic for an artifact.
void expectPosteriorOrdersAndSolves(const std::string& dir, int n_tasks, double min_rho,
                                    double min_success) {
  const Artifact a = loadArtifact((test::kRepoRoot / "artifacts" / "point" / dir).string());
  const MetaTestResult r = metaTestOnUnseenTasks(a, n_tasks);
  const double rho = test::bestDimSpearman(r);
  std::printf(
      "[ embedding ] shipped %s, %d unseen tasks: best z dim |Spearman(hidden parameter, z)| = "
      "%.2f, success %.2f\n",
      dir.c_str(), n_tasks, rho, r.success_rate);
  EXPECT_GE(rho, min_rho) << "the posterior z no longer orders the tasks";
  EXPECT_GE(r.success_rate, min_success) << "meta-test success of " << dir;
}

// The goal skill the course experiments and `make demo` use (300 iterations): measured 0.89 and
// 0.70 (the goal skill trained with the context's floor scaling gave 0.71 and 0.10).
TEST(ShippedArtifacts, GoalPosteriorOrdersTheDoorsOfUnseenTasksAndSolvesThem) {
  expectPosteriorOrdersAndSolves("goal", 20, 0.5, 0.5);
}

// The same run continued to 600 iterations meets issue 7's 90% target: measured 0.99 and 1.00.
TEST(ShippedArtifacts, Goal600MeetsTheNinetyPercentTarget) {
  expectPosteriorOrdersAndSolves("goal_600", 20, 0.9, 0.9);
}

// gather_one_coin continued to 900 iterations, that run's skill_best
// (docs/experiments/skills_point.sh gather_900): measured 0.99 and 1.00 on mlps_eval's 200 tasks of
// seeds 2 and 3; here on 50 tasks of the default seed 0.96, Spearman(coin1_x, z) 0.99.
TEST(ShippedArtifacts, GatherOneCoin900MeetsTheNinetyPercentTarget) {
  expectPosteriorOrdersAndSolves("gather_one_coin_900", 50, 0.9, 0.9);
}

// The box skill 15b-4c uses, trained at 3/4 force (action_scale 0.75), through the runtime the
// skill servers and HPS use (LearnedSkill): measured 0.975 on mlps_eval's 200 tasks; the box
// skill trained at full force 0.915.
TEST(ShippedArtifacts, BoxGentleCrossesTheGapAtThreeQuartersForce) {
  const std::string dir = (test::kRepoRoot / "artifacts" / "point" / "box_gentle").string();
  const Artifact a = loadArtifact(dir);
  EXPECT_FLOAT_EQ(EigenTanhGaussianPolicy(a.weights).actionScale(), 0.75f);
  auto env = makeArtifactEnv(a.meta);
  LearnedSkillConfig lc;
  lc.artifact = dir;
  LearnedSkill skill(lc);
  skill.bind(env->layout());
  mlps_sim::Rng rng(12345);
  const int episodes = 40;
  int successes = 0;
  std::vector<double> action;
  for (int ep = 0; ep < episodes; ++ep) {
    env->reset(env->family().sample(rng), 1000 + ep);
    skill.begin({});
    mlps_sim::StepResult r;
    do {
      skill.act(env->observation(), action);
      for (double v : action) ASSERT_LE(std::abs(v), 0.75 + 1e-6);
      r = env->step(action);
    } while (!r.done);
    successes += r.success ? 1 : 0;
  }
  std::printf("[ box ] shipped box_gentle: %d of %d episodes cross the gap\n", successes, episodes);
  EXPECT_GE(successes, 36) << "box_gentle success below 0.9";
}

// The coffee skills (artifacts/gripper/, shipped by scripts/ship_skill.py): each records its
// held-out evaluation (`mlps_eval --tasks 100 --seed 2`, at least 0.9: the target) and
// its training wall time, and still solves unseen tasks by mlps_eval's protocol here (10 tasks of
// another seed; at least 8, so one unlucky task does not fail it).
TEST(ShippedArtifacts, CoffeeSkillsRecordTheirHeldOutEvaluationAndSolveUnseenTasks) {
  torch::set_num_threads(1);  // as mlps_eval runs: one thread, the same floats on every machine
  for (const fs::path& dir : shippedArtifacts("gripper")) {
    SCOPED_TRACE(dir.string());
    const Artifact a = loadArtifact(dir.string());
    const auto& metrics = a.meta.provenance.metrics;
    ASSERT_EQ(metrics.count("heldout_success"), 1u) << "not shipped by scripts/ship_skill.py";
    EXPECT_GE(metrics.at("heldout_tasks"), 100);
    EXPECT_GE(metrics.at("heldout_success"), 0.9);
    EXPECT_GT(metrics.count("wall_seconds") ? metrics.at("wall_seconds") : 0.0, 0.0);
    EXPECT_EQ(a.meta.provenance.blas_core, "Haswell");

    const int n_tasks = 10;
    const MetaTestResult r = metaTestOnUnseenTasks(a, n_tasks);
    std::printf("[ coffee ] shipped %s: success %.2f on %d unseen tasks (shipped: %.3f on %g)\n",
                dir.filename().c_str(), r.success_rate, n_tasks, metrics.at("heldout_success"),
                metrics.at("heldout_tasks"));
    EXPECT_GE(r.success_rate, 0.8);
  }
}

}  // namespace
}  // namespace mlps_skills
