// The built-in robots and task families. Registration is explicit (not static initialisers) so
// that linking never drops an entry.
#include "mlps_sim/families/goal.h"
#include "mlps_sim/robots/point.h"

namespace mlps_sim {

RobotRegistry& robotRegistry() {
  static RobotRegistry* r = [] {
    auto* reg = new RobotRegistry("robot");
    reg->add("point", &PointRobot::create);
    return reg;
  }();
  return *r;
}

TaskFamilyRegistry& taskFamilyRegistry() {
  static TaskFamilyRegistry* r = [] {
    auto* reg = new TaskFamilyRegistry("task family");
    reg->add("goal", &GoalFamily::create);
    return reg;
  }();
  return *r;
}

}  // namespace mlps_sim
