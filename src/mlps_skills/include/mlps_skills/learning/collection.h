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
#include "mlps_skills/runtime/learned_skill.h"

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

// When a paced collector may visit its next task (the collector node polls it while it waits):
// mlps_train's loop of collection then updates, with collection in other processes. The first
// pass over the collector's `tasks` is the initial data, collected without an artifact; then
// each `visits_per_artifact` visits need an artifact newer than the one they started from.
struct PacingConfig {
  int tasks = 1;
  int visits_per_artifact = 0;      // 0: unpaced, never wait
  double artifact_timeout = 600.0;  // s to wait for a new artifact before giving up
  double initial_wait = 30.0;       // s without a first artifact before another initial pass
};

enum class PaceDecision {
  Collect,             // visit the next task
  Wait,                // poll again later
  AnotherInitialPass,  // no first artifact after initial_wait: the trainer may lack initial
                       // data (transitions it dropped); collect the initial pass again rather
                       // than deadlock a waiting collector and a waiting trainer
  TimedOut,            // no new artifact within artifact_timeout: give up
};

class ArtifactPacer {
 public:
  explicit ArtifactPacer(const PacingConfig& c);  // throws std::invalid_argument
  // Whether the next visit has to wait for an artifact (poll until it may collect).
  bool mustWait() const;
  // While mustWait(): the artifact on disk now and the seconds waited so far. Collect and
  // AnotherInitialPass start a new batch of visits.
  PaceDecision poll(const ArtifactStamp& now, double waited_s);
  void visited() { ++visits_; }
  bool initial() const { return !started_from_.exists; }  // no artifact seen yet

 private:
  PacingConfig c_;
  ArtifactStamp started_from_;  // the artifact the current batch of visits started from
  long visits_ = 0;             // visits made since
};

}  // namespace mlps_skills
