// A skill: a closed-loop low-level controller pi_k(a | s, z), parameterized by z (or not, for a
// discrete skill). The TPAMDP and skill_server drive it as begin(z), then act(obs) each step
// until its duration T, its subtask ends (StepResult.subtask_done) or the episode ends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/env.h"
#include "mlps_sim/observation.h"
#include "mlps_sim/registry.h"

namespace mlps_skills {

enum class SkillKind { Parameterized, Discrete };

const char* toString(SkillKind kind);
// Throws std::invalid_argument naming the allowed values.
SkillKind skillKindFromString(const std::string& s);

struct SkillInfo {
  std::string name;  // unique within a library
  SkillKind kind = SkillKind::Parameterized;
  int z_dim = 0;                // 0 for a discrete skill
  std::vector<double> z_lower;  // per-dimension bounds of z (the t% central range for MLPS skills)
  std::vector<double> z_upper;
  int duration = 100;  // T: low-level steps per call at most
  // A call goes on past its subtask's end to `duration` (LearnedSkill's run_to_duration), so a
  // caller must not end it there itself (hps_node otherwise cancels a call at its subtask's end).
  bool run_to_duration = false;
};

class Skill {
 public:
  virtual ~Skill() = default;

  virtual const SkillInfo& info() const = 0;
  // Resolves the observation dims this skill reads; called whenever the env's layout may have
  // changed (after a reset). Throws std::invalid_argument naming a missing layout entry.
  virtual void bind(const mlps_sim::ObsLayout& layout) = 0;
  // Starts a call with parameter z (length z_dim, inside the bounds; empty for discrete skills).
  virtual void begin(const std::vector<double>& z) = 0;
  // One control step: writes the primitive action (resized to the robot's action dim).
  virtual void act(const std::vector<double>& obs, std::vector<double>& action) = 0;
  // Whether the call has reached its own end after a step. Default: the env says the subtask
  // (barrier) is done, which is how skills report success in the obstacle course and coffee.
  virtual bool finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const {
    (void)obs;
    return r.subtask_done;
  }
};

// Throws std::invalid_argument if z has the wrong length, a non-finite entry, or (when
// check_bounds) an entry outside the bounds; the message names the skill, the index and range.
void validateZ(const SkillInfo& info, const std::vector<double>& z, bool check_bounds = true);

// Checks an info for consistency (bounds lengths = z_dim, lower <= upper, duration >= 1).
void validateInfo(const SkillInfo& info);

// Factories get the skill's YAML entry (name, kind and their own keys). Kind `scripted` picks a
// controller by its `controller` key (runtime/scripted/); kind `learned` is a LearnedSkill
// loading an artifact. Both are registered in src/registries.cpp.
using SkillRegistry = mlps_sim::Registry<Skill, const mlps_sim::ConfigReader&>;
SkillRegistry& skillRegistry();

}  // namespace mlps_skills
