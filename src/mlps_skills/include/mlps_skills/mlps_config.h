// Configuration of an MLPS / SAC skill-training run: config/skills/<name>.yaml.
//   robot, family            registry names (mlps_sim)
//   robot_config, family_config  optional sections, inline maps or a path to a YAML file
//   name                     skill name (default: the family)
//   duration                 default skill duration T stored in the artifact (default: horizon)
//   mlps: {...}              hyperparameters (MlpsConfig below; every key is documented in
//                            config/skills/point_goal.yaml)
//   profiles: {fast: {...}}  named partial overrides of `mlps`; `profile: fast` (or the CLI's
//                            --profile) applies one, `fast+demos` two in that order
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_skills/learning/demonstrations.h"
#include "mlps_skills/learning/sac.h"

namespace mlps_skills {

struct MetaTestConfig {
  int tasks = 20;            // test tasks drawn from the training distribution (0: the train tasks)
  int context_episodes = 2;  // episodes per task: the first from the prior, then the posterior
  int every = 10;            // iterations between periodic meta-tests (0: never)
  bool deterministic = true;  // mean action in the evaluated episodes
};

struct BoundsConfig {
  double percent = 95.0;  // t of the t% central range, in [90, 100)
  int repeats = 3;        // meta-tests over all training tasks
};

struct MlpsConfig {
  // Paper (Table 1, App. A.1).
  int train_tasks = 100;
  double alpha = 10.0;  // InfoNCE weight
  double beta = 1.0;    // smoothness weight; 0 = OPML
  double kappa = 0.5;   // DTW scale
  int meta_batch = 16;
  int embedding_batch = 100;  // context transitions per task
  std::vector<int> encoder_hidden{400, 400, 400};
  std::vector<int> hidden{300, 300};
  double lr = 3e-4;
  double kl_weight = 0.1;
  int latent_dim = 2;                               // 0 = discrete skill: plain SAC, no encoder
  std::vector<std::string> encoder_dims{"x", "y"};  // observation-layout entries (state part)
  // Layout entries the actor and critics see; empty = every entry. encoder_dims and dtw_dims
  // must be among them (the context is built from the same stored observations).
  std::vector<std::string> policy_dims;
  // Ours / PEARL's.
  // The env receives action_scale * the policy's tanh action (SAC itself works in [-1, 1]).
  // Below 1 for a skill whose task punishes full force (the box is lifted over the gap when
  // pushed at full force); recorded in the artifact's weights, so every runtime applies it.
  double action_scale = 1.0;
  // How the training tasks are drawn: "uniform" = independent draws from the family (the
  // paper's); "stratified" = a Latin hypercube over the parameter ranges (each range cut into
  // train_tasks strata with one task each), so a few tasks still cover the whole range.
  // Meta-test tasks are always uniform draws.
  std::string task_sampling = "uniform";
  std::string encoder = "product";  // product | mean (Algorithm 1) | sequential (Algorithm 2)
  bool context_next_obs = false;    // add s'[encoder_dims] to each context transition
  bool context_obs_delta = false;   // add s'[encoder_dims] - s[encoder_dims] to each transition
  // Scale of the per-step context features (reward, s' - s): "floor" = their std on the initial
  // data floored at 1, as every other feature; "own" = their own std (per-step progress of
  // ~0.1 m then reaches the encoder at unit scale). "own" needs context_clip > 0.
  std::string context_step_scale = "floor";
  double context_clip = 0.0;  // clamp normalised context features to +-clip (0: no clamp)
  // Floor of the observation and context-feature stds of the input normalisers, in the
  // observation's units: 1 suits metre-scale courses; a table-top scene whose positions span
  // ~0.1 m needs a smaller floor, or its inputs reach the networks nearly unscaled.
  double obs_std_floor = 1.0;
  int seq_channels = 64, seq_layers = 4, seq_length = 64;  // sequential encoder
  std::vector<std::string> dtw_dims;                       // default: encoder_dims
  int dtw_length = 50;  // resample trajectories to this many steps first (0: raw)
  std::string dtw_normalization = "mean";  // mean (divide by n + m) | sum
  double encoder_tau = 0.005;              // EMA rate of the target encoder
  SacConfig sac;         // hidden, lr and threads (SacConfig::threads) mirror the keys
  int batch_size = 256;  // RL transitions per task in the meta-batch
  int iterations = 200;
  int initial_steps = 2000;         // per training task, z from the prior
  int tasks_per_iteration = 5;      // tasks collected per iteration
  int steps_prior = 400;            // per sampled task: z from the prior (enc + RL buffers)
  int steps_posterior = 0;          // z from the posterior (enc + RL buffers)
  int steps_extra_posterior = 600;  // z from the posterior (RL buffer only)
  int train_steps = 1000;           // gradient steps per iteration
  int replay_capacity = 50000;      // RL transitions per task (ring; memory ~ 90 B each)
  int checkpoint_every = 10;        // iterations (0: never)
  std::uint64_t seed = 0;
  MetaTestConfig meta_test;
  BoundsConfig bounds;
  DemonstrationConfig demonstrations;  // not the paper's: scripted episodes in the RL replay
};

struct SkillTrainConfig {
  std::string name, robot, family;
  YAML::Node robot_config, family_config;
  int duration = 0;  // 0: the family's horizon
  MlpsConfig mlps;
  YAML::Node mlps_node;  // the effective `mlps` section (after the profile), for provenance
  std::string profile;
};

// Reads and validates (unknown keys are errors naming the key and the known ones).
MlpsConfig readMlpsConfig(const mlps_sim::ConfigReader& r);
// `profile` overrides the file's `profile:` key when not empty; "none" disables profiles.
SkillTrainConfig readSkillTrainConfig(const std::string& file, const std::string& profile = "");
SkillTrainConfig readSkillTrainConfigString(const std::string& yaml,
                                            const std::string& profile = "",
                                            const std::string& base_dir = ".");
// Command-line overrides of the effective `mlps` section, applied after the profile: each entry
// "key=value" (nested keys with dots: "meta_test.tasks=5"; the value is YAML). The section is
// validated again, so a bad key or value fails as in the file, naming it.
void applyMlpsOverrides(SkillTrainConfig& cfg, const std::vector<std::string>& overrides);

}  // namespace mlps_skills
