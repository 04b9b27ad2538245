#include "mlps_skills/learning/collection.h"

#include <stdexcept>
#include <string>

namespace mlps_skills {

const char* toString(CollectionPhase p) {
  switch (p) {
    case CollectionPhase::Prior:
      return "prior";
    case CollectionPhase::Posterior:
      return "posterior";
    case CollectionPhase::ExtraPosterior:
      return "extra posterior";
    case CollectionPhase::Done:
      return "done";
  }
  return "?";
}

TaskVisit::TaskVisit(const CollectionSchedule& s) : s_(s) {
  if (s.steps_prior < 0 || s.steps_posterior < 0 || s.steps_extra_posterior < 0 || s.total() <= 0)
    throw std::invalid_argument(
        "collection schedule: steps_prior, steps_posterior, steps_extra_posterior "
        "must be >= 0 with a positive sum");
}

int TaskVisit::target(int phase) const {
  return phase == 0 ? s_.steps_prior : phase == 1 ? s_.steps_posterior : s_.steps_extra_posterior;
}

CollectionPhase TaskVisit::phase() const {
  for (int p = 0; p < 3; ++p)
    if (steps_[p] < target(p)) return static_cast<CollectionPhase>(p);
  return CollectionPhase::Done;
}

Posterior TaskVisit::posterior(const ArtifactEncoder& encoder) const {
  if (!encoder.net || context_.empty())
    throw std::logic_error("TaskVisit::posterior without encoder or context");
  return inferPosterior(*encoder.net, encoder.spec, context_);
}

std::vector<double> TaskVisit::nextZ(const ArtifactEncoder* encoder, int z_dim,
                                     at::Generator& gen) const {
  torch::NoGradGuard ng;
  torch::Tensor z;
  const CollectionPhase p = phase();
  const bool posterior_phase =
      p == CollectionPhase::Posterior || p == CollectionPhase::ExtraPosterior;
  if (posterior_phase && encoder && encoder->net && !context_.empty() &&
      encoder->net->zDim() == z_dim)
    z = samplePosterior(posterior(*encoder), gen).reshape({-1}).contiguous();
  else
    z = torch::randn({z_dim}, gen, torch::kFloat);  // MlpsTrainer::priorSample
  return std::vector<double>(z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
}

void TaskVisit::add(Episode e) {
  const CollectionPhase p = phase();
  if (p == CollectionPhase::Done) throw std::logic_error("TaskVisit::add after the visit is done");
  steps_[static_cast<int>(p)] += e.steps;
  ++episodes_;
  if (p != CollectionPhase::ExtraPosterior && e.steps > 0) context_.push_back(std::move(e));
}

ArtifactPacer::ArtifactPacer(const PacingConfig& c) : c_(c) {
  if (c.tasks < 1 || c.visits_per_artifact < 0 || !(c.artifact_timeout > 0) ||
      !(c.initial_wait > 0))
    throw std::invalid_argument("pacing: tasks " + std::to_string(c.tasks) +
                                " (>= 1), visits_per_artifact " +
                                std::to_string(c.visits_per_artifact) +
                                " (>= 0), artifact_timeout " + std::to_string(c.artifact_timeout) +
                                " and initial_wait " + std::to_string(c.initial_wait) + " (> 0 s)");
}

bool ArtifactPacer::mustWait() const {
  if (c_.visits_per_artifact == 0) return false;
  return visits_ >= (initial() ? c_.tasks : c_.visits_per_artifact);
}

PaceDecision ArtifactPacer::poll(const ArtifactStamp& now, double waited_s) {
  if (now.exists && now != started_from_) {
    started_from_ = now;
    visits_ = 0;
    return PaceDecision::Collect;
  }
  if (initial() && waited_s > c_.initial_wait) {
    visits_ = 0;
    return PaceDecision::AnotherInitialPass;
  }
  return waited_s > c_.artifact_timeout ? PaceDecision::TimedOut : PaceDecision::Wait;
}

}  // namespace mlps_skills
