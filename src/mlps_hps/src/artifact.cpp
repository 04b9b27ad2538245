#include "mlps_hps/artifact.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mlps_hps/experiment.h"
#include "mlps_sim/common/threads.h"

namespace mlps_hps {

namespace fs = std::filesystem;

void saveArtifact(const std::string& dir, const ArtifactMeta& m, PamdpAgent& agent) {
  // Written beside and renamed into place, so that a reader never sees half an artifact.
  const fs::path final_dir(dir);
  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = final_dir.string() + ".tmp-" + pid;
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "mlps_hps/1";
  out << YAML::Key << "algorithm" << YAML::Value << m.algorithm;
  out << YAML::Key << "state" << YAML::Value << YAML::Flow << m.state;
  out << YAML::Key << "state_dim" << YAML::Value << m.state_dim;
  out << YAML::Key << "skills" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : m.skills) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name << YAML::Key
        << "kind" << YAML::Value << mlps_skills::toString(s.kind) << YAML::Key << "z_dim"
        << YAML::Value << s.z_dim << YAML::Key << "z_lower" << YAML::Value << YAML::Flow
        << s.z_lower << YAML::Key << "z_upper" << YAML::Value << YAML::Flow << s.z_upper
        << YAML::Key << "duration" << YAML::Value << s.duration << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "agent" << YAML::Value
      << (m.agent ? m.agent : YAML::Node(YAML::NodeType::Map));
  out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap << YAML::Key << "blas_core"
      << YAML::Value << mlps_sim::blasCoreName() << YAML::EndMap;
  out << YAML::EndMap;
  std::ofstream(tmp / "hps.yaml") << out.c_str() << "\n";
  torch::serialize::OutputArchive a;
  agent.saveWeights(a);
  a.save_to((tmp / "weights.pt").string());
  // rename(2) cannot replace a non-empty directory: the previous artifact is moved aside and
  // removed only once the new one is in place, so a kill in between leaves it as <dir>.old-<pid>
  // (the trainer's next start renames it back: mlps_skills::cleanStaleTemporaries).
  const fs::path old = final_dir.string() + ".old-" + pid;
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(tmp, final_dir);
  fs::remove_all(old);
}

ArtifactMeta readArtifactMeta(const std::string& dir) {
  const fs::path file = fs::path(dir) / "hps.yaml";
  if (!fs::exists(file)) throw ArtifactError("HPS artifact '" + dir + "' has no hps.yaml");
  ArtifactMeta m;
  try {
    YAML::Node n = YAML::LoadFile(file.string());
    m.algorithm = n["algorithm"].as<std::string>();
    m.state = n["state"].as<std::vector<std::string>>();
    m.state_dim = n["state_dim"].as<int>();
    for (const auto& s : n["skills"]) {
      mlps_skills::SkillInfo i;
      i.name = s["name"].as<std::string>();
      i.kind = mlps_skills::skillKindFromString(s["kind"].as<std::string>());
      i.z_dim = s["z_dim"].as<int>();
      i.z_lower = s["z_lower"].as<std::vector<double>>();
      i.z_upper = s["z_upper"].as<std::vector<double>>();
      i.duration = s["duration"].as<int>();
      m.skills.push_back(i);
    }
    m.agent = n["agent"];
    if (const YAML::Node core = n["provenance"]["blas_core"]) m.blas_core = core.as<std::string>();
  } catch (const std::exception& e) {
    throw ArtifactError("HPS artifact '" + file.string() + "' is malformed: " + e.what());
  }
  return m;
}

namespace {
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}
bool close(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-6 * (1.0 + std::abs(a[i]))) return false;
  return true;
}
}  // namespace

void checkArtifact(const ArtifactMeta& m, const std::vector<std::string>& state, int state_dim,
                   const std::vector<mlps_skills::SkillInfo>& skills) {
  auto fail = [](const std::string& what) {
    throw ArtifactError("HPS artifact does not match the configuration: " + what);
  };
  if (m.state != state) {
    fail("state layout is [" + mlps_sim::joinStrings(m.state) + "] in the artifact but [" +
         mlps_sim::joinStrings(state) + "] configured");
  }
  if (m.state_dim != state_dim) {
    fail("state dim is " + std::to_string(m.state_dim) + " in the artifact but " +
         std::to_string(state_dim) + " configured");
  }
  if (m.skills.size() != skills.size()) {
    std::vector<std::string> a, b;
    for (const auto& s : m.skills) a.push_back(s.name);
    for (const auto& s : skills) b.push_back(s.name);
    fail("the artifact has " + std::to_string(m.skills.size()) + " skills [" +
         mlps_sim::joinStrings(a) + "] but " + std::to_string(skills.size()) + " are configured [" +
         mlps_sim::joinStrings(b) + "]");
  }
  for (std::size_t k = 0; k < skills.size(); ++k) {
    const auto& a = m.skills[k];
    const auto& b = skills[k];
    const std::string at = "skill k = " + std::to_string(k) + ": ";
    if (a.name != b.name)
      fail(at + "name '" + a.name + "' in the artifact, '" + b.name + "' configured");
    if (a.kind != b.kind) {
      fail(at + "'" + a.name + "' kind " + mlps_skills::toString(a.kind) + " in the artifact, " +
           mlps_skills::toString(b.kind) + " configured");
    }
    if (a.z_dim != b.z_dim) {
      fail(at + "'" + a.name + "' z_dim " + std::to_string(a.z_dim) + " in the artifact, " +
           std::to_string(b.z_dim) + " configured");
    }
    if (!close(a.z_lower, b.z_lower) || !close(a.z_upper, b.z_upper)) {
      fail(at + "'" + a.name + "' bounds " + list(a.z_lower) + ".." + list(a.z_upper) +
           " in the artifact, " + list(b.z_lower) + ".." + list(b.z_upper) + " configured");
    }
    if (a.duration != b.duration) {
      fail(at + "'" + a.name + "' duration " + std::to_string(a.duration) + " in the artifact, " +
           std::to_string(b.duration) + " configured");
    }
  }
}

std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir,
                                         const std::vector<std::string>& state,
                                         const AgentContext& ctx) {
  ArtifactMeta m = readArtifactMeta(dir);
  checkArtifact(m, state, ctx.state_dim, ctx.skills);
  YAML::Node agent_cfg = m.agent ? YAML::Clone(m.agent) : YAML::Node(YAML::NodeType::Map);
  agent_cfg["algorithm"] = m.algorithm;
  auto agent =
      agentRegistry().create(m.algorithm, ctx, mlps_sim::ConfigReader(agent_cfg, "hps.yaml:agent"));
  torch::serialize::InputArchive a;
  a.load_from((fs::path(dir) / "weights.pt").string());
  agent->loadWeights(a);
  return agent;
}

std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir, const ExperimentRun& run) {
  return loadArtifact(dir, run.experiment.tpamdp.state, agentContext(run.experiment, *run.tpamdp));
}

}  // namespace mlps_hps
