// Reads plain config structs from YAML with validation. Every error names the full key, the
// offending value and what is allowed. Used by CLIs (yaml-cpp files) and nodes (rosparam trees
// converted to YAML), so both paths validate identically.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace mlps_sim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigReader {
 public:
  ConfigReader(YAML::Node node, std::string path);

  // The file with its `base:` chain merged (mlps_sim/config_layers.h).
  static ConfigReader fromFile(const std::string& file);
  static ConfigReader fromString(const std::string& yaml, const std::string& path = "");

  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  std::string keyPath(const std::string& key) const;
  const YAML::Node& node() const { return node_; }

  // Optional keys: `value` keeps its default when the key is absent.
  void get(const std::string& key, bool& value) const;
  void get(const std::string& key, std::string& value) const;
  void get(const std::string& key, int& value, int lo, int hi) const;
  void get(const std::string& key, unsigned long& value) const;
  void get(const std::string& key, double& value, double lo, double hi) const;
  void get(const std::string& key, std::vector<double>& value) const;
  void get(const std::string& key, std::vector<std::string>& value) const;
  void getChoice(const std::string& key, std::string& value,
                 const std::vector<std::string>& choices) const;

  // A nested map; an absent key gives an empty reader (all defaults).
  ConfigReader child(const std::string& key) const;

  // Throws naming every key that was present but never read, with the keys that are known.
  void rejectUnknownKeys() const;

  // Every key read so far through the reader the others were taken from (child() shares it) or
  // its children, by path from that reader (e.g. "meta_test.tasks"), with the value in effect after
  // the read: the config's, or the default the caller kept. Two configs that differ only in
  // spelling out a default read the same.
  const std::map<std::string, std::string>& valuesRead() const { return read_->values; }

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& allowed) const;

 private:
  YAML::Node lookup(const std::string& key) const;
  template <class T>
  void noteRead(const std::string& key, const T& value) const;

  // Shared by a reader and its children.
  struct ReadLog {
    std::map<std::string, std::string> values;
  };

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> seen_;
  std::shared_ptr<ReadLog> read_;
  std::string read_prefix_;  // this reader's path inside the log's root reader
};

// Throws ConfigError naming the key path and both lines when a map anywhere in `node` has a key
// twice. YAML forbids it, yet yaml-cpp keeps the first value and rosparam the last, so a config
// would mean different things to a CLI and to a node. `where` names the file or parameter.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& where);

std::string joinStrings(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace mlps_sim
