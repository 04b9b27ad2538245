#include "mlps_skills/runtime/learned_skill.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "mlps_skills/runtime/skill_library.h"

namespace fs = std::filesystem;

namespace mlps_skills {

namespace {

std::string& baseDir() {
  static std::string d;
  return d;
}

}  // namespace

void setSkillBaseDir(const std::string& dir) { baseDir() = dir; }
const std::string& skillBaseDir() { return baseDir(); }

ArtifactStamp artifactStamp(const std::string& dir) {
  ArtifactStamp s;
  struct stat d {
  }, w{};
  // The directory inode changes at every saveArtifact (rename of a fresh directory); the
  // weights' size and mtime catch an artifact edited in place.
  if (::stat(dir.c_str(), &d) != 0) return s;
  if (::stat((fs::path(dir) / "weights.bin").c_str(), &w) != 0) return s;
  s.exists = true;
  s.inode = static_cast<std::uint64_t>(d.st_ino) * 1000003u + static_cast<std::uint64_t>(w.st_ino);
  s.size = static_cast<std::uint64_t>(w.st_size);
  s.mtime_ns = static_cast<std::int64_t>(w.st_mtim.tv_sec) * 1000000000LL + w.st_mtim.tv_nsec;
  return s;
}

LearnedSkill::LearnedSkill(const LearnedSkillConfig& cfg) : cfg_(cfg), rng_(cfg.seed) {
  if (cfg_.artifact.empty())
    throw std::invalid_argument("learned skill: no artifact directory given");
  if (cfg_.duration < 0)
    throw std::invalid_argument("learned skill: duration " + std::to_string(cfg_.duration) +
                                " must be >= 0 (0: the artifact's)");
  install(load());  // generation 1: the artifact found at construction
}

LearnedSkill::Loaded LearnedSkill::load() const {
  Loaded l;
  l.stamp = artifactStamp(cfg_.artifact);
  Artifact a = loadArtifact(cfg_.artifact);
  l.policy = std::make_unique<EigenTanhGaussianPolicy>(a.weights);
  l.meta = std::move(a.meta);
  if (meta_.z_dim != 0 || !meta_.policy_inputs.empty()) {  // a reload: must fit the running one
    const std::string who = "reloading skill '" + info_.name + "' from '" + cfg_.artifact + "': ";
    if (l.meta.z_dim != meta_.z_dim || l.meta.action_dim != meta_.action_dim)
      throw ArtifactError(who + "the new artifact has z_dim " + std::to_string(l.meta.z_dim) +
                          " and action_dim " + std::to_string(l.meta.action_dim) +
                          "; the loaded one " + std::to_string(meta_.z_dim) + " and " +
                          std::to_string(meta_.action_dim));
    if (l.meta.policy_inputs != meta_.policy_inputs ||
        l.meta.observation.size() != meta_.observation.size())
      throw ArtifactError(who +
                          "the new artifact reads other observation entries (policy_inputs "
                          "or layout changed)");
  }
  return l;
}

void LearnedSkill::install(Loaded l) {
  meta_ = std::move(l.meta);
  policy_ = std::move(l.policy);
  stamp_ = seen_ = l.stamp;
  info_.name = cfg_.name.empty() ? meta_.name : cfg_.name;
  info_.kind = skillKindFromString(meta_.kind);
  info_.z_dim = meta_.z_dim;
  info_.z_lower = meta_.bounds.lower;
  info_.z_upper = meta_.bounds.upper;
  info_.duration = cfg_.duration > 0 ? cfg_.duration : meta_.duration;
  info_.run_to_duration = cfg_.run_to_duration;
  validateInfo(info_);
  in_.assign(policy_->obsDim(), 0.0f);
  z_.assign(info_.z_dim, 0.0f);
  ++generation_;
}

void LearnedSkill::bind(const mlps_sim::ObsLayout& layout) {
  std::vector<int> idx;
  for (const auto& name : meta_.policy_inputs) {
    const mlps_sim::LayoutEntry& e = layout.entry(name);  // throws naming the known entries
    const auto it = std::find_if(meta_.observation.begin(), meta_.observation.end(),
                                 [&](const ObsEntry& o) { return o.name == name; });
    if (it == meta_.observation.end() || it->size != e.size)
      throw std::invalid_argument("skill '" + info_.name + "': observation entry '" + name +
                                  "' has size " + std::to_string(e.size) + " in the env but " +
                                  std::to_string(it == meta_.observation.end() ? 0 : it->size) +
                                  " in the artifact (trained on robot " + meta_.robot +
                                  ", family " + meta_.family + ")");
    for (int i = 0; i < e.size; ++i) idx.push_back(e.start + i);
  }
  obs_idx_ = std::move(idx);
}

void LearnedSkill::begin(const std::vector<double>& z) {
  validateZ(info_, z, false);
  call_steps_ = 0;
  subtask_seen_ = false;
  for (int i = 0; i < info_.z_dim; ++i) z_[i] = static_cast<float>(z[i]);
}

void LearnedSkill::act(const std::vector<double>& obs, std::vector<double>& action) {
  if (obs_idx_.size() != in_.size())
    throw std::logic_error("skill '" + info_.name + "' used before bind()");
  for (size_t i = 0; i < obs_idx_.size(); ++i) in_[i] = static_cast<float>(obs.at(obs_idx_[i]));
  ++call_steps_;
  const Eigen::VectorXf& a = policy_->act(in_.data(), z_.data(), cfg_.deterministic, rng_);
  action.resize(static_cast<size_t>(a.size()));
  for (int i = 0; i < a.size(); ++i) action[i] = policy_->actionScale() * a[i];
}

void LearnedSkill::stageReload() {
  Loaded l;
  try {
    l = load();
  } catch (...) {
    std::lock_guard<std::mutex> lock(staged_mutex_);
    seen_ = artifactStamp(cfg_.artifact);
    throw;
  }
  std::lock_guard<std::mutex> lock(staged_mutex_);
  seen_ = l.stamp;
  staged_ = std::make_unique<Loaded>(std::move(l));
}

bool LearnedSkill::reloadIfChanged() {
  const ArtifactStamp now = artifactStamp(cfg_.artifact);
  {
    std::lock_guard<std::mutex> lock(staged_mutex_);
    if (!now.exists || now == seen_) return false;
  }
  stageReload();
  return true;
}

bool LearnedSkill::hasStaged() const {
  std::lock_guard<std::mutex> lock(staged_mutex_);
  return staged_ != nullptr;
}

bool LearnedSkill::applyStaged() {
  std::unique_ptr<Loaded> l;
  {
    std::lock_guard<std::mutex> lock(staged_mutex_);
    l = std::move(staged_);
  }
  if (!l) return false;
  const ArtifactStamp seen = seen_;
  const std::vector<int> idx = obs_idx_;
  install(std::move(*l));
  seen_ = seen;
  obs_idx_ = idx;  // same policy inputs (checked at load): the binding stays valid
  return true;
}

bool LearnedSkill::finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const {
  (void)obs;
  if (!cfg_.run_to_duration) return r.subtask_done;
  subtask_seen_ = subtask_seen_ || r.subtask_done;
  return subtask_seen_ && call_steps_ >= info_.duration;
}

std::unique_ptr<Skill> makeLearnedSkill(const mlps_sim::ConfigReader& r) {
  LearnedSkillConfig c;
  std::string kind;
  r.getChoice("kind", kind, {"learned"});
  r.get("name", c.name);
  r.get("artifact", c.artifact);
  if (c.artifact.empty()) r.fail("artifact", "", "the path of a skill artifact directory");
  if (fs::path(c.artifact).is_relative() && !skillBaseDir().empty())
    c.artifact = (fs::path(skillBaseDir()) / c.artifact).string();
  r.get("duration", c.duration, 0, 1000000);
  r.get("deterministic", c.deterministic);
  r.get("run_to_duration", c.run_to_duration);
  unsigned long seed = 0;
  r.get("seed", seed);
  c.seed = seed;
  r.rejectUnknownKeys();
  try {
    return std::make_unique<LearnedSkill>(c);
  } catch (const std::exception& e) {
    throw mlps_sim::ConfigError("config '" + r.path() + "': " + e.what());
  }
}

std::vector<std::string> artifactDirs(const std::string& dir,
                                      const std::vector<std::string>& order) {
  if (!fs::is_directory(dir))
    throw std::invalid_argument("skill directory '" + dir + "' does not exist");
  std::vector<std::string> out;
  if (!order.empty()) {
    for (const auto& name : order) {
      const fs::path p = fs::path(dir) / name;
      if (!fs::exists(p / "skill.yaml"))
        throw std::invalid_argument("skill directory '" + dir + "': no artifact '" + name +
                                    "' (missing " + (p / "skill.yaml").string() + ")");
      out.push_back(p.string());
    }
    return out;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    // saveArtifact's temporary and old directories are not artifacts.
    if (n.find(".tmp-") != std::string::npos || n.find(".old-") != std::string::npos) continue;
    if (!e.is_directory()) continue;
    const bool meta = fs::exists(e.path() / "skill.yaml");
    // A folder with the weights but no skill.yaml is a broken artifact, not some other folder
    // (checkpoint/, figures/): skipping it would serve the rest without a word about it.
    if (!meta && fs::exists(e.path() / "weights.bin"))
      throw std::invalid_argument("skill directory '" + dir + "': folder '" + n +
                                  "' is a broken artifact: it has weights.bin but no skill.yaml");
    if (meta) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw std::invalid_argument("skill directory '" + dir +
                                "' holds no artifact (no */skill.yaml)");
  return out;
}

SkillLibrary loadArtifactLibrary(const std::string& dir, const std::vector<std::string>& order,
                                 bool deterministic) {
  std::vector<std::unique_ptr<LearnedSkill>> skills;
  std::map<std::string, std::vector<std::string>> folders;  // skill name -> folders holding it
  for (const auto& d : artifactDirs(dir, order)) {
    LearnedSkillConfig c;
    c.artifact = d;
    c.deterministic = deterministic;
    const std::string folder = fs::path(d).filename().string();
    try {
      skills.push_back(std::make_unique<LearnedSkill>(c));
    } catch (const std::exception& e) {
      throw std::invalid_argument("skill directory '" + dir + "': folder '" + folder +
                                  "' is a broken artifact: " + e.what());
    }
    folders[skills.back()->info().name].push_back(folder);
  }
  // A server serves one skill per name (the skill's, from skill.yaml), so two folders of one
  // name are refused, every such name at once, rather than serving whichever came first.
  std::string clashes;
  for (const auto& [name, fs_of_name] : folders) {
    if (fs_of_name.size() < 2) continue;
    clashes += std::string(clashes.empty() ? "" : "; ") + "'" + name + "' in folders " +
               mlps_sim::joinStrings(fs_of_name);
  }
  if (!clashes.empty())
    throw std::invalid_argument(
        "skill directory '" + dir + "' has more than one artifact of a skill name (" + clashes +
        "); a server serves one skill per name: list one folder per name in skill_order (folder "
        "names, in k order), or point skill_dir at a directory of one artifact per skill");
  SkillLibrary lib;
  for (auto& s : skills) lib.add(std::move(s));
  return lib;
}

}  // namespace mlps_skills
