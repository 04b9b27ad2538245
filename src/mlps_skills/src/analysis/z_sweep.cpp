#include "mlps_skills/analysis/z_sweep.h"

#include <random>
#include <stdexcept>
#include <string>

#include "mlps_skills/learning/rollout.h"

namespace mlps_skills {

std::vector<std::vector<double>> zGrid(const ParamBounds& bounds, int per_dim) {
  if (per_dim < 1)
    throw std::invalid_argument("z grid: per_dim " + std::to_string(per_dim) + " < 1");
  const int d = bounds.dim();
  double total = 1;
  for (int k = 0; k < d; ++k) total *= per_dim;
  if (total > 100000)
    throw std::invalid_argument("z grid: " + std::to_string(per_dim) + "^" + std::to_string(d) +
                                " points is more than 100000");
  std::vector<std::vector<double>> out;
  std::vector<int> idx(static_cast<size_t>(d), 0);
  for (int n = 0; n < static_cast<int>(total); ++n) {
    std::vector<double> z(static_cast<size_t>(d));
    for (int k = 0; k < d; ++k) {
      const double f = per_dim == 1 ? 0.5 : static_cast<double>(idx[k]) / (per_dim - 1);
      // The last point is the upper bound itself: lower + 1 * (upper - lower) can round past it.
      z[k] = per_dim > 1 && idx[k] == per_dim - 1
                 ? bounds.upper[k]
                 : bounds.lower[k] + f * (bounds.upper[k] - bounds.lower[k]);
    }
    out.push_back(z);
    for (int k = 0; k < d && ++idx[k] == per_dim; ++k) idx[k] = 0;  // odometer
  }
  return out;
}

ZSweepResult sweepZ(mlps_sim::Env& env, EigenTanhGaussianPolicy& policy, const ParamBounds& bounds,
                    int per_dim, const std::vector<mlps_sim::TaskParams>& tasks, std::uint64_t seed,
                    const std::vector<int>& obs_select) {
  const auto grid = zGrid(bounds, per_dim);
  ZSweepResult r;
  r.grid_points = static_cast<int>(grid.size());
  std::mt19937_64 rng(seed);  // unused by deterministic episodes; rollout() takes one
  for (size_t i = 0; i < tasks.size(); ++i) {
    ZSweepTask t;
    t.params = tasks[i];
    bool first = true;
    for (const auto& z : grid) {
      const std::vector<float> zf(z.begin(), z.end());
      Episode e =
          rollout(env, tasks[i], seed + i, policy, zf, true, rng, env.horizon(), obs_select);
      if (e.success) ++t.solving_points;
      if (first || e.ret > t.best_return) {
        t.best_return = e.ret;
        t.best_z = z;
        first = false;
      }
    }
    t.solved = t.solving_points > 0;
    r.coverage += t.solved ? 1.0 : 0.0;
    r.mean_best_return += t.best_return;
    r.tasks.push_back(t);
  }
  if (!tasks.empty()) {
    r.coverage /= static_cast<double>(tasks.size());
    r.mean_best_return /= static_cast<double>(tasks.size());
  }
  return r;
}

}  // namespace mlps_skills
