// Scripted controller `primitive` (scripted_skill.h): the action is z itself, for one step (T = 1).
// Flat SAC on the primitive action space is HPS over this single skill.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

class PrimitiveSkill : public Skill {
 public:
  explicit PrimitiveSkill(SkillInfo info);
  // No keys of its own (z_dim is read with the common part); the gain is unused.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  const SkillInfo& info() const override { return info_; }
  void bind(const mlps_sim::ObsLayout&) override {}
  void begin(const std::vector<double>& z) override { z_ = z; }
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  SkillInfo info_;
  std::vector<double> z_;
};

}  // namespace mlps_skills
