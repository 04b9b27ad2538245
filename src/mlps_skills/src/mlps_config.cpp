#include "mlps_skills/mlps_config.h"

#include <algorithm>
#include <filesystem>

#include "mlps_sim/config_layers.h"

namespace mlps_skills {

using mlps_sim::ConfigError;
using mlps_sim::ConfigReader;

namespace {

void getLayers(const ConfigReader& r, const std::string& key, std::vector<int>& out) {
  std::vector<double> v;
  for (int x : out) v.push_back(x);
  r.get(key, v);
  std::vector<int> layers;
  for (double x : v) {
    if (x < 1 || x > 4096 || x != static_cast<int>(x))
      r.fail(key, std::to_string(x), "allowed: a list of layer widths, integers in [1, 4096]");
    layers.push_back(static_cast<int>(x));
  }
  if (layers.empty()) r.fail(key, "[]", "allowed: at least one hidden layer");
  out = layers;
}

// A section given inline (map) or as a path to a YAML file (relative to the config's folder).
YAML::Node section(const ConfigReader& top, const std::string& key, const std::string& base_dir) {
  if (!top.has(key)) {
    top.child(key);  // marks it as read
    return YAML::Node(YAML::NodeType::Map);
  }
  YAML::Node n = top.node()[key];
  if (n.IsScalar()) {
    std::string file;
    top.get(key, file);
    std::filesystem::path p(file);
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    try {
      return mlps_sim::loadConfigFile(p.string());  // a family file may name a base
    } catch (const ConfigError& e) {
      top.fail(key, file, std::string("expected a readable YAML file (") + e.what() + ")");
    }
  }
  return top.child(key).node();
}

}  // namespace

MlpsConfig readMlpsConfig(const ConfigReader& r) {
  MlpsConfig c;
  r.get("train_tasks", c.train_tasks, 1, 100000);
  r.get("alpha", c.alpha, 0.0, 1e6);
  r.get("beta", c.beta, 0.0, 1e6);
  r.get("kappa", c.kappa, 0.0, 1e6);
  r.get("meta_batch", c.meta_batch, 1, 4096);
  r.get("embedding_batch", c.embedding_batch, 1, 100000);
  getLayers(r, "encoder_hidden", c.encoder_hidden);
  getLayers(r, "hidden", c.hidden);
  r.get("lr", c.lr, 1e-7, 1.0);
  r.get("kl_weight", c.kl_weight, 0.0, 1e6);
  r.get("latent_dim", c.latent_dim, 0, 256);
  r.get("encoder_dims", c.encoder_dims);
  r.get("policy_dims", c.policy_dims);
  r.getChoice("task_sampling", c.task_sampling, {"uniform", "stratified"});
  r.getChoice("encoder", c.encoder, {"product", "sequential", "mean"});
  r.get("context_next_obs", c.context_next_obs);
  r.get("context_obs_delta", c.context_obs_delta);
  r.getChoice("context_step_scale", c.context_step_scale, {"floor", "own"});
  r.get("context_clip", c.context_clip, 0.0, 1e6);
  r.get("obs_std_floor", c.obs_std_floor, 1e-6, 1e3);
  r.get("seq_channels", c.seq_channels, 1, 4096);
  r.get("seq_layers", c.seq_layers, 1, 12);
  r.get("seq_length", c.seq_length, 2, 10000);
  r.get("dtw_dims", c.dtw_dims);
  if (c.dtw_dims.empty()) c.dtw_dims = c.encoder_dims;
  r.get("dtw_length", c.dtw_length, 0, 100000);
  r.getChoice("dtw_normalization", c.dtw_normalization, {"mean", "sum"});
  r.get("encoder_tau", c.encoder_tau, 0.0, 1.0);
  r.get("discount", c.sac.discount, 0.0, 1.0);
  r.get("tau", c.sac.tau, 0.0, 1.0);
  r.get("reward_scale", c.sac.reward_scale, 1e-6, 1e6);
  r.get("action_scale", c.action_scale, 0.01, 1.0);
  r.get("policy_mean_reg", c.sac.policy_mean_reg, 0.0, 1e3);
  r.get("policy_std_reg", c.sac.policy_std_reg, 0.0, 1e3);
  r.get("batch_size", c.batch_size, 1, 100000);
  r.get("iterations", c.iterations, 0, 100000000);
  r.get("initial_steps", c.initial_steps, 0, 100000000);
  r.get("tasks_per_iteration", c.tasks_per_iteration, 1, 100000);
  r.get("steps_prior", c.steps_prior, 0, 100000000);
  r.get("steps_posterior", c.steps_posterior, 0, 100000000);
  r.get("steps_extra_posterior", c.steps_extra_posterior, 0, 100000000);
  r.get("train_steps", c.train_steps, 0, 100000000);
  r.get("replay_capacity", c.replay_capacity, 1, 100000000);
  r.get("checkpoint_every", c.checkpoint_every, 0, 100000000);
  r.get("threads", c.sac.threads, 1, 2);
  unsigned long seed = c.seed;
  r.get("seed", seed);
  c.seed = seed;
  ConfigReader mt = r.child("meta_test");
  mt.get("tasks", c.meta_test.tasks, 0, 100000);
  mt.get("context_episodes", c.meta_test.context_episodes, 1, 1000);
  mt.get("every", c.meta_test.every, 0, 100000000);
  mt.get("deterministic", c.meta_test.deterministic);
  mt.rejectUnknownKeys();
  ConfigReader b = r.child("bounds");
  b.get("percent", c.bounds.percent, 90.0, 99.999);
  b.get("repeats", c.bounds.repeats, 1, 1000);
  b.rejectUnknownKeys();
  c.demonstrations = readDemonstrationConfig(r.child("demonstrations"));
  r.rejectUnknownKeys();
  c.sac.hidden = c.hidden;
  c.sac.lr = c.lr;
  if (c.context_step_scale == "own" && c.context_clip <= 0.0)
    r.fail("context_clip", "0",
           "context_step_scale: own needs context_clip > 0 (the door and goal bonuses would "
           "reach the encoder as 100+ stds)");
  if (c.latent_dim > 0 && c.encoder_dims.empty())
    r.fail("encoder_dims", "[]", "a parameterized skill (latent_dim > 0) needs encoder dims");
  if (!c.policy_dims.empty() && c.latent_dim > 0) {
    auto requireInPolicy = [&](const char* key, const std::vector<std::string>& dims) {
      for (const auto& d : dims)
        if (std::find(c.policy_dims.begin(), c.policy_dims.end(), d) == c.policy_dims.end())
          r.fail(
              key, d,
              "allowed: entries of policy_dims = [" + mlps_sim::joinStrings(c.policy_dims) + "]");
    };
    requireInPolicy("encoder_dims", c.encoder_dims);
    requireInPolicy("dtw_dims", c.dtw_dims);
  }
  if (c.meta_batch > c.train_tasks)
    r.fail("meta_batch", std::to_string(c.meta_batch),
           "allowed: at most train_tasks = " + std::to_string(c.train_tasks));
  if (c.tasks_per_iteration > c.train_tasks)
    r.fail("tasks_per_iteration", std::to_string(c.tasks_per_iteration),
           "allowed: at most train_tasks = " + std::to_string(c.train_tasks));
  return c;
}

namespace {

std::vector<std::string> splitProfiles(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < s.size()) {
    const size_t plus = s.find('+', start);
    const size_t end = plus == std::string::npos ? s.size() : plus;
    out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

SkillTrainConfig readSkillTrainConfigNode(const ConfigReader& top, const std::string& profile,
                                          const std::string& base_dir) {
  SkillTrainConfig c;
  top.get("robot", c.robot);
  top.get("family", c.family);
  if (c.robot.empty()) top.fail("robot", "", "required: a robot registry name");
  if (c.family.empty()) top.fail("family", "", "required: a task family registry name");
  c.name = c.family;
  top.get("name", c.name);
  top.get("duration", c.duration, 0, 100000000);
  c.robot_config = section(top, "robot_config", base_dir);
  c.family_config = section(top, "family_config", base_dir);
  top.get("profile", c.profile);
  if (!profile.empty()) c.profile = profile;
  if (c.profile == "none") c.profile.clear();
  ConfigReader profiles = top.child("profiles");
  YAML::Node mlps = top.child("mlps").node();
  // "a+b" applies profile a, then b over it.
  for (const std::string& name : splitProfiles(c.profile)) {
    if (!profiles.has(name)) {
      std::vector<std::string> names;
      for (const auto& kv : profiles.node()) names.push_back(kv.first.as<std::string>());
      throw ConfigError("unknown profile '" + name + "'; profiles in this config: " +
                        (names.empty() ? std::string("none") : mlps_sim::joinStrings(names)) +
                        " (several: a+b)");
    }
    mlps = mlps_sim::mergeConfig(mlps, profiles.node()[name]);  // as a base and overlay
  }
  for (const auto& kv : profiles.node()) profiles.child(kv.first.as<std::string>());
  top.rejectUnknownKeys();
  c.mlps_node = mlps;
  c.mlps = readMlpsConfig(ConfigReader(mlps, "mlps"));
  return c;
}

}  // namespace

SkillTrainConfig readSkillTrainConfigString(const std::string& yaml, const std::string& profile,
                                            const std::string& base_dir) {
  return readSkillTrainConfigNode(ConfigReader::fromString(yaml, ""), profile, base_dir);
}

void applyMlpsOverrides(SkillTrainConfig& cfg, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return;
  YAML::Node mlps = YAML::Clone(cfg.mlps_node);
  mlps_sim::applyOverrides(mlps, overrides);  // hps_train --set's walker
  cfg.mlps = readMlpsConfig(ConfigReader(mlps, "mlps"));
  cfg.mlps_node = mlps;
}

SkillTrainConfig readSkillTrainConfig(const std::string& file, const std::string& profile) {
  std::string dir = std::filesystem::path(file).parent_path().string();
  // The file with its base chain merged; its errors name the file.
  ConfigReader top(mlps_sim::loadConfigFile(file), "");
  try {
    return readSkillTrainConfigNode(top, profile, dir.empty() ? "." : dir);
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + file + "': " + e.what());
  }
}

}  // namespace mlps_skills
