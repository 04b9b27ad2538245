// How consistent a trajectory distance is (the paper's appendix argument for DTW over a
// pointwise distance): the coefficient of variation (std / mean) of the distances between
// rollouts of one task, and between rollouts of neighbouring tasks. Episodes of one skill and z
// differ mostly by timing, which DTW warps away and a step-by-step comparison does not. Used by
// the dtw_cv tool.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "mlps_skills/learning/losses.h"

namespace mlps_skills {

struct DistanceSettings {
  int length = 50;  // both trajectories resampled to this many steps first (0: DTW on the raw
                    // ones, the pointwise distance on the longer one's length)
  DtwNormalization norm = DtwNormalization::Mean;  // DTW only, as in the smoothness loss
};

// DTW exactly as the MLPS trainer's smoothness loss computes it (resample, dtw, / (n + m) for
// Mean).
double dtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const DistanceSettings& s);
// Pointwise Euclidean: both resampled to the same length, mean over t of ||a_t - b_t||.
double euclideanDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                         const DistanceSettings& s);

// Population std / mean; NaN for fewer than two values (no variation to measure: e.g. no
// neighbour pairs when a task had no successful rollout) and for a zero mean.
double coefficientOfVariation(const std::vector<double>& v);

struct TrajectoryPair {
  int task_a = 0, episode_a = 0, task_b = 0, episode_b = 0;
  bool same_task = true;
  double dtw = 0.0, euclidean = 0.0;
};

struct DistanceCvResult {
  std::vector<TrajectoryPair> pairs;
  double same_dtw = 0, same_euclidean = 0;            // CV over the same-task pairs
  double neighbour_dtw = 0, neighbour_euclidean = 0;  // CV over the neighbour-task pairs
};

// trajs[t][e]: episode e of task t (rows = time, cols = the compared dims), tasks ordered by
// their hidden parameter. Same-task pairs: every e < e' within a task; neighbour pairs: every
// (e, e') of tasks t and t + 1. Throws std::invalid_argument for an empty trajectory or
// mismatched dims.
DistanceCvResult distanceCv(const std::vector<std::vector<Eigen::MatrixXd>>& trajs,
                            const DistanceSettings& s);

}  // namespace mlps_skills
