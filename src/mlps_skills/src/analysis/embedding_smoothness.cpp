#include "mlps_skills/analysis/embedding_smoothness.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mlps_skills {

EmbeddingSmoothness embeddingSmoothness(const std::vector<std::vector<double>>& z,
                                        const std::vector<Eigen::MatrixXd>& trajs,
                                        const DistanceSettings& s, double kappa) {
  const size_t n = z.size();
  if (n < 2 || trajs.size() != n)
    throw std::invalid_argument("embeddingSmoothness: " + std::to_string(n) + " latents and " +
                                std::to_string(trajs.size()) +
                                " trajectories (need the same number, at least 2)");
  std::vector<double> dz, dd;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (z[i].size() != z[j].size() || z[i].empty())
        throw std::invalid_argument("embeddingSmoothness: latent " + std::to_string(i) +
                                    " has dim " + std::to_string(z[i].size()) + ", latent " +
                                    std::to_string(j) + " dim " + std::to_string(z[j].size()));
      double sq = 0;
      for (size_t k = 0; k < z[i].size(); ++k) sq += (z[i][k] - z[j][k]) * (z[i][k] - z[j][k]);
      dz.push_back(std::sqrt(sq));
      dd.push_back(dtwDistance(trajs[i], trajs[j], s));
    }
  EmbeddingSmoothness r;
  r.pairs = static_cast<int>(dz.size());
  for (size_t p = 0; p < dz.size(); ++p) {
    r.mean_z_distance += dz[p] / r.pairs;
    r.mean_dtw += dd[p] / r.pairs;
  }
  if (r.mean_z_distance <= 0 || r.mean_dtw <= 0)
    throw std::invalid_argument(
        "embeddingSmoothness: every latent distance or every DTW distance is zero (mean z "
        "distance " +
        std::to_string(r.mean_z_distance) + ", mean DTW " + std::to_string(r.mean_dtw) + ")");
  for (size_t p = 0; p < dz.size(); ++p) {
    const double e = dz[p] - kappa * dd[p];
    const double en = dz[p] / r.mean_z_distance - dd[p] / r.mean_dtw;
    r.loss += e * e / r.pairs;
    r.normalized_loss += en * en / r.pairs;
  }
  return r;
}

}  // namespace mlps_skills
