// One episode of a z-conditioned policy in an mlps_sim Env, recorded as float arrays ready for
// the replay buffers (row-major, one row per step).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {

struct Episode {
  int obs_dim = 0, act_dim = 0, steps = 0;
  std::vector<float> obs, action, reward, next_obs, terminal;  // terminal: done and not truncated
  double ret = 0.0;
  // Success at some step (MetaWorld's measure, and where a skill call ends), and at the last
  // step. They differ only for families whose episodes run on after success (the coffee ones).
  bool success = false, success_at_end = false;
  std::string reason;
  // Rows = steps + 1 (initial observation then each next observation), cols = `dims`.
  Eigen::MatrixXd states(const std::vector<int>& dims) const;
};

// Runs from env.reset(params, seed) for at most max_steps (the episode is cut there, not
// terminal). z may be empty (discrete skills). The policy reads, and the episode records, only
// the observation indices `obs_select` (empty: the whole observation): a skill trained on one
// family sees the same inputs in a course, whose course-wide entries it must not read.
Episode rollout(mlps_sim::Env& env, const mlps_sim::TaskParams& params, std::uint64_t seed,
                EigenTanhGaussianPolicy& policy, const std::vector<float>& z, bool deterministic,
                std::mt19937_64& rng, int max_steps, const std::vector<int>& obs_select);

// Books one step's outcome into e (return, success at any step and at the last step, end).
void recordStep(Episode& e, const mlps_sim::StepResult& r);
// Appends the transition (obs, action, r, next_obs) to e's rows and books r (recordStep).
void recordTransition(Episode& e, const std::vector<float>& obs, const float* action,
                      const mlps_sim::StepResult& r, const std::vector<float>& next_obs);

// out = o[idx] as floats (idx empty: all of o).
void selectObservation(const std::vector<double>& o, const std::vector<int>& idx,
                       std::vector<float>& out);

// The layout of the named entries of `full` in the given order (empty names: `full`): what a
// policy reading only those entries sees. Throws std::invalid_argument naming an unknown entry.
mlps_sim::ObsLayout selectLayout(const mlps_sim::ObsLayout& full,
                                 const std::vector<std::string>& names);

}  // namespace mlps_skills
