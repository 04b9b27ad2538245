#include "mlps_skills/learning/losses.h"

#include <stdexcept>
#include <string>

#include "mlps_skills/analysis/dtw.h"

namespace mlps_skills {

torch::Tensor infoNceBilinear(const torch::Tensor& z, const torch::Tensor& z_target,
                              const torch::Tensor& W) {
  torch::Tensor logits = z.mm(W).mm(z_target.detach().t());
  logits = logits - std::get<0>(logits.max(1, true)).detach();
  torch::Tensor labels = torch::arange(z.size(0), torch::kLong);
  return torch::nn::functional::cross_entropy(logits, labels);
}

torch::Tensor smoothnessLoss(const torch::Tensor& z, const torch::Tensor& z_target,
                             const Eigen::MatrixXd& distances, double kappa) {
  const int64_t c = z.size(0);
  if (distances.rows() != c || distances.cols() != c)
    throw std::invalid_argument("smoothnessLoss: distance matrix is " +
                                std::to_string(distances.rows()) + "x" +
                                std::to_string(distances.cols()) + ", expected " +
                                std::to_string(c) + "x" + std::to_string(c));
  if (c < 2) return torch::zeros({}, z.options());
  torch::Tensor diff = z.unsqueeze(1) - z_target.detach().unsqueeze(0);  // [C, C, d]
  torch::Tensor dist = (diff.pow(2).sum(-1) + 1e-8).sqrt();
  Eigen::MatrixXf dt = distances.cast<float>().transpose();  // row-major view for from_blob
  torch::Tensor target = torch::from_blob(dt.data(), {c, c}, torch::kFloat).clone() * kappa;
  torch::Tensor off = 1.0 - torch::eye(c, z.options());
  return ((dist - target).pow(2) * off).sum() / off.sum();
}

Eigen::MatrixXd dtwCross(const std::vector<Eigen::MatrixXd>& a,
                         const std::vector<Eigen::MatrixXd>& b, DtwNormalization norm) {
  Eigen::MatrixXd d(a.size(), b.size());
  std::vector<double> scratch;
  for (size_t j = 0; j < a.size(); ++j)
    for (size_t k = 0; k < b.size(); ++k) {
      double v = dtw(a[j], b[k], scratch);
      if (norm == DtwNormalization::Mean) v /= static_cast<double>(a[j].rows() + b[k].rows());
      d(j, k) = v;
    }
  return d;
}

Eigen::MatrixXd dtwMatrix(const std::vector<Eigen::MatrixXd>& trajs, DtwNormalization norm) {
  const size_t n = trajs.size();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> scratch;
  for (size_t j = 0; j < n; ++j)
    for (size_t k = j + 1; k < n; ++k) {
      double v = dtw(trajs[j], trajs[k], scratch);
      if (norm == DtwNormalization::Mean)
        v /= static_cast<double>(trajs[j].rows() + trajs[k].rows());
      d(j, k) = d(k, j) = v;
    }
  return d;
}

}  // namespace mlps_skills
