#include "mlps_skills/artifact.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "binary_io.h"
#include "mlps_sim/config_reader.h"
#include "mlps_skills/policy_eigen.h"

namespace fs = std::filesystem;

namespace mlps_skills {
namespace {

constexpr const char* kMetaFile = "skill.yaml";
constexpr const char* kWeightsFile = "weights.bin";

[[noreturn]] void fail(const std::string& msg) { throw ArtifactError(msg); }

std::vector<int> indicesOf(const SkillMeta& m, const std::vector<std::string>& names,
                           const char* what) {
  try {
    return m.layout().indices(names);
  } catch (const std::exception& e) {
    fail(std::string(what) + ": " + e.what());
  }
}

}  // namespace

mlps_sim::ObsLayout SkillMeta::layout() const {
  mlps_sim::ObsLayout l;
  for (const auto& e : observation) l.add(e.name, e.size);
  return l;
}

std::vector<int> SkillMeta::policyIndices() const {
  return indicesOf(*this, policy_inputs, "policy_inputs");
}

std::vector<int> SkillMeta::encoderIndices() const {
  return indicesOf(*this, encoder_inputs, "encoder_inputs");
}

std::vector<ObsEntry> SkillMeta::entriesOf(const mlps_sim::ObsLayout& layout) {
  std::vector<ObsEntry> out;
  for (const auto& e : layout.entries()) out.push_back({e.name, e.size});
  return out;
}

void validateMeta(const SkillMeta& m) {
  for (const auto& [key, value] : {std::pair<const char*, const std::string*>{"name", &m.name},
                                   {"robot", &m.robot}, {"family", &m.family}})
    if (value->empty()) fail(std::string("field '") + key + "' is empty");
  if (m.kind != "parameterized" && m.kind != "discrete")
    fail("field 'kind': value '" + m.kind + "' is invalid; valid choices: parameterized, discrete");
  if (m.kind == "discrete" && m.z_dim != 0)
    fail("field 'z_dim': value " + std::to_string(m.z_dim) + " is invalid for a discrete skill "
         "(must be 0)");
  if (m.kind == "parameterized" && m.z_dim < 1)
    fail("field 'z_dim': value " + std::to_string(m.z_dim) +
         " is invalid for a parameterized skill (must be >= 1)");
  if (m.bounds.dim() != m.z_dim || m.bounds.upper.size() != m.bounds.lower.size())
    fail("field 'bounds': lower has " + std::to_string(m.bounds.lower.size()) + " and upper " +
         std::to_string(m.bounds.upper.size()) + " entries, but z_dim is " +
         std::to_string(m.z_dim));
  for (int k = 0; k < m.z_dim; ++k) {
    const double lo = m.bounds.lower[k], hi = m.bounds.upper[k];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
      std::ostringstream ss;
      ss << "field 'bounds': dim " << k << " is [" << lo << ", " << hi
         << "]; need finite lower <= upper";
      fail(ss.str());
    }
  }
  if (m.action_dim < 1) fail("field 'action_dim': value " + std::to_string(m.action_dim) + " must be >= 1");
  if (m.duration < 1) fail("field 'duration': value " + std::to_string(m.duration) + " must be >= 1");
  if (m.observation.empty()) fail("field 'observation': the layout is empty");
  std::set<std::string> names;
  for (const auto& e : m.observation) {
    if (e.name.empty() || e.size < 1)
      fail("field 'observation': entry '" + e.name + "' of size " + std::to_string(e.size) +
           " (need a name and size >= 1)");
    if (!names.insert(e.name).second) fail("field 'observation': entry '" + e.name + "' appears twice");
  }
  if (m.policy_inputs.empty()) fail("field 'policy_inputs' is empty");
  m.policyIndices();
  if (m.kind == "parameterized" && m.encoder_inputs.empty())
    fail("field 'encoder_inputs' is empty for a parameterized skill");
  m.encoderIndices();
}

