// Training from high-level transitions that arrive from outside (hps_node's ~transition, via
// hps_trainer_node): the same agent, replay and update schedule as hps_train (start_steps,
// batch_size, updates_per_step, HyAR's pre-training), one add() per recorded transition; the
// artifact (the format hps_node loads) is written every artifact_every transitions.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "mlps_hps/artifact.h"
#include "mlps_hps/experiment.h"
#include "mlps_hps/replay.h"
#include "mlps_hps/solver.h"

namespace mlps_hps {

// The updates due after one new transition (hps_train's schedule): nothing before start_steps,
// then the agent's pre-training once, then updates_per_step updates. Returns how many updates
// ran; their losses are added to *sum when given.
int updatesAfterTransition(PamdpAgent& agent, const Replay& replay, const TrainConfig& t,
                           bool& pretrained, Losses* sum = nullptr);
// The reward a learner stores for a call with this env reward (train.idle_call_penalty).
double storedReward(double env_reward, const TrainConfig& t);
// The artifact description of an agent trained on experiment e.
ArtifactMeta artifactMeta(const Experiment& e, int state_dim,
                          const std::vector<mlps_skills::SkillInfo>& skills);

// hps_trainer_node's parameters.
struct HpsTrainerNodeConfig {
  std::string experiment;  // config/hps/<experiment>.yaml: agent, skills, train
  std::vector<std::string> topics{"/hps_node/transition"};  // [] = bags only
  std::vector<std::string> bags;  // read first, in order (rosbag files of HpsTransition)
  std::string bag_topic;          // only this topic of the bags ("" = every HpsTransition topic)
  std::string out_dir = "/tmp/hps_trainer";  // <out_dir>/artifact (what hps_node loads)
  int artifact_every = 100;                  // transitions between artifact writes
  int max_transitions = 0;  // stop (writing the artifact) after this many; 0 = never
};
// Keys: the fields above. Throws ConfigError naming key, value and what is allowed.
HpsTrainerNodeConfig readHpsTrainerNodeConfig(const mlps_sim::ConfigReader& r);

class HpsStreamTrainer {
 public:
  HpsStreamTrainer(const Experiment& e, std::string out_dir, int artifact_every);
  // Why t does not fit the experiment, "" when it does: its state dims, k or stored z dims, or
  // the agent that recorded it (recorded_by: HpsTransition.algorithm; "" = not checked) when
  // that is not the experiment's algorithm (its z_stored means something else).
  std::string mismatch(const HighLevelTransition& t, const std::string& recorded_by = "") const;
  // Throws std::invalid_argument ("HPS transition refused: " + mismatch(t)) for a transition
  // that does not fit. Returns true when this call wrote the artifact.
  bool add(const HighLevelTransition& t);
  void writeArtifact();

  std::string artifactDir() const;
  std::int64_t transitions() const { return transitions_; }
  std::int64_t updates() const { return updates_; }
  PamdpAgent& agent() { return *agent_; }

 private:
  Experiment e_;
  std::string out_;
  int artifact_every_;
  int state_dim_ = 0;
  std::vector<mlps_skills::SkillInfo> skills_;
  std::unique_ptr<PamdpAgent> agent_;
  std::unique_ptr<Replay> replay_;
  bool pretrained_ = false;
  std::int64_t transitions_ = 0, updates_ = 0;
};

}  // namespace mlps_hps
