// Comparing two sets of settings (a checkpoint's and a config's) key by key, for resume checks.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>

namespace mlps_sim {

// Settings as "a.b.c" -> value (flow YAML), so the order of keys at any depth does not matter;
// the elements of a sequence holding maps are keyed by index ("skills.2.artifact").
using FlatSettings = std::map<std::string, std::string>;

FlatSettings flattenSettings(const YAML::Node& node);

// Drops each of `keys` and everything under it ("train.steps", "meta_test.tasks", ...).
void eraseSettings(FlatSettings& settings, const std::set<std::string>& keys);

// "key: before -> after" for every key whose value differs, "; "-separated and sorted by key;
// "(unset)" where one side lacks the key; "" when the two are equal.
std::string settingsDifference(const FlatSettings& before, const FlatSettings& after);

}  // namespace mlps_sim
