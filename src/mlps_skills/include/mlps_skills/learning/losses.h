// Auxiliary encoder losses of MLPS (App. A.1): bilinear InfoNCE between the online and target
// encoders across the meta-batch, and the trajectory-centric smoothness loss (Eq. 1/2).
#pragma once

#include <torch/torch.h>

#include <Eigen/Core>

#include <vector>

namespace mlps_skills {

// CURL-style InfoNCE: logits[i][j] = z[i]^T W z_target[j]; row i's positive is column i, every
// other task in the meta-batch is a negative; loss = mean_i cross_entropy(logits[i], i).
// z_target is treated as a constant (it comes from the EMA target encoder). z, z_target: [C, d],
// W: [d, d]. The per-row max is subtracted first for stability (it does not change the loss).
torch::Tensor infoNceBilinear(const torch::Tensor& z, const torch::Tensor& z_target,
                              const torch::Tensor& W);

// mean over ordered pairs j != k of (||z[j] - z_target[k]||_2 - kappa * D[j][k])^2, where D
// holds trajectory distances (DTW) between task j's and task k's trajectories; z_target is a
// constant. The norm has a 1e-8 floor inside the sqrt so coincident points do not give NaN.
torch::Tensor smoothnessLoss(const torch::Tensor& z, const torch::Tensor& z_target,
                             const Eigen::MatrixXd& distances, double kappa);

enum class DtwNormalization { Sum, Mean };

// Symmetric DTW matrix of a set of trajectories (rows = time, cols = dims). With Mean, each DTW
// is divided by (n + m), the longest warping path, so it is an average per-step distance in the
// units of the state (keeps kappa * DTW on the scale of z whatever the horizon).
Eigen::MatrixXd dtwMatrix(const std::vector<Eigen::MatrixXd>& trajs, DtwNormalization norm);
// Distances between trajs_a[j] and trajs_b[k] (Algorithm 2 pairs any two trajectories).
Eigen::MatrixXd dtwCross(const std::vector<Eigen::MatrixXd>& a,
                         const std::vector<Eigen::MatrixXd>& b, DtwNormalization norm);

}  // namespace mlps_skills
