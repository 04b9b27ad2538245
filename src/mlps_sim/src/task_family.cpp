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
      os << "hidden parameter '" << spec.names[i] << "' of task family '" << name()
         << "': value " << params[i] << " is out of range [" << spec.lower[i] << ", "
         << spec.upper[i] << "]";
      throw ConfigError(os.str());
    }
  }
}

}  // namespace mlps_sim
