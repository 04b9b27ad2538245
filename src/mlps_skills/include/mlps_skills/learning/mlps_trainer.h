// MLPS meta-training (App. A.1, Algorithms 1 and 2) on PEARL's loop: per-task RL and encoder
// replay buffers, prior/posterior data collection, then gradient steps on a meta-batch of tasks
// with L_skill = L_value + kl_weight KL + alpha L_NCE + beta L_smooth for the encoder.
// beta = 0 gives OPML (PEARL + contrastive loss); latent_dim = 0 gives plain SAC (discrete skills).
// Everything that influences the results is in the checkpoint, so a resumed run continues
// bit-for-bit as the uninterrupted one would.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/artifacts/weights.h"
#include "mlps_skills/learning/encoder.h"
#include "mlps_skills/learning/losses.h"
#include "mlps_skills/learning/meta_test.h"
#include "mlps_skills/learning/replay_buffer.h"
#include "mlps_skills/learning/rollout.h"
#include "mlps_skills/learning/sac.h"
#include "mlps_skills/mlps_config.h"
#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

struct IterationMetrics {
  int iteration = 0;
  long env_steps = 0, train_steps = 0;
  double collect_return = 0, collect_success = 0;  // episodes collected this iteration
  SacStats sac;                                    // averaged over this iteration's steps
  double kl = 0, nce = 0, smooth = 0;              // encoder terms (unweighted), averaged
  bool dtw_active = false;
  double z_norm = 0, z_var = 0;  // mean ||mu|| and mean posterior variance of the meta-batch
  double seconds = 0;            // wall time of this iteration
};

// What seedDemonstrations put into the replay (mlps.demonstrations; zero when none).
struct DemonstrationSummary {
  int episodes = 0;
  long env_steps = 0;  // not counted in envSteps(): the policy's own collection
  double success = 0, mean_return = 0;
};

class MlpsTrainer {
 public:
  explicit MlpsTrainer(const SkillTrainConfig& cfg);

  // Samples the training tasks and runs the initial (prior) collection. Not needed after
  // loadCheckpoint.
  void initialize();
  // One outer iteration: collection, then mlps.train_steps gradient steps.
  IterationMetrics iterate();
  bool finished() const { return iteration_ >= cfg_.mlps.iterations; }
  int iteration() const { return iteration_; }
  long envSteps() const { return env_steps_; }
  long trainSteps() const { return train_steps_; }
  const DemonstrationSummary& demonstrations() const { return demo_summary_; }

  // PEARL-style adaptation on each task: context from `context_episodes` episodes (the first
  // with z from the prior), then the evaluated episode with the posterior mean.
  MetaTestResult metaTest(const std::vector<mlps_sim::TaskParams>& tasks, std::uint64_t seed);
  std::vector<mlps_sim::TaskParams> sampleTasks(int n, std::uint64_t seed) const;
  const std::vector<mlps_sim::TaskParams>& trainTasks() const { return train_tasks_; }

  // Actor (actor.*), encoder (encoder.*), and the context/observation metadata tensors.
  WeightFile exportWeights() const;

  // Checkpoint directory, replaced crash-safely (learning/checkpoint_swap.h). csv_rows is the
  // caller's metrics row count at this point, returned by loadCheckpoint, which reads <dir> or,
  // when a killed save left it missing or incomplete, <dir>.prev (findCheckpoint).
  void saveCheckpoint(const std::string& dir, long csv_rows = 0) const;
  long loadCheckpoint(const std::string& dir);
  // The files of a complete checkpoint.
  static const std::vector<std::string>& checkpointFiles();

  // A restart point: a checkpoint without its replay (networks, optimizers, normalizers, random
  // state, counters, training tasks), small enough to commit, for going on from a fresh machine.
  // writeRestartFiles writes its files into a staged directory (the caller commits it, with
  // what else it keeps there). loadRestartPoint refills every task's replay to the size it had
  // by collecting with the restored policy, so the run goes on from the same networks but not
  // from the same data: it is not bit-identical to an uninterrupted run. Returns csv_rows.
  void writeRestartFiles(const std::string& staged_dir, long csv_rows) const;
  long loadRestartPoint(const std::string& dir);
  static const std::vector<std::string>& restartFiles();
  // Env steps the last loadRestartPoint collected to refill the replay (counted in envSteps()).
  long refillSteps() const { return refill_steps_; }

