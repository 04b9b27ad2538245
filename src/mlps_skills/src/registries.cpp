// The built-in skill kinds and scripted controllers. Registration is explicit (not static
// initialisers) so that linking never drops an entry; test_registries.cpp sweeps every entry.
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/scripted/box.h"
#include "mlps_skills/runtime/scripted/bridge.h"
#include "mlps_skills/runtime/scripted/coffee.h"
#include "mlps_skills/runtime/scripted/doorway.h"
#include "mlps_skills/runtime/scripted/gather.h"
#include "mlps_skills/runtime/scripted/primitive.h"
#include "mlps_skills/runtime/scripted/waypoint.h"
#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

SkillRegistry& skillRegistry() {
  static SkillRegistry* r = [] {
    auto* reg = new SkillRegistry("skill kind");
    reg->add("scripted", &makeScriptedSkill);  // a controller below (scripted_skill.h)
    reg->add("learned", &makeLearnedSkill);    // an artifact (learned_skill.h)
    return reg;
  }();
  return *r;
}

namespace {
template <CoffeeMove M>
std::unique_ptr<Skill> coffee(const SkillInfo& info, double, const mlps_sim::ConfigReader& r) {
  return CoffeeSkill::create(M, info, r);
}
}  // namespace

const std::vector<ScriptedController>& scriptedControllers() {
  // name, default z_dim, default duration, z_dim configurable, factory, robot
  static const std::vector<ScriptedController> controllers = {
      {"doorway", 1, 150, false, &DoorwaySkill::create},
      {"bridge", 1, 150, false, &BridgeSkill::create},
      {"gather", 2, 200, false, &GatherSkill::create},
      {"box", 0, 200, false, &BoxSkill::create},
      {"waypoint", 2, 60, false, &WaypointSkill::create},
      {"primitive", 2, 1, true, &PrimitiveSkill::create},
      {"coffee_push", 2, 500, false, coffee<CoffeeMove::Push>, "gripper"},
      {"coffee_pull", 2, 500, false, coffee<CoffeeMove::Pull>, "gripper"},
      {"coffee_button", 2, 500, false, coffee<CoffeeMove::Button>, "gripper"},
      {"coffee_reach", 0, 500, false, coffee<CoffeeMove::Reach>, "gripper"},
      {"coffee_return", 0, 500, false, coffee<CoffeeMove::Return>, "gripper"},
  };
  return controllers;
}

}  // namespace mlps_skills
