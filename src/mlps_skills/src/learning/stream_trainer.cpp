#include "mlps_skills/learning/stream_trainer.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/learning/replay_memory.h"
#include "mlps_skills/learning/rollout.h"
#include "mlps_skills/learning/train_run.h"

namespace fs = std::filesystem;

namespace mlps_skills {

StreamTrainerConfig readStreamTrainerConfig(const mlps_sim::ConfigReader& r) {
  StreamTrainerConfig c;
  r.get("updates_per_round", c.updates_per_round, 1, 10000000);
  r.get("min_transitions_per_task", c.min_transitions_per_task, 1, 100000000);
  r.get("new_transitions_per_round", c.new_transitions_per_round, 0, 100000000);
  r.get("bounds_sigma", c.bounds_sigma, 0.01, 100.0);
  return c;
}

namespace {

SkillTrainConfig streamed(SkillTrainConfig c, const StreamTrainerConfig& s) {
  // The data comes from outside: no initial or per-iteration collection in-process.
  c.mlps.initial_steps = 0;
  c.mlps.tasks_per_iteration = 0;
  c.mlps.train_steps = s.updates_per_round;
  c.mlps.iterations = 1 << 30;
  return c;
}

}  // namespace

StreamTrainer::StreamTrainer(const SkillTrainConfig& cfg, const StreamTrainerConfig& s)
    : cfg_(streamed(cfg, s)), s_(s), trainer_(std::make_unique<MlpsTrainer>(cfg_)) {
  const MlpsConfig& m = cfg_.mlps;
  obs_dim_ = trainer_->obsDim();
  act_dim_ = trainer_->actDim();
  std::vector<int> dtw;
  if (m.latent_dim > 0)
    dtw = trainer_->layout().indices(m.dtw_dims.empty() ? m.encoder_dims : m.dtw_dims);
  // One visit's context: the collector runs whole episodes until it has steps_prior +
  // steps_posterior, so up to one horizon more (MlpsTrainer sizes its encoder buffer so too).
  const int64_t enc_cap = std::max<int64_t>(
      1, std::min<int64_t>(m.replay_capacity,
                           std::max(1, m.steps_prior + m.steps_posterior) + trainer_->horizon()));
  // Its own replay beside the trainer's (already allocated, so no longer available).
  checkReplayMemory(m.train_tasks, obs_dim_, act_dim_, m.replay_capacity,
                    m.latent_dim > 0 ? enc_cap : 1);
  replay_ = MultiTaskReplay(m.train_tasks, obs_dim_, act_dim_, m.replay_capacity,
                            m.latent_dim > 0 ? enc_cap : 1, dtw);
  context_visit_.assign(static_cast<size_t>(m.train_tasks), -1);
  trainer_->initialize();  // no data yet: samples its (unused) tasks so checkpoints load
}

bool StreamTrainer::add(const StreamTransition& t, std::string& error) {
  const int env_obs = trainer_->envLayout().size();
  auto dims = [&] {  // only built for an error message
    return "obs " + std::to_string(t.obs.size()) + ", next_obs " +
           std::to_string(t.next_obs.size()) + ", action " + std::to_string(t.action.size()) +
           " entries; the skill's env (" + cfg_.robot + " x " + cfg_.family + ") has obs " +
           std::to_string(env_obs) + " and action " + std::to_string(act_dim_);
  };
  if ((!t.robot.empty() && t.robot != cfg_.robot) ||
      (!t.family.empty() && t.family != cfg_.family)) {
    error = "transition recorded on " + t.robot + " x " + t.family + ", the skill '" + cfg_.name +
            "' trains on " + cfg_.robot + " x " + cfg_.family + " (" + dims() + ")";
    return false;
  }
  if (t.task < 0 || t.task >= replay_.numTasks()) {
    error = "task id " + std::to_string(t.task) + " is outside [0, " +
            std::to_string(replay_.numTasks()) + ") (mlps.train_tasks)";
    return false;
  }
  if (static_cast<int>(t.obs.size()) != env_obs || static_cast<int>(t.next_obs.size()) != env_obs ||
      static_cast<int>(t.action.size()) != act_dim_) {
    error = "transition has " + dims();
    return false;
  }
  // Only the policy's inputs are stored (mlps.policy_dims), as the in-process trainer does.
  selectObservation(t.obs, trainer_->policyIndices(), o_);
  selectObservation(t.next_obs, trainer_->policyIndices(), n_);
  a_.assign(t.action.begin(), t.action.end());
  const bool terminal = t.done && t.reason != "timeout";
  bool context = cfg_.mlps.latent_dim > 0;
  if (context && t.phase) {
    context = *t.phase != CollectionPhase::ExtraPosterior;
    std::int64_t& held = context_visit_[static_cast<size_t>(t.task)];
    if (context && t.visit != held) {
      replay_.encoder(t.task).clear();  // a fresh context for this visit, as PEARL does
      held = t.visit;
    }
  }
  replay_.add(t.task, o_.data(), a_.data(), static_cast<float>(t.reward), n_.data(), terminal,
              context);
  ++added_;
  if (t.done) {
    replay_.endTrajectory(t.task, t.success);
    ++episodes_;
  }
  return true;
}

bool StreamTrainer::hasContext(int task) const {
  return cfg_.mlps.latent_dim == 0 || replay_.encoder(task).size() > 0;
}

bool StreamTrainer::ready() const {
  for (int t = 0; t < replay_.numTasks(); ++t)
    if (replay_.rl(t).size() < s_.min_transitions_per_task || !hasContext(t)) return false;
  return rounds_ == 0 || added_ - added_at_last_round_ >= s_.new_transitions_per_round;
}

std::string StreamTrainer::readiness() const {
  std::string out;
  for (int t = 0; t < replay_.numTasks(); ++t) {
    const auto n = replay_.rl(t).size();
    if (n < s_.min_transitions_per_task)
      out += "task " + std::to_string(t) + ": " + std::to_string(n) + "/" +
             std::to_string(s_.min_transitions_per_task) + "; ";
    else if (!hasContext(t))
      out += "task " + std::to_string(t) + ": no context (prior-phase transitions) yet; ";
  }
  if (out.empty() && !ready())
    out = std::to_string(added_ - added_at_last_round_) + "/" +
          std::to_string(s_.new_transitions_per_round) + " new transitions since round " +
          std::to_string(rounds_);
  return out.empty() ? "ready" : out;
}

IterationMetrics StreamTrainer::round() {
  if (!ready()) throw std::logic_error("StreamTrainer::round before ready(): " + readiness());
  // MlpsTrainer keeps its replay private; its checkpoint is the public way in: write it, put
  // our buffers in its place, load it back (nets, optimizers and rng states round-trip exactly).
  std::string tmpl = (fs::temp_directory_path() / "mlps_stream_XXXXXX").string();
  if (!::mkdtemp(&tmpl[0])) throw std::runtime_error("cannot create a temporary directory");
  const fs::path dir = fs::path(tmpl) / "ckpt";
  try {
    trainer_->saveCheckpoint(dir.string());
    replay_.save((dir / "replay.bin").string());
    trainer_->loadCheckpoint(dir.string());
  } catch (...) {
    fs::remove_all(tmpl);
    throw;
  }
  fs::remove_all(tmpl);
  if (rounds_ == 0) trainer_->initialize();  // again, now with data: fits the normalizers
  ++rounds_;
  added_at_last_round_ = added_;
  return trainer_->iterate();
}

void StreamTrainer::writeArtifact(const std::string& dir) const {
  const MlpsConfig& m = cfg_.mlps;
  SkillMeta meta = trainerArtifactMeta(*trainer_);
  meta.bounds.lower.assign(m.latent_dim, -s_.bounds_sigma);
  meta.bounds.upper.assign(m.latent_dim, s_.bounds_sigma);
  meta.provenance.steps = static_cast<std::uint64_t>(added_);
  meta.provenance.metrics = {{"rounds", static_cast<double>(rounds_)},
                             {"train_steps", static_cast<double>(trainer_->trainSteps())}};
  saveArtifact(dir, meta, trainer_->exportWeights());
}

void StreamTrainer::writeCheckpoint(const std::string& dir) const { trainer_->saveCheckpoint(dir); }

}  // namespace mlps_skills