  const SkillTrainConfig& config() const { return cfg_; }
  // What the actor, critics and replay see: the env's observation restricted to policy_dims.
  const mlps_sim::ObsLayout& layout() const { return layout_; }
  int obsDim() const { return obs_dim_; }
  // The env's whole observation, and where each policy input sits in it (empty: all of it).
  const mlps_sim::ObsLayout& envLayout() const { return env_layout_; }
  const std::vector<int>& policyIndices() const { return policy_idx_; }
  // The artifact fields that say what the skill reads: observation, policy_inputs, encoder_inputs.
  void describeInputs(SkillMeta& meta) const;
  int actDim() const { return act_dim_; }
  int zDim() const { return cfg_.mlps.latent_dim; }
  int contextDim() const { return ctx_dim_; }
  const ContextSpec& contextSpec() const { return spec_; }
  ContextEncoderImpl* encoder() { return encoder_.get(); }
  EigenTanhGaussianPolicy& policy() { return *policy_; }
  mlps_sim::Env& env() { return *env_; }
  int horizon() const;
  Sac& sac() { return *sac_; }

 private:
  struct StepOut {
    SacStats sac;
    double kl = 0, nce = 0, smooth = 0, z_norm = 0, z_var = 0;
    bool dtw_active = false;
  };
  void collect(int task, int steps, bool prior, bool to_encoder);
  // One episode into the task's RL buffer (and its encoder buffer when to_encoder); `success`
  // marks it as a successful trajectory for the smoothness loss.
  void store(int task, const Episode& e, bool to_encoder, bool success);
  // The demonstrations of every training task into demo_ (their own rng, so a resumed run
  // rebuilds the same ones); with to_rl also into the RL buffers (once, at initialize()).
  void makeDemonstrations(bool to_rl);
  BehaviourCloning cloningBatch(const std::vector<int>& tasks, const torch::Tensor& z);
  void refreshPolicy();
  // actor.* with the env-side action scale: what the collection policy and the artifact load.
  WeightFile actorWeights() const;
  void fitNormalizers();
  // nets.pt and state.yaml of a checkpoint or restart point, written into / read from dir.
  void writeNetsAndState(const std::string& dir, long csv_rows) const;
  YAML::Node readNetsAndState(const std::string& dir);
  torch::Tensor trajectoryContext(const TaskReplay& buf, const TrajectoryRecord& t) const;
  std::vector<float> priorSample(at::Generator& gen) const;
  std::vector<float> posteriorSample(int task);
  StepOut trainStep();

  SkillTrainConfig cfg_;
  std::unique_ptr<mlps_sim::Env> env_;
  mlps_sim::ObsLayout env_layout_, layout_;
  std::vector<int> policy_idx_;
  int obs_dim_ = 0, act_dim_ = 0, ctx_dim_ = 0;
  std::vector<int> enc_idx_, dtw_idx_;
  ContextSpec spec_;
  std::vector<mlps_sim::TaskParams> train_tasks_;
  std::unique_ptr<Sac> sac_;
  std::shared_ptr<ContextEncoderImpl> encoder_, target_encoder_;
  torch::Tensor nce_w_;
  std::unique_ptr<torch::optim::Adam> encoder_opt_;
  at::Generator gen_;  // encoder sampling
  MultiTaskReplay replay_;
  std::unique_ptr<EigenTanhGaussianPolicy> policy_;  // collection copy of the actor
  std::mt19937_64 rng_;
  int iteration_ = 0;
  long refill_steps_ = 0;
  long env_steps_ = 0, train_steps_ = 0;
  // Per-iteration accumulators.
  double acc_return_ = 0, acc_success_ = 0;
  int acc_episodes_ = 0;
  std::unique_ptr<Skill> demonstrator_;  // mlps.demonstrations' controller, built on construction
  DemonstrationSummary demo_summary_;
  MultiTaskReplay demo_;  // the demonstrations alone (RL buffers), for behaviour cloning
};

}  // namespace mlps_skills
