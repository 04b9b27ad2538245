// Configuration of a simulator session (what sim_node serves): robot and task family with their
// own config sections, the task, seeds, stepping mode and what to publish. One loader for the
// YAML file of a CLI and for sim_node's rosparam tree (converted to YAML), so both validate the
// same way: every key is checked, unknown keys are rejected, and every error names the key, the
// value and what is allowed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/env.h"

namespace mlps_sim {

enum class SimMode { Lockstep, Realtime };
const char* toString(SimMode mode);

struct SimConfig {
  // Registry names and the sections handed to their factories. In the YAML each of robot and
  // family is {name, config_file, config}: the section is the file's map (e.g.
  // ../robots/point.yaml) with the inline `config` keys on top. Relative files resolve against
  // `config_dir` (key), else the directory of the sim config file. Stored here merged.
  std::string robot = "point";
  YAML::Node robot_config{YAML::NodeType::Map};
  std::string family = "goal";
  YAML::Node family_config{YAML::NodeType::Map};

  // The task: explicit hidden parameters, or (when empty) sampled from task_seed.
  TaskParams hidden_params;
  std::uint64_t task_seed = 0;
  std::uint32_t task_id = 0;  // carried into Transition messages

  // Reset-noise seed of the first episode; episode e (counted from 0) uses seed + e.
  std::uint64_t seed = 0;

  // lockstep: one env step per command. realtime: a timer steps at the control rate x factor,
  // holding the last command.
  SimMode mode = SimMode::Lockstep;
  double realtime_factor = 1.0;
  // Start a new episode (same task) as soon as one ends, instead of waiting for ~reset.
  bool auto_reset = false;

  bool publish_transitions = true;
  bool publish_tf = true;
  bool publish_clock = true;
  // rviz markers of the scene, per wall-clock second (also published at every reset); 0: only
  // at resets.
  double marker_rate = 2.0;
  std::string world_frame = "world";
  std::string base_frame;  // default: <robot>_base
  std::string config_dir;  // as read (the resolved base of relative config_file paths)
};

// Reads and validates everything, including the robot and family sections (by constructing
// them) and explicit hidden parameters (against the family's ranges). Throws ConfigError.
// base_dir: where relative config_file paths resolve when the config sets no config_dir ("":
// relative paths are an error naming the key).
SimConfig readSimConfig(const ConfigReader& r, const std::string& base_dir = "");
SimConfig loadSimConfigFile(const std::string& file);

// The environment the config describes (robot x family, each from its section).
std::unique_ptr<Env> makeSimEnv(const SimConfig& cfg);

// The task of the config: its explicit hidden parameters, or sampled from task_seed.
TaskParams initialTaskParams(const SimConfig& cfg, const TaskFamily& family);

}  // namespace mlps_sim
