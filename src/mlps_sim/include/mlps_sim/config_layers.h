// Layered config files and command-line overrides, shared by every loader of a user config (HPS
// experiments, skill-training configs, sim configs, robot and family sections).
//
// A file may name `base: <path>` (relative to the file): the base is read first (recursively; a
// cycle is an error naming the chain), then the file's keys are merged over it: maps merge key by
// key, lists and scalars are replaced whole, and a key set to null (`~`) removes the base's key
// (its default applies). Relative paths the base wrote (keys `artifact`, `family_config`,
// `robot_config`, `config_file`, `config_dir`) keep pointing where they did: a base in another
// folder has them made absolute. Validation stays with the caller's ConfigReader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"

namespace mlps_sim {

// The file with its `base:` chain resolved (the `base` key removed). Throws ConfigError naming
// the file for an unreadable or invalid file, a `base` that is not a path, or a cycle.
YAML::Node loadConfigFile(const std::string& file);

// `overlay` over `base` as above; neither is modified. Key order: the base's, new keys after.
YAML::Node mergeConfig(const YAML::Node& base, const YAML::Node& overlay);

// One command-line override "KEY=VALUE" applied to `root`: KEY is a dotted path (maps are created
// as needed; in a list, a part selects the entry whose `name` is that part, or a 0-based index),
// VALUE is YAML (`~` removes the key). A relative path value of a path key (`artifact`, ...) is
// made absolute against the current directory, as a command line means it. Throws ConfigError
// naming the override. The caller validates the result, so an unknown key fails as in a file.
void applyOverride(YAML::Node& root, const std::string& assignment);
void applyOverrides(YAML::Node& root, const std::vector<std::string>& assignments);

}  // namespace mlps_sim
