// skills.inference_us: one control step of a learned skill inside skill_server's core path
// (SkillRun::observe -> LearnedSkill::act -> the Eigen policy) at batch 1, for an actor of the
// paper's size (2 x 300 hidden, point-goal observation, z dim 2; target <= 10 us). Baseline in
// the same run: the bare EigenTanhGaussianPolicy::act on the same weights.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/synthetic_artifact.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/skill_runner.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int main() {
  YAML::Node empty(YAML::NodeType::Map);
  auto env = mlps_sim::makeEnv("point", mlps_sim::ConfigReader(empty, "robot"), "goal",
                               mlps_sim::ConfigReader(YAML::Clone(empty), "family"));
  env->resetSampled(0);
  std::string t = (fs::temp_directory_path() / "bench_skills_XXXXXX").string();
  const fs::path tmp = ::mkdtemp(&t[0]);
  mlps_skills::SyntheticArtifactSpec spec;
  spec.layout = env->layout();
  spec.action_dim = env->actionDim();
  spec.padding_hidden = 300 - 5;  // 1 + 2 z units + padding = 300 per layer
  spec.hidden_layers = 2;
  spec.duration = 1 << 30;
  spec.action_bias = {0.1, -0.1};
  mlps_skills::writeSyntheticArtifact((tmp / "a").string(), spec);
  mlps_skills::LearnedSkill skill({"", (tmp / "a").string(), 0, true, 0});
  const mlps_skills::Artifact art = mlps_skills::loadArtifact((tmp / "a").string());
  fs::remove_all(tmp);
  skill.bind(env->layout());

  mlps_skills::CheckedGoal goal;
  goal.ok = true;
  goal.k = 0;
  goal.z = {0.2, -0.3};
  goal.max_steps = 1 << 30;
  mlps_skills::SkillRun run(skill, goal, 1 << 30);
  run.start(env->observation(), false);
  mlps_skills::ObservedStep s;
  s.obs = env->observation();
  const int n = 200000;
  double sink = 0;
  for (int i = 0; i < 2000; ++i) run.observe(s);  // warm-up
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    s.obs[0] = 1e-6 * (i % 100);  // a changing input, as in closed loop
    run.observe(s);
    sink += run.action()[0];
  }
  const double server_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;

  mlps_skills::EigenTanhGaussianPolicy policy(art.weights);
  std::mt19937_64 rng(0);
  std::vector<float> obs(policy.obsDim(), 0.1f), z{0.2f, -0.3f};
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    obs[0] = 1e-6f * (i % 100);
    sink += policy.act(obs.data(), z.data(), true, rng)[0];
  }
  const double raw_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
  std::printf("BENCH skills.inference_us %.2f us\n", server_us);
  std::printf("BENCH skills.inference_raw_policy_us %.2f us\n", raw_us);
  return sink == 12345.678 ? 1 : 0;
}
