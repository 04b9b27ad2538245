// Trajectory distances for the MLPS smoothness loss (Sec. 3.1): exact dynamic time warping over
// the configured state dims, the pointwise distance it is compared against, and resampling.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace mlps_skills {

// Exact DTW with Euclidean cell cost: rows are time steps, cols are dims (both inputs must have
// the same number of cols and at least one row; throws std::invalid_argument otherwise).
// Returns the minimal sum of cell costs over monotone warping paths from (0,0) to (n-1,m-1).
// O(n*m) time, O(m) memory.
double dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Same, reusing `scratch` for the two rolling rows so repeated calls do not allocate.
double dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::vector<double>& scratch);

// Pointwise Euclidean distance: sum over t of ||a_t - b_t||, after resampling the shorter
// trajectory to the longer one's length (what "comparing trajectories step by step" means).
double pointwiseDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Linear interpolation in time to `length` rows (length >= 1; first and last rows are kept).
// Used by the sequential encoder of Algorithm 2, which takes fixed-length trajectories.
Eigen::MatrixXd resampleTrajectory(const Eigen::MatrixXd& traj, int length);

}  // namespace mlps_skills
