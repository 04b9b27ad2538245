// Coverage of a skill's parameter space: for each task, is there a z inside the skill's bounds
// that solves it? That is what a high-level policy choosing z (HPS) can reach, independently of
// how well the context encoder infers z in meta-test.
#pragma once

#include <cstdint>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_skills/learning/bounds.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {

struct ZSweepTask {
  mlps_sim::TaskParams params;
  std::vector<double> best_z;  // the grid z with the highest return (the first of equals)
  double best_return = 0;
  bool solved = false;     // some grid z succeeded
  int solving_points = 0;  // how many grid z succeeded
};

struct ZSweepResult {
  std::vector<ZSweepTask> tasks;
  int grid_points = 0;  // z evaluated per task
  double coverage = 0;  // fraction of tasks solved by some grid z
  double mean_best_return = 0;
};

// The z of a regular grid with `per_dim` points per dimension spanning [lower, upper] (one point
// per dim = the centre). Throws std::invalid_argument for per_dim < 1 or more than 100000 points.
std::vector<std::vector<double>> zGrid(const ParamBounds& bounds, int per_dim);

// Deterministic episodes (mean actions) of every grid z on every task, each from
// env.reset(task, seed + task index), up to the env's horizon; the policy reads the observation
// indices obs_select (rollout(); empty = all).
ZSweepResult sweepZ(mlps_sim::Env& env, EigenTanhGaussianPolicy& policy, const ParamBounds& bounds,
                    int per_dim, const std::vector<mlps_sim::TaskParams>& tasks, std::uint64_t seed,
                    const std::vector<int>& obs_select);

}  // namespace mlps_skills
