#include "mlps_sim/config_layers.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace mlps_sim {

namespace fs = std::filesystem;

namespace {

// Keys whose relative values are paths against the file that wrote them (config_file: against
// config_dir when the file sets one).
bool isPathKey(const std::string& key) {
  static const char* const kPathKeys[] = {"artifact", "family_config", "robot_config",
                                          "config_file", "config_dir"};
  return std::any_of(std::begin(kPathKeys), std::end(kPathKeys),
                     [&](const char* k) { return key == k; });
}

std::string absolutePath(const fs::path& dir, const std::string& value) {
  const fs::path p(value);
  if (value.empty() || p.is_absolute()) return value;
  return (fs::absolute(dir) / p).lexically_normal().string();
}

// Every relative path value under `node` made absolute against `dir`.
void makePathsAbsolute(YAML::Node node, const fs::path& dir, bool skip_config_file) {
  if (node.IsMap()) {
    std::vector<std::string> keys;
    for (const auto& kv : node) keys.push_back(kv.first.as<std::string>());
    for (const std::string& key : keys) {
      if (!isPathKey(key) || !node[key].IsScalar())
        makePathsAbsolute(node[key], dir, skip_config_file);
      else if (!(skip_config_file && key == "config_file"))
        node[key] = absolutePath(dir, node[key].Scalar());
    }
  } else if (node.IsSequence()) {
    for (auto entry : node) makePathsAbsolute(entry, dir, skip_config_file);
  }
}

YAML::Node readYaml(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError("cannot open config file '" + file.string() + "'");
  YAML::Node node;
  try {
    node = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + file.string() + "': " + e.what());
  }
  rejectDuplicateKeys(node, "config file '" + file.string() + "'");
  return node;
}

fs::path identity(const fs::path& file) { return fs::weakly_canonical(fs::absolute(file)); }

YAML::Node loadLayered(const fs::path& file, std::vector<fs::path>& chain);

// A section the base names by file (env.family_config: ../families/x.yaml) and the overlay
// changes key by key (env.family_config: {seed: 3}): the file read in first, so the overlay's
// keys land on it instead of replacing the whole section with those keys alone.
void readSectionFilesUnder(YAML::Node base, const YAML::Node& overlay, const fs::path& base_dir,
                           std::vector<fs::path>& chain) {
  if (!base || !base.IsMap() || !overlay.IsMap()) return;
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node current = base[key];
    if (!current) continue;
    const bool section = key == "family_config" || key == "robot_config";
    if (section && current.IsScalar() && kv.second.IsMap()) {
      fs::path p = current.Scalar();
      if (p.is_relative()) p = base_dir / p;
      base[key] = loadLayered(p, chain);
    } else if (current.IsMap()) {
      readSectionFilesUnder(current, kv.second, base_dir, chain);
    }
  }
}

YAML::Node loadLayered(const fs::path& file, std::vector<fs::path>& chain) {
  const fs::path id = identity(file);
  if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
    std::vector<std::string> names;
    for (const auto& f : chain) names.push_back(f.string());
    names.push_back(id.string());
    throw ConfigError("config file '" + chain.front().string() + "': its base chain is a cycle (" +
                      joinStrings(names, " -> ") + ")");
  }
  YAML::Node node = readYaml(file);
  if (!node.IsMap() || !node["base"]) return node;
  const YAML::Node base_key = node["base"];
  if (!base_key.IsScalar() || base_key.Scalar().empty()) {
    throw ConfigError("config file '" + file.string() + "': key 'base': value '" +
                      YAML::Dump(base_key) +
                      "' is invalid; allowed: the path of a config file (relative to this file)");
  }
  fs::path base_file = base_key.as<std::string>();
  if (base_file.is_relative()) base_file = file.parent_path() / base_file;
  if (!fs::exists(base_file)) {
    throw ConfigError("config file '" + file.string() + "': base '" + base_key.Scalar() +
                      "': cannot open config file '" + base_file.string() + "'");
  }
  chain.push_back(id);
  YAML::Node base = loadLayered(base_file, chain);
  chain.pop_back();
  if (base && !base.IsNull() && !base.IsMap()) {
    throw ConfigError("config file '" + file.string() + "': its base '" + base_file.string() +
                      "' must hold a map of keys");
  }
  // The base's relative paths were written against its own folder.
  if (identity(base_file).parent_path() != id.parent_path())
    makePathsAbsolute(base, base_file.parent_path(), base && base.IsMap() && base["config_dir"]);
  node.remove("base");
  chain.push_back(id);
  readSectionFilesUnder(base, node, base_file.parent_path(), chain);
  chain.pop_back();
  return mergeConfig(base, node);
}

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  for (size_t b = 0, d; b <= key.size(); b = d + 1) {
    d = key.find('.', b);
    if (d == std::string::npos) d = key.size();
    parts.push_back(key.substr(b, d - b));
  }
  return parts;
}

