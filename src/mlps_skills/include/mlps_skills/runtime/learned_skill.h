// A skill learned by MLPS / SAC: loads a skill artifact (skill.yaml + weights.bin) and acts
// through the Eigen tanh-Gaussian policy (the fast inference path, a few us per step).
//
// Hot reload: stageReload() / reloadIfChanged() load a new artifact next to the running one;
// the new weights (and bounds) take effect at the next applyStaged() — the skill server calls it
// between goals only, so an active goal keeps the weights it started with.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/runtime/policy_eigen.h"
#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

struct LearnedSkillConfig {
  std::string name;           // default: the artifact's name
  std::string artifact;       // artifact directory
  int duration = 0;           // 0: the artifact's duration
  bool deterministic = true;  // tanh(mean) (deployment); false samples (exploration)
  std::uint64_t seed = 0;     // for stochastic actions
  // true: a call runs its whole duration, past its subtask's end, and succeeds if the subtask
  // ended on the way. A MetaWorld-trained push goes on to let go of the mug and back off, which
  // a skill chained after it needs; false (default): the call ends with its subtask.
  bool run_to_duration = false;
};

// Identity of the files of an artifact on disk (saveArtifact replaces the directory, so a new
// artifact has a new inode even within one mtime tick).
struct ArtifactStamp {
  std::uint64_t inode = 0, size = 0;
  std::int64_t mtime_ns = 0;
  bool exists = false;
  bool operator==(const ArtifactStamp& o) const {
    return inode == o.inode && size == o.size && mtime_ns == o.mtime_ns && exists == o.exists;
  }
  bool operator!=(const ArtifactStamp& o) const { return !(*this == o); }
};
ArtifactStamp artifactStamp(const std::string& dir);

class LearnedSkill : public Skill {
 public:
  // Throws ArtifactError (missing/corrupt artifact) or std::invalid_argument.
  explicit LearnedSkill(const LearnedSkillConfig& cfg);

  const SkillInfo& info() const override { return info_; }
  const SkillMeta& meta() const { return meta_; }
  const std::string& artifactDir() const { return cfg_.artifact; }
  // Needs every policy input of the artifact in the env's layout with the same size.
  void bind(const mlps_sim::ObsLayout& layout) override;
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;
  bool finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const override;

  // Loads the artifact now and stages it; throws ArtifactError (the running weights are kept)
  // if it is broken or no longer fits (other z_dim, action_dim or policy inputs).
  void stageReload();
  // stageReload() if the files changed since the last load; true when something was staged.
  // A broken new artifact throws once per change (and is not retried until it changes again).
  bool reloadIfChanged();
  bool hasStaged() const;
  // Swaps in the staged artifact; true if one was applied. Call between goals only.
  bool applyStaged();
  // Which artifact is in use: 1 after construction, +1 per applyStaged() that swapped one in.
  int generation() const { return generation_; }

 private:
  struct Loaded {
    SkillMeta meta;
    std::unique_ptr<EigenTanhGaussianPolicy> policy;
    ArtifactStamp stamp;
  };
  Loaded load() const;
  void install(Loaded l);

  LearnedSkillConfig cfg_;
  int call_steps_ = 0;                 // act() calls since begin()
  mutable bool subtask_seen_ = false;  // run_to_duration: the subtask ended during this call
  SkillInfo info_;
  SkillMeta meta_;
  std::unique_ptr<EigenTanhGaussianPolicy> policy_;
  ArtifactStamp stamp_, seen_;  // loaded, and last one looked at (also when it failed)
  std::vector<int> obs_idx_;    // env observation index of each policy input
  std::vector<float> in_, z_;
  std::mt19937_64 rng_;
  int generation_ = 0;
  mutable std::mutex staged_mutex_;  // staging runs on a timer/service thread
  std::unique_ptr<Loaded> staged_;
};

// Factory for kind `learned`: {name, kind: learned, artifact, duration, deterministic, seed}.
// A relative artifact path resolves against the library's base directory (see setSkillBaseDir).
std::unique_ptr<Skill> makeLearnedSkill(const mlps_sim::ConfigReader& cfg);

// Base of relative `artifact` paths (default: the working directory).
void setSkillBaseDir(const std::string& dir);
const std::string& skillBaseDir();

// Every artifact directory (one holding skill.yaml) directly under `dir`, in `order` when given
// (names of sub-directories; all must exist), else sorted by name. That order defines k.
// Folders with neither skill.yaml nor weights.bin (checkpoint/, ...) and saveArtifact's
// temporaries are not artifacts. Throws std::invalid_argument naming a missing entry, an empty
// directory, or a folder with weights.bin but no skill.yaml.
std::vector<std::string> artifactDirs(const std::string& dir,
                                      const std::vector<std::string>& order = {});

class SkillLibrary;
// A library of LearnedSkills, one per artifactDirs(dir, order) entry, k in that order; each is
// served under the name in its skill.yaml. Throws std::invalid_argument naming the folder of an
// artifact that does not load (and why), or every skill name that two or more folders hold
// (naming the folders): choose one per name with `order`.
SkillLibrary loadArtifactLibrary(const std::string& dir, const std::vector<std::string>& order = {},
                                 bool deterministic = true);

}  // namespace mlps_skills
