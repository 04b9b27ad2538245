// The built-in robots and task families. Registration is explicit (not static initialisers) so
// that linking never drops an entry.
#include "mlps_sim/families/box.h"
#include "mlps_sim/families/bridge.h"
#include "mlps_sim/families/coffee_button.h"
#include "mlps_sim/families/coffee_pull.h"
#include "mlps_sim/families/coffee_push.h"
#include "mlps_sim/families/coffee_reach.h"
#include "mlps_sim/families/coffee_return.h"
#include "mlps_sim/families/coffee_smooth.h"
#include "mlps_sim/families/course.h"
#include "mlps_sim/families/forward.h"
#include "mlps_sim/families/gather.h"
#include "mlps_sim/families/goal.h"
#include "mlps_sim/families/goal_smooth.h"
#include "mlps_sim/families/make_coffee.h"
#include "mlps_sim/robots/ant.h"
#include "mlps_sim/robots/gripper.h"
#include "mlps_sim/robots/point.h"

namespace mlps_sim {

RobotRegistry& robotRegistry() {
  static RobotRegistry* r = [] {
    auto* reg = new RobotRegistry("robot");
    reg->add("ant", &AntRobot::create);
    reg->add("point", &PointRobot::create);
    reg->add("gripper", &GripperRobot::create);
    return reg;
  }();
  return *r;
}

TaskFamilyRegistry& taskFamilyRegistry() {
  static TaskFamilyRegistry* r = [] {
    auto* reg = new TaskFamilyRegistry("task family");
    reg->add("goal", &GoalFamily::create);
    reg->add("bridge", &BridgeFamily::create);
    reg->add("gather", &GatherFamily::createTwoCoins);
    reg->add("gather_one_coin", &GatherFamily::createOneCoin);
    reg->add("box", &BoxFamily::create);
    reg->add("course", &CourseFamily::create);
    reg->add("goal_smooth", &createGoalSmoothFamily);
    reg->add("coffee_push", &CoffeePushFamily::create);
    reg->add("coffee_pull", &CoffeePullFamily::create);
    reg->add("coffee_button", &CoffeeButtonFamily::create);
    reg->add("reach", &ReachFamily::create);
    reg->add("return", &ReturnFamily::create);
    reg->add("make_coffee", &MakeCoffeeFamily::create);
    reg->add("coffee_smooth", &CoffeeSmoothFamily::create);
    reg->add("forward", &ForwardFamily::create);
    return reg;
  }();
  return *r;
}

}  // namespace mlps_sim
