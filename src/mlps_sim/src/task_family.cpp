#include <algorithm>
#include <numeric>
#include <sstream>

#include "mlps_sim/task.h"

namespace mlps_sim {

TaskParams TaskFamily::sample(Rng& rng) const {
  const auto& spec = paramSpec();
  TaskParams p(spec.dim());
  for (int i = 0; i < spec.dim(); ++i) {
    std::uniform_real_distribution<double> u(spec.lower[i], spec.upper[i]);
    p[i] = u(rng);
  }
  return p;
}

std::vector<TaskParams> sampleLatinHypercube(const TaskFamily& family, int n, Rng& rng) {
  const auto& spec = family.paramSpec();
  std::vector<TaskParams> out(std::max(n, 0), TaskParams(spec.dim()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> stratum(out.size());
  for (int d = 0; d < spec.dim(); ++d) {
    std::iota(stratum.begin(), stratum.end(), 0);
    std::shuffle(stratum.begin(), stratum.end(), rng);
    const double width = (spec.upper[d] - spec.lower[d]) / n;
    for (int i = 0; i < n; ++i) out[i][d] = spec.lower[d] + (stratum[i] + u(rng)) * width;
  }
  return out;
}

void TaskFamily::validate(const TaskParams& params) const {
  const auto& spec = paramSpec();
  if (static_cast<int>(params.size()) != spec.dim()) {
    throw ConfigError("task family '" + name() + "' takes " + std::to_string(spec.dim()) +
                      " hidden parameter(s) (" + joinStrings(spec.names) + "), got " +
                      std::to_string(params.size()));
  }
  for (int i = 0; i < spec.dim(); ++i) {
    if (!(params[i] >= spec.lower[i] && params[i] <= spec.upper[i])) {
      std::ostringstream os;
      os << "hidden parameter '" << spec.names[i] << "' of task family '" << name() << "': value "
         << params[i] << " is out of range [" << spec.lower[i] << ", " << spec.upper[i] << "]";
      throw ConfigError(os.str());
    }
  }
}

}  // namespace mlps_sim