void validateWeights(const SkillMeta& m, const WeightFile& w) {
  try {
    EigenTanhGaussianPolicy policy(w);
    if (policy.obsDim() != m.policyInputDim() || policy.zDim() != m.z_dim ||
        policy.actionDim() != m.action_dim)
      fail("weights do not match skill.yaml: the actor takes obs " +
           std::to_string(policy.obsDim()) + " + z " + std::to_string(policy.zDim()) +
           " and outputs " + std::to_string(policy.actionDim()) +
           " actions; skill.yaml says obs " + std::to_string(m.policyInputDim()) +
           " (policy_inputs) + z " + std::to_string(m.z_dim) + " and action_dim " +
           std::to_string(m.action_dim));
  } catch (const WeightFileError& e) {
    fail(std::string("weights: ") + e.what());
  }
  if (m.kind == "parameterized" && w.names("encoder.").empty())
    fail("weights: a parameterized skill needs its context encoder (no 'encoder.*' tensors)");
}

YAML::Node toYaml(const SkillMeta& m, const WeightFile& w) {
  YAML::Node n;
  n["format_version"] = SkillMeta::kFormatVersion;
  n["name"] = m.name;
  n["robot"] = m.robot;
  n["family"] = m.family;
  n["kind"] = m.kind;
  n["z_dim"] = m.z_dim;
  n["action_dim"] = m.action_dim;
  n["duration"] = m.duration;
  n["bounds"]["lower"] = YAML::Node(YAML::NodeType::Sequence);
  n["bounds"]["upper"] = YAML::Node(YAML::NodeType::Sequence);
  for (int k = 0; k < m.bounds.dim(); ++k) {
    n["bounds"]["lower"].push_back(m.bounds.lower[k]);
    n["bounds"]["upper"].push_back(m.bounds.upper[k]);
  }
  n["observation"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& e : m.observation) {
    YAML::Node entry;
    entry["name"] = e.name;
    entry["size"] = e.size;
    n["observation"].push_back(entry);
  }
  n["policy_inputs"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : m.policy_inputs) n["policy_inputs"].push_back(s);
  n["encoder_inputs"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : m.encoder_inputs) n["encoder_inputs"].push_back(s);
  n["hyperparameters"] = m.hyperparameters && !m.hyperparameters.IsNull()
                             ? YAML::Clone(m.hyperparameters)
                             : YAML::Node(YAML::NodeType::Map);
  n["provenance"]["git_commit"] = m.provenance.git_commit;
  n["provenance"]["seed"] = m.provenance.seed;
  n["provenance"]["steps"] = m.provenance.steps;
  n["provenance"]["metrics"] = YAML::Node(YAML::NodeType::Map);
  for (const auto& [k, v] : m.provenance.metrics) n["provenance"]["metrics"][k] = v;
  n["weights"]["file"] = kWeightsFile;
  n["weights"]["tensors"] = YAML::Node(YAML::NodeType::Map);
  for (const auto& [name, t] : w.tensors()) {
    YAML::Node shape(YAML::NodeType::Sequence);
    for (auto d : t.shape) shape.push_back(d);
    shape.SetStyle(YAML::EmitterStyle::Flow);
    n["weights"]["tensors"][name] = shape;
  }
  return n;
}

