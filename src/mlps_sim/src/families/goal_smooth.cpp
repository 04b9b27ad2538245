#include "mlps_sim/families/goal_smooth.h"

namespace mlps_sim {

std::unique_ptr<TaskFamily> createGoalSmoothFamily(const ConfigReader& r) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  int n = 5;
  r.get("n_doors", n, 1, 1000);
  double from = 7.5, to = 3.5;
  r.get("door_from", from, -100.0, 100.0);
  r.get("door_to", to, -100.0, 100.0);
  std::map<std::string, std::unique_ptr<TaskFamily>> families;
  families["goal"] = CourseFamily::makeSubFamily(r, "goal");
  std::vector<CourseBarrierSpec> barriers;
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    barriers.push_back({"goal", {from + t * (to - from)}});
  }
  // The doors must lie in the goal family's range (checked by the family, naming door_x).
  CorridorReward mode;
  CourseRewards rewards;
  CourseFamily::readRewards(r, mode, rewards);
  int steps_per_barrier = 400;
  r.get("steps_per_barrier", steps_per_barrier, 1, 100000);
  int horizon = steps_per_barrier * n;
  r.get("horizon", horizon, 1, 100000000);
  r.rejectUnknownKeys();
  return std::make_unique<CourseFamily>("goal_smooth", std::move(families), std::move(barriers),
                                        corridor, mode, rewards, horizon);
}

}  // namespace mlps_sim