// The entry of a list a key part selects: the one whose `name` is the part, else an index.
size_t listEntry(const YAML::Node& list, const std::string& part, const std::string& override_text,
                 const std::string& list_key) {
  std::vector<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node name = list[i].IsMap() ? list[i]["name"] : YAML::Node();
    names.push_back(name && name.IsScalar() ? name.Scalar() : std::to_string(i));
    if (names.back() == part) return i;
  }
  if (!part.empty() && std::all_of(part.begin(), part.end(), ::isdigit) &&
      std::stoul(part) < list.size())
    return std::stoul(part);
  throw ConfigError("override '" + override_text + "': no entry '" + part + "' in the list '" +
                    list_key + "' (entries: " + joinStrings(names) + ")");
}

}  // namespace

YAML::Node mergeConfig(const YAML::Node& base, const YAML::Node& overlay) {
  if (!overlay.IsMap()) return YAML::Clone(overlay);
  YAML::Node out = base && base.IsMap() ? YAML::Clone(base) : YAML::Node(YAML::NodeType::Map);
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& current = static_cast<const YAML::Node&>(out)[key];
    if (kv.second.IsNull())
      out.remove(key);
    else if (current && current.IsMap() && kv.second.IsMap())
      out[key] = mergeConfig(current, kv.second);
    else
      out[key] = YAML::Clone(kv.second);
  }
  return out;
}

YAML::Node loadConfigFile(const std::string& file) {
  std::vector<fs::path> chain;
  return loadLayered(file, chain);
}

void applyOverride(YAML::Node& root, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("override '" + assignment +
                      "': expected key=value (e.g. agent.gamma=0.9 or train.steps=2000)");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("override '" + assignment + "': the value is not YAML: " + e.what());
  }
  const std::vector<std::string> parts = splitKey(key);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw ConfigError("override '" + assignment + "': the key has an empty part");
  if (isPathKey(parts.back()) && value.IsScalar())
    value = absolutePath(fs::current_path(), value.Scalar());
  else
    makePathsAbsolute(value, fs::current_path(), false);
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  // Walk the dotted path, creating maps as needed; the caller's validation rejects unknown keys.
  YAML::Node node = root;
  std::string walked;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      const size_t entry = listEntry(node, parts[i], assignment, walked);
      if (last && value.IsNull())
        throw ConfigError("override '" + assignment +
                          "': a list entry cannot be removed; set the whole list");
      if (last) {
        node[entry] = value;
        return;
      }
      node.reset(node[entry]);
    } else {
      if (last) {
        if (value.IsNull())
          node.remove(parts[i]);
        else
          node[parts[i]] = value;
        return;
      }
      YAML::Node child = node[parts[i]];
      if (!child.IsMap() && !child.IsSequence()) {
        child = YAML::Node(YAML::NodeType::Map);
        node[parts[i]] = child;
      }
      node.reset(child);
    }
    walked += (walked.empty() ? "" : ".") + parts[i];
  }
}

void applyOverrides(YAML::Node& root, const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) applyOverride(root, a);
}

}  // namespace mlps_sim
