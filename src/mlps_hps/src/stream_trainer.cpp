#include "mlps_hps/stream_trainer.h"

#include <filesystem>
#include <stdexcept>

namespace mlps_hps {

int updatesAfterTransition(PamdpAgent& agent, const Replay& replay, const TrainConfig& t,
                           bool& pretrained, Losses* sum) {
  if (replay.size() < t.start_steps || replay.size() < 1) return 0;
  if (!pretrained) {
    for (int i = 0; i < agent.pretrainSteps(); ++i)
      agent.pretrain(replay.sample(t.batch_size, agent.generator()));
    pretrained = true;
  }
  for (int u = 0; u < t.updates_per_step; ++u) {
    Losses l = agent.update(replay.sample(t.batch_size, agent.generator()));
    if (sum)
      for (const auto& kv : l) (*sum)[kv.first] += kv.second;
  }
  return t.updates_per_step;
}

double storedReward(double env_reward, const TrainConfig& t) {
  return env_reward <= 0.0 ? env_reward - t.idle_call_penalty : env_reward;
}

HpsTrainerNodeConfig readHpsTrainerNodeConfig(const mlps_sim::ConfigReader& r) {
  HpsTrainerNodeConfig c;
  r.get("experiment", c.experiment);
  if (c.experiment.empty())
    r.fail("experiment", "''", "an HPS experiment file (config/hps/*.yaml)");
  r.get("topics", c.topics);
  r.get("bags", c.bags);
  r.get("bag_topic", c.bag_topic);
  if (c.topics.empty() && c.bags.empty()) r.fail("topics", "[]", "at least one topic or one bag");
  r.get("out_dir", c.out_dir);
  if (c.out_dir.empty()) r.fail("out_dir", "''", "a directory");
  r.get("artifact_every", c.artifact_every, 1, 100000000);
  r.get("max_transitions", c.max_transitions, 0, 2000000000);
  r.rejectUnknownKeys();
  return c;
}

ArtifactMeta artifactMeta(const Experiment& e, int state_dim,
                          const std::vector<mlps_skills::SkillInfo>& skills) {
  ArtifactMeta m;
  m.algorithm = e.algorithm;
  m.state = e.tpamdp.state;
  m.state_dim = state_dim;
  m.skills = skills;
  m.agent = e.agent;
  return m;
}

HpsStreamTrainer::HpsStreamTrainer(const Experiment& e, std::string out_dir, int artifact_every)
    : e_(e), out_(std::move(out_dir)), artifact_every_(artifact_every) {
  if (artifact_every_ < 1) throw std::invalid_argument("artifact_every must be >= 1");
  auto tp = makeTpamdp(e_);  // the state dim and skill infos, as hps_train sees them
  state_dim_ = tp->stateDim();
  skills_ = tp->skills().infos();
  agent_ = makeAgent(e_, agentContext(e_, *tp));
  replay_ = std::make_unique<Replay>(e_.train.replay_size, state_dim_, agent_->storedZDim());
  std::filesystem::create_directories(out_);
}

std::string HpsStreamTrainer::artifactDir() const {
  return (std::filesystem::path(out_) / "artifact").string();
}

std::string HpsStreamTrainer::mismatch(const HighLevelTransition& t,
                                       const std::string& recorded_by) const {
  if (!recorded_by.empty() && recorded_by != e_.algorithm)
    return "recorded by a " + recorded_by + " agent, the experiment trains " + e_.algorithm;
  if (static_cast<int>(t.state.size()) != state_dim_ ||
      static_cast<int>(t.next_state.size()) != state_dim_)
    return "state dims " + std::to_string(t.state.size()) + " / " +
           std::to_string(t.next_state.size()) + ", the experiment's high-level state has " +
           std::to_string(state_dim_);
  if (t.k < 0 || t.k >= static_cast<int>(skills_.size()))
    return "k = " + std::to_string(t.k) + " outside 0.." + std::to_string(skills_.size() - 1);
  if (static_cast<int>(t.stored.size()) != agent_->storedZDim())
    return "z_stored has " + std::to_string(t.stored.size()) + " entries; " + e_.algorithm +
           " stores " + std::to_string(agent_->storedZDim());
  return "";
}

bool HpsStreamTrainer::add(const HighLevelTransition& t) {
  const std::string why = mismatch(t);
  if (!why.empty()) throw std::invalid_argument("HPS transition refused: " + why);
  replay_->add(t.state, t.k, t.stored, storedReward(t.reward, e_.train), t.next_state, t.terminal);
  agent_->onEnvStep();
  ++transitions_;
  updates_ += updatesAfterTransition(*agent_, *replay_, e_.train, pretrained_);
  if (transitions_ % artifact_every_ != 0) return false;
  writeArtifact();
  return true;
}

void HpsStreamTrainer::writeArtifact() {
  saveArtifact(artifactDir(), artifactMeta(e_, state_dim_, skills_), *agent_);
}

}  // namespace mlps_hps
