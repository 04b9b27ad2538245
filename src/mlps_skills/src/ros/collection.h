// PEARL's data collection for one visit of a task (ROS-free; the collector node drives it), as
// MlpsTrainer::iterate collects in-process: steps_prior steps with z from the prior N(0, I),
// then steps_posterior steps with z from the posterior of the context collected so far in this
// visit (the context grows with them), then steps_extra_posterior steps with z from the
// posterior of that context (not added to it). One z per episode. Episodes are never cut: a
// phase runs whole episodes until it has at least its steps (MlpsTrainer truncates the last
// one instead; over ROS a cut episode would have no `done` for the trainer to end it on).
#pragma once

#include <ATen/core/Generator.h>

#include <vector>

#include "mlps_skills/artifacts/artifact_tools.h"
#include "mlps_skills/learning/rollout.h"

namespace mlps_skills {

struct CollectionSchedule {
  int steps_prior = 400;
  int steps_posterior = 0;
  int steps_extra_posterior = 600;
  int total() const { return steps_prior + steps_posterior + steps_extra_posterior; }
};

enum class CollectionPhase { Prior = 0, Posterior = 1, ExtraPosterior = 2, Done = 3 };
const char* toString(CollectionPhase p);

class TaskVisit {
 public:
  explicit TaskVisit(const CollectionSchedule& s);

  CollectionPhase phase() const;
  bool done() const { return phase() == CollectionPhase::Done; }
  // z for the next episode (z_dim entries): N(0, I) in the prior phase, and whenever there is
  // no encoder (no artifact yet) or no context yet; else a sample of the posterior of the
  // context (inferPosterior + samplePosterior, the core's meta-test path).
  std::vector<double> nextZ(const ArtifactEncoder* encoder, int z_dim, at::Generator& gen) const;
  // The posterior of this visit's context. Requires a context.
  Posterior posterior(const ArtifactEncoder& encoder) const;
  // An episode that ran in the current phase; kept as context in the first two phases.
  void add(Episode e);

  const std::vector<Episode>& context() const { return context_; }
  int steps(CollectionPhase p) const { return steps_[static_cast<int>(p)]; }
  int episodes() const { return episodes_; }

 private:
  int target(int phase) const;
  CollectionSchedule s_;
  int steps_[3] = {0, 0, 0};
  int episodes_ = 0;
  std::vector<Episode> context_;
};

}  // namespace mlps_skills
