// goal_smooth: a course of doorway barriers whose door x moves linearly from door_from to
// door_to (paper: 5 doors, 7.5 -> 3.5). Sparse reward like the course; no hidden parameter.
#pragma once

#include "mlps_sim/families/course.h"

namespace mlps_sim {

std::unique_ptr<TaskFamily> createGoalSmoothFamily(const ConfigReader& cfg);

}  // namespace mlps_sim