namespace {

struct Parsed {
  SkillMeta meta;
  std::string weights_file;
  std::map<std::string, std::vector<int64_t>> shapes;
};

Parsed parse(const YAML::Node& node, const std::string& where) {
  using mlps_sim::ConfigReader;
  Parsed p;
  SkillMeta& m = p.meta;
  try {
    if (!node || !node.IsMap()) fail("not a YAML map");
    const ConfigReader r(node, "");
    auto require = [](const ConfigReader& rr, const char* key) {
      if (!rr.has(key)) fail("missing field '" + rr.keyPath(key) + "'");
    };
    static const std::vector<std::string> known = {
        "format_version", "name", "robot", "family", "kind", "z_dim", "action_dim", "duration",
        "bounds", "observation", "policy_inputs", "encoder_inputs", "hyperparameters",
        "provenance", "weights"};
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      if (std::find(known.begin(), known.end(), key) == known.end())
        fail("unknown field '" + key + "'; known: " + mlps_sim::joinStrings(known));
    }
    for (const auto& key : known)
      if (key != "hyperparameters" && key != "encoder_inputs") require(r, key.c_str());
    int version = 0;
    r.get("format_version", version, 1, 1 << 20);
    if (version != SkillMeta::kFormatVersion)
      fail("format_version " + std::to_string(version) + " is not supported (this build reads " +
           std::to_string(SkillMeta::kFormatVersion) + ")");
    r.get("name", m.name);
    r.get("robot", m.robot);
    r.get("family", m.family);
    r.getChoice("kind", m.kind, {"parameterized", "discrete"});
    r.get("z_dim", m.z_dim, 0, 4096);
    r.get("action_dim", m.action_dim, 1, 4096);
    r.get("duration", m.duration, 1, 1 << 30);
    const auto b = r.child("bounds");
    require(b, "lower");
    require(b, "upper");
    b.get("lower", m.bounds.lower);
    b.get("upper", m.bounds.upper);
    b.rejectUnknownKeys();
    const YAML::Node obs = node["observation"];
    if (!obs.IsSequence()) fail("field 'observation' must be a list of {name, size}");
    for (size_t i = 0; i < obs.size(); ++i) {
      const ConfigReader e(obs[i], "observation[" + std::to_string(i) + "]");
      require(e, "name");
      require(e, "size");
      ObsEntry entry;
      e.get("name", entry.name);
      e.get("size", entry.size, 1, 1 << 20);
      e.rejectUnknownKeys();
      m.observation.push_back(entry);
    }
    r.get("policy_inputs", m.policy_inputs);
    r.get("encoder_inputs", m.encoder_inputs);
    if (node["hyperparameters"]) m.hyperparameters = YAML::Clone(node["hyperparameters"]);
    const auto prov = r.child("provenance");
    for (const char* key : {"git_commit", "seed", "steps"}) require(prov, key);
    prov.get("git_commit", m.provenance.git_commit);
    unsigned long seed = 0, steps = 0;
    prov.get("seed", seed);
    prov.get("steps", steps);
    m.provenance.seed = seed;
    m.provenance.steps = steps;
    const auto metrics = prov.child("metrics");
    for (const auto& kv : metrics.node()) {
      const auto key = kv.first.as<std::string>();
      double v = 0;
      metrics.get(key, v, -INFINITY, INFINITY);
      m.provenance.metrics[key] = v;
    }
    prov.rejectUnknownKeys();
    const auto w = r.child("weights");
    require(w, "file");
    require(w, "tensors");
    w.get("file", p.weights_file);
    if (p.weights_file.empty() || p.weights_file.find('/') != std::string::npos ||
        p.weights_file == "." || p.weights_file == "..")
      fail("field 'weights.file': value '" + p.weights_file + "' must be a file name inside the "
           "artifact directory");
    const auto tensors = w.child("tensors");
    for (const auto& kv : tensors.node()) {
      const auto name = kv.first.as<std::string>();
      std::vector<double> dims;
      tensors.get(name, dims);
      std::vector<int64_t> shape;
      for (double d : dims) {
        if (d < 0 || d != std::floor(d))
          fail("field 'weights.tensors." + name + "': shape entries must be non-negative integers");
        shape.push_back(static_cast<int64_t>(d));
      }
      p.shapes[name] = shape;
    }
    w.rejectUnknownKeys();
    validateMeta(m);
  } catch (const ArtifactError& e) {
    throw ArtifactError(where + ": " + e.what());
  } catch (const std::exception& e) {  // ConfigError, YAML conversion errors
    throw ArtifactError(where + ": " + e.what());
  }
  return p;
}

}  // namespace

SkillMeta metaFromYaml(const YAML::Node& node, const std::string& where) {
  return parse(node, where).meta;
}

std::function<void(const std::string&)>& detail::artifactSaveHook() {
  static std::function<void(const std::string&)> hook;
  return hook;
}

