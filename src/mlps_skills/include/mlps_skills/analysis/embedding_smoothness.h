// The smoothness of a learned skill's latent space, measured after training as the paper's
// Eq. (dtw) states it: how well the distance of two tasks' latents |z_i - z_j| matches the DTW
// distance of the trajectories those latents produce. Used by mlps_eval --smoothness (the
// paper's smoothness experiment compares skills by this number).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "mlps_skills/analysis/distance_cv.h"

namespace mlps_skills {

struct EmbeddingSmoothness {
  int pairs = 0;
  // Mean over the pairs i < j of (|z_i - z_j| - kappa DTW_ij)^2: the training loss, which
  // depends on the scale of z (an OPML latent has no reason to match kappa DTW).
  double loss = 0.0;
  // The same with both distances divided by their mean over the pairs: scale-free, so skills
  // trained with and without the loss (and with any kappa) compare. 0 when the latent distances
  // are proportional to the DTW distances.
  double normalized_loss = 0.0;
  double mean_z_distance = 0.0, mean_dtw = 0.0;
};

// z[i]: the latent of task i, trajs[i]: the state trajectory it produced (rows = time, cols = the
// DTW dims), compared by dtwDistance under `s`. Throws std::invalid_argument for fewer than two
// tasks, mismatched sizes or latent dims, or all distances zero (nothing to normalise by).
EmbeddingSmoothness embeddingSmoothness(const std::vector<std::vector<double>>& z,
                                        const std::vector<Eigen::MatrixXd>& trajs,
                                        const DistanceSettings& s, double kappa);

}  // namespace mlps_skills
