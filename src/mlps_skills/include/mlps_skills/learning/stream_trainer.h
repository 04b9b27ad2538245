// MLPS training from transitions collected elsewhere (the ROS actor-learner path): the trainer
// node feeds transitions from sim_node's topic or from bag files, per task id, into per-task
// replay buffers, and runs rounds of exactly mlps_train's updates (MlpsTrainer::iterate with no
// in-process collection). Artifacts and checkpoints are written atomically.
//
// Data goes to both the RL and the encoder buffer of its task (the encoder buffer is a ring of
// the most recent steps_prior + steps_posterior transitions, PEARL's "recent context").
// Observation normalizers are fitted once, on the data present at the first round, as
// mlps_train fits them on its initial collection.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mlps_skills/learning/collection.h"
#include "mlps_skills/learning/mlps_trainer.h"
#include "mlps_skills/learning/replay_buffer.h"
#include "mlps_skills/mlps_config.h"

namespace mlps_skills {

struct StreamTrainerConfig {
  int updates_per_round = 100;         // gradient steps per round
  int min_transitions_per_task = 200;  // every task needs this many before training starts
  // After the first round, each round waits for this many transitions added since the last one
  // (0: rounds back to back). With paced collectors (collector `visits_per_artifact`) it keeps
  // mlps_train's ratio of updates to collected steps, instead of the collectors' pace setting it.
  int new_transitions_per_round = 0;
  double bounds_sigma = 2.0;  // artifact bounds: [-s, s] per dim of the N(0, I) prior
};
// Keys: updates_per_round, min_transitions_per_task, new_transitions_per_round, bounds_sigma.
StreamTrainerConfig readStreamTrainerConfig(const mlps_sim::ConfigReader& r);

struct StreamTransition {
  std::string robot, family;  // the env that recorded it (registry names; "" = not checked)
  int task = 0;
  std::vector<double> obs, action, next_obs;
  double reward = 0.0;
  bool done = false;  // the episode ended here
  bool success = false;
  std::string reason;  // "timeout" = truncated at the horizon (bootstrapped through)
  // The collection phase (collection.h) when a collector said it, with the visit it belongs to.
  // Then, as mlps_train collects: a new visit starts a fresh context, and extra-posterior
  // transitions go to the RL buffer only. Unknown (a sim driven by something else): every
  // transition goes to both, the encoder buffer keeping the latest of the task.
  std::optional<CollectionPhase> phase;
  std::int64_t visit = 0;
};

class StreamTrainer {
 public:
  // cfg.mlps.train_tasks = the number of task ids the collectors use (0 .. train_tasks - 1).
  StreamTrainer(const SkillTrainConfig& cfg, const StreamTrainerConfig& s);

  // Stores one transition; false with `error` naming the mismatch (robot or family not the
  // skill's, obs or action dims, task id), nothing stored then.
  bool add(const StreamTransition& t, std::string& error);
  long added() const { return added_; }
  long episodes() const { return episodes_; }
  // Every task has min_transitions_per_task transitions and (a latent skill) some context,
  // and, after the first round, new_transitions_per_round came in since the last round. A task
  // whose prior phase went unheard (a subscriber not yet connected drops what came before) has
  // extra-posterior transitions only: it waits for the collector's next pass.
  bool ready() const;
  std::string readiness() const;  // "task 3: 120/200 transitions; ..." or "120/600 new ..."
  // One round of updates on everything stored so far. Requires ready().
  IterationMetrics round();
  int rounds() const { return rounds_; }

  // Skill artifact of the current actor/encoder (saveArtifact: atomic) and trainer checkpoint.
  void writeArtifact(const std::string& dir) const;
  void writeCheckpoint(const std::string& dir) const;
  const MlpsTrainer& trainer() const { return *trainer_; }
  const MultiTaskReplay& replay() const { return replay_; }  // what the next round trains on

 private:
  bool hasContext(int task) const;
  SkillTrainConfig cfg_;
  StreamTrainerConfig s_;
  std::unique_ptr<MlpsTrainer> trainer_;
  MultiTaskReplay replay_;
  int obs_dim_ = 0, act_dim_ = 0;
  long added_ = 0, episodes_ = 0;
  long added_at_last_round_ = 0;
  int rounds_ = 0;
  std::vector<float> o_, a_, n_;
  std::vector<std::int64_t> context_visit_;  // per task: the visit its encoder buffer holds
};

}  // namespace mlps_skills
