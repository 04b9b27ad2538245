#include "mlps_sim/sim_config.h"

#include <climits>
#include <sstream>

#include "mlps_sim/config_layers.h"

namespace mlps_sim {

const char* toString(SimMode mode) { return mode == SimMode::Lockstep ? "lockstep" : "realtime"; }

namespace {

std::string listToString(const std::vector<double>& v) {
  std::ostringstream os;
  os << "[";
  for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

std::string resolvePath(const std::string& base, const std::string& file) {
  if (file.empty() || file[0] == '/' || base.empty()) return file;
  return base + "/" + file;
}

// `section` is robot or family: {name: <registry name>, config_file: <yaml>, config: {...}}.
template <class Registry>
void readComponent(const ConfigReader& r, const std::string& section, const std::string& base_dir,
                   const Registry& registry, std::string& name, YAML::Node& config) {
  ConfigReader s = r.child(section);
  s.get("name", name);
  if (!registry.contains(name))
    s.fail("name", name, "valid choices: " + joinStrings(registry.names()));
  std::string file;
  s.get("config_file", file);
  ConfigReader inline_cfg = s.child("config");
  s.rejectUnknownKeys();
  YAML::Node merged(YAML::NodeType::Map);
  if (!file.empty()) {
    if (file[0] != '/' && base_dir.empty()) {
      s.fail("config_file", file,
             "a relative path needs config_dir (or a config loaded from a file)");
    }
    const std::string path = resolvePath(base_dir, file);
    YAML::Node from_file;
    try {
      from_file = loadConfigFile(path);  // a family or robot file may name a base
    } catch (const ConfigError& e) {
      s.fail("config_file", file, std::string("cannot read '") + path + "': " + e.what());
    }
    if (from_file && !from_file.IsNull()) {
      if (!from_file.IsMap()) s.fail("config_file", file, "the file must hold a map of keys");
      for (const auto& kv : from_file) merged[kv.first.as<std::string>()] = YAML::Clone(kv.second);
    }
  }
  for (const auto& kv : inline_cfg.node())
    merged[kv.first.as<std::string>()] = YAML::Clone(kv.second);
  // Constructing validates the section (ranges and unknown keys, named as <section>.config.*).
  try {
    registry.create(name, ConfigReader(merged, inline_cfg.path()));
  } catch (const ConfigError& e) {
    if (file.empty()) throw;
    throw ConfigError(std::string(e.what()) + " (" + section + ".config over " + section +
                      ".config_file '" + file + "')");
  }
  config = merged;
}

}  // namespace

SimConfig readSimConfig(const ConfigReader& r, const std::string& base_dir) {
  SimConfig c;
  r.get("config_dir", c.config_dir);
  const std::string base = c.config_dir.empty() ? base_dir : resolvePath(base_dir, c.config_dir);
  readComponent(r, "robot", base, robotRegistry(), c.robot, c.robot_config);
  readComponent(r, "family", base, taskFamilyRegistry(), c.family, c.family_config);

  ConfigReader task = r.child("task");
  task.get("hidden_params", c.hidden_params);
  unsigned long task_seed = c.task_seed;
  task.get("seed", task_seed);
  c.task_seed = task_seed;
  int task_id = 0;
  task.get("id", task_id, 0, INT_MAX);
  c.task_id = static_cast<std::uint32_t>(task_id);
  task.rejectUnknownKeys();
  if (!c.hidden_params.empty()) {
    auto family =
        taskFamilyRegistry().create(c.family, ConfigReader(c.family_config, "family.config"));
    try {
      family->validate(c.hidden_params);
    } catch (const ConfigError& e) {
      task.fail("hidden_params", listToString(c.hidden_params), e.what());
    }
  }

  unsigned long seed = c.seed;
  r.get("seed", seed);
  c.seed = seed;
  std::string mode = toString(c.mode);
  r.getChoice("mode", mode, {"lockstep", "realtime"});
  c.mode = mode == "lockstep" ? SimMode::Lockstep : SimMode::Realtime;
  r.get("realtime_factor", c.realtime_factor, 0.01, 1000.0);
  r.get("auto_reset", c.auto_reset);
  r.get("publish_transitions", c.publish_transitions);
  r.get("publish_tf", c.publish_tf);
  r.get("publish_clock", c.publish_clock);
  r.get("marker_rate", c.marker_rate, 0.0, 100.0);
  r.get("world_frame", c.world_frame);
  r.get("base_frame", c.base_frame);
  if (c.world_frame.empty()) r.fail("world_frame", "", "allowed: a non-empty frame id");
  if (c.base_frame.empty()) c.base_frame = c.robot + "_base";
  if (c.base_frame == c.world_frame)
    r.fail("base_frame", c.base_frame, "must differ from world_frame");
  r.rejectUnknownKeys();
  return c;
}

SimConfig loadSimConfigFile(const std::string& file) {
  ConfigReader r = ConfigReader::fromFile(file);  // its errors already name the file
  try {
    const auto slash = file.rfind('/');
    return readSimConfig(r, slash == std::string::npos ? "." : file.substr(0, slash));
  } catch (const ConfigError& e) {
    throw ConfigError(file + ": " + e.what());
  }
}

std::unique_ptr<Env> makeSimEnv(const SimConfig& cfg) {
  return makeEnv(cfg.robot, ConfigReader(YAML::Clone(cfg.robot_config), "robot.config"), cfg.family,
                 ConfigReader(YAML::Clone(cfg.family_config), "family.config"));
}

TaskParams initialTaskParams(const SimConfig& cfg, const TaskFamily& family) {
  if (!cfg.hidden_params.empty()) return cfg.hidden_params;
  Rng rng(cfg.task_seed);
  return family.sample(rng);
}

}  // namespace mlps_sim
