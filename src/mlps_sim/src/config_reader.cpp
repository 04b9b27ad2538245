#include "mlps_sim/config_reader.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "mlps_sim/config_layers.h"

namespace mlps_sim {

std::string joinStrings(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

ConfigReader::ConfigReader(YAML::Node node, std::string path)
    : node_(std::move(node)),
      path_(std::move(path)),
      seen_(std::make_shared<std::set<std::string>>()),
      read_(std::make_shared<ReadLog>()) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError("config '" + (path_.empty() ? std::string("<root>") : path_) +
                      "' must be a map of keys");
  }
}

ConfigReader ConfigReader::fromFile(const std::string& file) {
  return ConfigReader(loadConfigFile(file), "");  // its errors name the file
}

ConfigReader ConfigReader::fromString(const std::string& yaml, const std::string& path) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError("config '" + path + "': " + e.what());
  }
  rejectDuplicateKeys(node, "config '" + path + "'");
  return ConfigReader(node, path);
}

namespace {
void rejectDuplicateKeysAt(const YAML::Node& node, const std::string& prefix,
                           const std::string& where) {
  if (node.IsMap()) {
    std::map<std::string, int> line_of;  // key -> 1-based line of its first occurrence
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const int line = kv.first.Mark().line + 1;
      auto [it, fresh] = line_of.emplace(key, line);
      if (!fresh) {
        throw ConfigError(where + ": key '" + path + "' appears twice (lines " +
                          std::to_string(it->second) + " and " + std::to_string(line) +
                          "); give each key once");
      }
      rejectDuplicateKeysAt(kv.second, path, where);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      rejectDuplicateKeysAt(node[i], prefix + "[" + std::to_string(i) + "]", where);
  }
}
}  // namespace

void rejectDuplicateKeys(const YAML::Node& node, const std::string& where) {
  rejectDuplicateKeysAt(node, "", where);
}

std::string ConfigReader::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigReader::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node ConfigReader::lookup(const std::string& key) const {
  seen_->insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

void ConfigReader::fail(const std::string& key, const std::string& value,
                        const std::string& allowed) const {
  throw ConfigError("config key '" + keyPath(key) + "': value '" + value + "' is invalid; " +
                    allowed);
}

namespace {
// Shortest text that reads back as the same double, so equal values always print alike.
std::string text(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
std::string text(bool v) { return v ? "true" : "false"; }
std::string text(const std::string& v) { return v; }
std::string text(int v) { return std::to_string(v); }
std::string text(unsigned long v) { return std::to_string(v); }
template <class T>
std::string text(const std::vector<T>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + text(v[i]);
  return out + "]";
}

template <class T>
T convert(const ConfigReader& r, const std::string& key, const YAML::Node& n, const char* type) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    std::stringstream ss;
    ss << n;
    r.fail(key, ss.str(), std::string("expected ") + type);
  }
}
}  // namespace

template <class T>
void ConfigReader::noteRead(const std::string& key, const T& value) const {
  read_->values[read_prefix_.empty() ? key : read_prefix_ + "." + key] = text(value);
}

void ConfigReader::get(const std::string& key, bool& value) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) value = convert<bool>(*this, key, n, "true or false");
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, std::string& value) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) value = convert<std::string>(*this, key, n, "a string");
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, int& value, int lo, int hi) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) {
    long v = convert<long>(*this, key, n, "an integer");
    if (v < lo || v > hi) {
      fail(key, std::to_string(v),
           "allowed: integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    value = static_cast<int>(v);
  }
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, unsigned long& value) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) value = convert<unsigned long>(*this, key, n, "a non-negative integer");
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, double& value, double lo, double hi) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) {
    double v = convert<double>(*this, key, n, "a number");
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::stringstream ss;
      ss << "allowed: number in [" << lo << ", " << hi << "]";
      std::stringstream vs;
      vs << v;
      fail(key, vs.str(), ss.str());
    }
    value = v;
  }
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, std::vector<double>& value) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) {
    if (!n.IsSequence()) fail(key, YAML::Dump(n), "expected a list of numbers");
    std::vector<double> out;
    for (const auto& e : n) {
      double v = convert<double>(*this, key, e, "a list of numbers");
      if (!std::isfinite(v)) fail(key, YAML::Dump(n), "expected finite numbers");
      out.push_back(v);
    }
    value = out;
  }
  noteRead(key, value);
}

void ConfigReader::get(const std::string& key, std::vector<std::string>& value) const {
  auto n = lookup(key);
  if (n && !n.IsNull()) {
    if (!n.IsSequence()) fail(key, YAML::Dump(n), "expected a list of strings");
    std::vector<std::string> out;
    for (const auto& e : n) out.push_back(convert<std::string>(*this, key, e, "a list of strings"));
    value = out;
  }
  noteRead(key, value);
}

void ConfigReader::getChoice(const std::string& key, std::string& value,
                             const std::vector<std::string>& choices) const {
  std::string v = value;
  get(key, v);
  for (const auto& c : choices) {
    if (c == v) {
      value = v;
      return;
    }
  }
  fail(key, v, "valid choices: " + joinStrings(choices));
}

ConfigReader ConfigReader::child(const std::string& key) const {
  auto n = lookup(key);
  if (n && !n.IsNull() && !n.IsMap()) fail(key, YAML::Dump(n), "expected a map of keys");
  ConfigReader c(n && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Map), keyPath(key));
  c.read_ = read_;
  c.read_prefix_ = read_prefix_.empty() ? key : read_prefix_ + "." + key;
  return c;
}

void ConfigReader::rejectUnknownKeys() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> unknown;
  for (const auto& kv : node_) {
    auto k = kv.first.as<std::string>();
    if (!seen_->count(k)) unknown.push_back(keyPath(k));
  }
  if (!unknown.empty()) {
    std::vector<std::string> known(seen_->begin(), seen_->end());
    throw ConfigError("unknown config key(s) " + joinStrings(unknown) + "; known keys under '" +
                      (path_.empty() ? std::string("<root>") : path_) + "': " + joinStrings(known));
  }
}

}  // namespace mlps_sim
