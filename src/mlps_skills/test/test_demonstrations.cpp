// mlps.demonstrations: scripted episodes seeded into the RL replay (learning/demonstrations.h).
#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>

#include <string>

#include "mlps_skills/learning/demonstrations.h"
#include "mlps_skills/learning/mlps_trainer.h"
#include "mlps_skills/mlps_config.h"
#include "repo_root.h"

namespace mlps_skills {
namespace {

SkillTrainConfig coffeeConfig(const std::string& skill) {
  return readSkillTrainConfig((test::kRepoRoot / "config" / "skills" / (skill + ".yaml")).string(),
                              "fast+demos");
}

std::unique_ptr<mlps_sim::Env> envOf(const SkillTrainConfig& c) {
  return mlps_sim::makeEnv(c.robot, mlps_sim::ConfigReader(c.robot_config, "robot"), c.family,
                           mlps_sim::ConfigReader(c.family_config, "family"));
}

std::string failureOf(const std::string& yaml) {
  try {
    readDemonstrationConfig(mlps_sim::ConfigReader::fromString(yaml, "mlps.demonstrations"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Demonstrations, BadSectionsAreRefusedNamingTheKey) {
  EXPECT_NE(failureOf("{episodes: 2}").find("controller"), std::string::npos);
  EXPECT_NE(failureOf("{episodes: 2, typo: 1, controller: {name: d, controller: coffee_push}}")
                .find("typo"),
            std::string::npos);
  EXPECT_NE(failureOf("{episodes: 2, controller: {name: d, controller: no_such}}").find("no_such"),
            std::string::npos);
  EXPECT_NE(failureOf("{task_params: [-1]}").find("task_params"), std::string::npos);
  EXPECT_EQ(failureOf("{}"), "");  // absent: none, the paper's setting
}

TEST(Demonstrations, TaskParamsMustMatchTheFamilyAndTheController) {
  SkillTrainConfig c = coffeeConfig("coffee_push");
  auto env = envOf(c);
  DemonstrationConfig d = c.mlps.demonstrations;
  d.task_params = {0, 5};  // coffee_push has two hidden parameters
  EXPECT_THROW(makeDemonstrator(d, *env), std::invalid_argument);
  d.task_params = {0};  // the controller takes z_dim 2
  EXPECT_THROW(makeDemonstrator(d, *env), std::invalid_argument);
}

// The teacher must solve what it demonstrates, or the replay only adds more loitering.
TEST(Demonstrations, TheCoffeeDemonstratorsSolveTheirFamiliesTasks) {
  for (const std::string skill : {"coffee_push", "coffee_pull", "coffee_button"}) {
    SkillTrainConfig c = coffeeConfig(skill);
    auto env = envOf(c);
    const DemonstrationConfig& d = c.mlps.demonstrations;
    auto demo = makeDemonstrator(d, *env);
    mlps_sim::Rng rng(11);
    std::mt19937_64 noise(3);
    int solved = 0;
    const int n = 20;
    std::string failed;
    for (int i = 0; i < n; ++i) {
      const mlps_sim::TaskParams p = env->family().sample(rng);
      Episode e = demonstrate(*env, p, 100 + i, *demo, d, 1.0, noise, {});
      solved += e.success ? 1 : 0;
      for (float a : e.action) ASSERT_LE(std::abs(a), 1.0f);
      ASSERT_EQ(e.obs.size(), static_cast<size_t>(e.steps) * env->layout().size());
      if (!e.success) failed += " " + std::to_string(i) + " (" + e.reason + ")";
    }
    // Measured at the committed settings: push 19, pull 20, button 20 of 20 (push 12 and pull 16
    // with action_noise 0.2; push 13 without carry_lift, the mug slipping from the grip).
    EXPECT_GE(solved, 18) << skill << ": " << solved << " of " << n
                          << " demonstrations solved; failed:" << failed;
  }
}

TEST(Demonstrations, ProfilesComposeInOrder) {
  const SkillTrainConfig c = coffeeConfig("coffee_push");
  EXPECT_EQ(c.mlps.demonstrations.episodes, 4);
  EXPECT_EQ(c.mlps.iterations, 300);  // from `fast`
  EXPECT_EQ(c.mlps.hidden, std::vector<int>({128, 128}));
  const std::string file = (test::kRepoRoot / "config" / "skills" / "coffee_push.yaml").string();
  EXPECT_EQ(readSkillTrainConfig(file, "fast").mlps.demonstrations.episodes, 0);
  try {
    readSkillTrainConfig(file, "fast+nope");
    FAIL() << "an unknown profile in a+b was accepted";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
  }
}

// The demonstrations add to the RL replay only: the policy's own collection (the env-step
// budget) is the same as without them, and they are counted apart.
TEST(Demonstrations, SeededBesideThePolicysOwnCollection) {
  auto small = [](SkillTrainConfig c) {
    applyMlpsOverrides(c, {"train_tasks=2", "meta_batch=2", "tasks_per_iteration=1",
                           "initial_steps=100", "demonstrations.episodes=1"});
    return c;
  };
  SkillTrainConfig with = small(coffeeConfig("coffee_push"));
  SkillTrainConfig without = with;
  applyMlpsOverrides(without, {"demonstrations.episodes=0"});
  MlpsTrainer a(with), b(without);
  a.initialize();
  b.initialize();
  EXPECT_EQ(a.envSteps(), b.envSteps());
  EXPECT_EQ(a.demonstrations().episodes, 2);
  EXPECT_EQ(a.demonstrations().env_steps, 2 * a.horizon());  // run to the horizon
  EXPECT_EQ(b.demonstrations().episodes, 0);
}

// The cloning term pulls the actor's mean action to the demonstrated one; without it the same
// updates leave it where SAC puts it.
TEST(Demonstrations, BehaviourCloningPullsTheMeanActionToTheDemonstration) {
  auto meanError = [](double weight) {
    torch::manual_seed(0);
    SacConfig cfg;
    cfg.hidden = {32, 32};
    Sac sac(3, 2, 0, cfg);
    SacBatch b;
    b.obs = torch::randn({64, 3});
    b.action = torch::rand({64, 2}) * 2 - 1;
    b.reward = torch::zeros({64, 1});
    b.next_obs = torch::randn({64, 3});
    b.terminal = torch::zeros({64, 1});
    BehaviourCloning bc;
    bc.obs = torch::randn({64, 3});
    bc.action = torch::full({64, 2}, 0.8f);
    bc.weight = weight;
    bc.q_filter = false;  // Q is flat here: the filter would keep about half the rows
    SacStats st;
    for (int i = 0; i < 200; ++i) st = sac.update(b, {}, {}, nullptr, weight > 0 ? &bc : nullptr);
    torch::NoGradGuard ng;
    at::Generator gen = at::detail::createCPUGenerator(0);
    const torch::Tensor a = sac.actor->forward(bc.obs, torch::Tensor(), true, gen).action;
    return (a - bc.action).abs().mean().item<double>();
  };
  const double without = meanError(0.0), with = meanError(10.0);
  // Measured: 0.14 with cloning, 0.79 without (the mean action stays near 0).
  EXPECT_LT(with, 0.2) << "cloned mean action still " << with << " from the demonstrations";
  EXPECT_GT(without, 3 * with) << "without cloning " << without << ", with " << with;
}

TEST(Demonstrations, BehaviourCloningNeedsOneThreadAndDemonstrations) {
  SacConfig cfg;
  cfg.hidden = {8};
  cfg.threads = 2;
  Sac sac(3, 2, 0, cfg);
  SacBatch b{torch::zeros({4, 3}), torch::zeros({4, 2}), torch::zeros({4, 1}), torch::zeros({4, 3}),
             torch::zeros({4, 1})};
  BehaviourCloning bc{torch::zeros({4, 3}), torch::zeros({4, 2}), torch::Tensor(), 1.0, true};
  EXPECT_THROW(sac.update(b, {}, {}, nullptr, &bc), std::invalid_argument);
  EXPECT_NE(failureOf("{bc_weight: 1}").find("bc_weight"), std::string::npos);
}

}  // namespace
}  // namespace mlps_skills
