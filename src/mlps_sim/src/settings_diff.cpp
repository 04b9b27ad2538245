#include "mlps_sim/settings_diff.h"

namespace mlps_sim {

namespace {

bool holdsMaps(const YAML::Node& seq) {
  for (const auto& e : seq)
    if (e.IsMap()) return true;
  return false;
}

void flattenInto(const YAML::Node& node, const std::string& prefix, FlatSettings& out) {
  const std::string dot = prefix.empty() ? "" : ".";
  if (node.IsMap()) {
    for (const auto& kv : node)
      flattenInto(kv.second, prefix + dot + kv.first.as<std::string>(), out);
    return;
  }
  if (node.IsSequence() && holdsMaps(node)) {
    for (std::size_t i = 0; i < node.size(); ++i)
      flattenInto(node[i], prefix + dot + std::to_string(i), out);
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  out[prefix] = e.c_str();
}

bool isUnder(const std::string& key, const std::string& root) {
  return key == root || (key.size() > root.size() && key.compare(0, root.size(), root) == 0 &&
                         key[root.size()] == '.');
}

}  // namespace

FlatSettings flattenSettings(const YAML::Node& node) {
  FlatSettings out;
  if (node) flattenInto(node, "", out);
  return out;
}

void eraseSettings(FlatSettings& settings, const std::set<std::string>& keys) {
  for (auto it = settings.begin(); it != settings.end();) {
    bool drop = false;
    for (const auto& k : keys) drop = drop || isUnder(it->first, k);
    it = drop ? settings.erase(it) : std::next(it);
  }
}

std::string settingsDifference(const FlatSettings& before, const FlatSettings& after) {
  std::map<std::string, std::pair<std::string, std::string>> diff;
  for (const auto& [k, v] : before) {
    const auto it = after.find(k);
    if (it == after.end() || it->second != v)
      diff[k] = {v, it == after.end() ? "(unset)" : it->second};
  }
  for (const auto& [k, v] : after)
    if (!before.count(k)) diff[k] = {"(unset)", v};
  std::string out;
  for (const auto& [k, v] : diff)
    out += (out.empty() ? "" : "; ") + k + ": " + v.first + " -> " + v.second;
  return out;
}

}  // namespace mlps_sim