void saveArtifact(const std::string& dir_in, const SkillMeta& meta, const WeightFile& weights) {
  // Refuse before touching the disk: an artifact that loadArtifact would reject is never written.
  try {
    validateMeta(meta);
    validateWeights(meta, weights);
  } catch (const ArtifactError& e) {
    throw ArtifactError("saving skill artifact '" + dir_in + "': " + e.what());
  }
  const fs::path dir = fs::path(dir_in).lexically_normal();
  const fs::path final_dir = dir.has_filename() ? dir : dir.parent_path();
  const fs::path parent = final_dir.parent_path().empty() ? fs::path(".") : final_dir.parent_path();
  std::string tmpl = (parent / (final_dir.filename().string() + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(&tmpl[0]))
    throw ArtifactError("saving skill artifact '" + dir_in + "': cannot create a temporary "
                        "directory in '" + parent.string() + "': " + std::strerror(errno));
  const fs::path tmp(tmpl);
  fs::path old;
  try {
    std::ostringstream yaml;
    YAML::Emitter em;
    em.SetDoublePrecision(17);
    em << toYaml(meta, weights);
    yaml << em.c_str() << "\n";
    binio::atomicWriteFile((tmp / kMetaFile).string(), yaml.str());
    binio::atomicWriteFile((tmp / kWeightsFile).string(), weights.serialize());
    if (detail::artifactSaveHook()) detail::artifactSaveHook()(tmp.string());
    std::error_code ec;
    if (fs::exists(final_dir)) {
      // rename(2) cannot replace a non-empty directory: move the old one aside first.
      std::string old_tmpl = (parent / (final_dir.filename().string() + ".old-XXXXXX")).string();
      if (!::mkdtemp(&old_tmpl[0]))
        throw std::runtime_error("cannot create '" + old_tmpl + "': " + std::strerror(errno));
      old = old_tmpl;
      fs::rename(final_dir, old);  // onto the empty placeholder
    }
    try {
      fs::rename(tmp, final_dir);
    } catch (...) {
      if (!old.empty()) fs::rename(old, final_dir, ec);  // put the previous artifact back
      old.clear();
      throw;
    }
    if (!old.empty()) fs::remove_all(old, ec);
    // Make the rename itself durable.
    const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    if (!old.empty()) fs::remove_all(old, ec);
    throw ArtifactError("saving skill artifact '" + dir_in + "': " + e.what());
  }
}

Artifact loadArtifact(const std::string& dir) {
  const fs::path d(dir);
  const std::string what = "skill artifact '" + dir + "'";
  if (!fs::is_directory(d)) throw ArtifactError(what + " does not exist or is not a directory");
  const fs::path meta_file = d / kMetaFile;
  if (!fs::exists(meta_file))
    throw ArtifactError(what + ": '" + meta_file.string() + "' is missing");
  YAML::Node node;
  try {
    node = YAML::LoadFile(meta_file.string());
  } catch (const YAML::Exception& e) {
    throw ArtifactError("'" + meta_file.string() + "' is not valid YAML: " + e.what());
  }
  Parsed p = parse(node, "'" + meta_file.string() + "'");
  const fs::path wfile = d / p.weights_file;
  if (!fs::exists(wfile)) throw ArtifactError(what + ": '" + wfile.string() + "' is missing");
  Artifact a;
  a.meta = std::move(p.meta);
  try {
    a.weights = WeightFile::load(wfile.string());
  } catch (const WeightFileError& e) {
    throw ArtifactError(what + ": " + e.what());
  }
  for (const auto& [name, shape] : p.shapes) {
    if (!a.weights.has(name))
      throw ArtifactError(what + ": tensor '" + name + "' listed in skill.yaml is missing from " +
                          p.weights_file);
    if (a.weights.get(name).shape != shape)
      throw ArtifactError(what + ": tensor '" + name + "' has shape " +
                          shapeString(a.weights.get(name).shape) + " in " + p.weights_file +
                          " but skill.yaml says " + shapeString(shape));
  }
  for (const auto& [name, t] : a.weights.tensors())
    if (!p.shapes.count(name))
      throw ArtifactError(what + ": " + p.weights_file + " holds tensor '" + name +
                          "' that skill.yaml does not list");
  try {
    validateWeights(a.meta, a.weights);
  } catch (const ArtifactError& e) {
    throw ArtifactError(what + ": " + e.what());
  }
  return a;
}

}  // namespace mlps_skills
