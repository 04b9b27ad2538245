// Helpers for the obstacle-course tests: run a scripted controller through an episode and keep
// what each step returned.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_sim/families/corridor.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace test {

// Observation entries every corridor task has.
struct CorridorObs {
  double x, y;  // y relative to the current barrier's midlane
  double coins, y_course, barriers;
};

inline CorridorObs corridorObs(const Env& env) {
  const auto& o = env.observation();
  const auto& l = env.layout();
  return {o[l.entry("x").start], o[l.entry("y").start], o[l.entry("coins").start],
          o[l.entry("y_course").start], o[l.entry("barriers").start]};
}

struct Episode {
  std::vector<StepResult> steps;
  std::vector<CorridorObs> obs;  // after each step
  double total = 0.0;
  const StepResult& last() const { return steps.back(); }
};

// Runs until done or max_steps with action = controller(observation before the step).
inline Episode runEpisode(Env& env,
                          const std::function<std::vector<double>(const CorridorObs&)>& ctl,
                          int max_steps = 1 << 30) {
  Episode e;
  for (int t = 0; t < max_steps && !env.done(); ++t) {
    e.steps.push_back(env.step(ctl(corridorObs(env))));
    e.obs.push_back(corridorObs(env));
    e.total += e.steps.back().reward;
  }
  return e;
}

inline const CorridorTask& corridorTask(const Env& env) {
  return dynamic_cast<const CorridorTask&>(env.task());
}

}  // namespace test
}  // namespace mlps_sim
