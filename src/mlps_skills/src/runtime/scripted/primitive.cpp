#include "mlps_skills/runtime/scripted/primitive.h"

namespace mlps_skills {

PrimitiveSkill::PrimitiveSkill(SkillInfo info) : info_(std::move(info)) { validateInfo(info_); }

std::unique_ptr<Skill> PrimitiveSkill::create(const SkillInfo& info, double gain,
                                              const mlps_sim::ConfigReader& r) {
  (void)gain;
  r.rejectUnknownKeys();
  return std::make_unique<PrimitiveSkill>(info);
}

void PrimitiveSkill::act(const std::vector<double>&, std::vector<double>& a) { a = z_; }

}  // namespace mlps_skills
