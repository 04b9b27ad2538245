// SAC as in PEARL (Rakelly et al. 2019): tanh-Gaussian actor pi(a|s,z), twin Q(s,a,z), a state
// value V(s,z) with an EMA target V, a fixed reward scale instead of a learned temperature.
// The encoder is trained through the Q loss (z is not detached there) plus whatever auxiliary
// encoder loss the caller passes in; z is detached for the V and actor losses.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <vector>

#include "mlps_skills/learning/networks.h"
#include "mlps_skills/learning/pair_runner.h"

namespace mlps_skills {

struct SacConfig {
  std::vector<int> hidden{300, 300};
  double lr = 3e-4;
  double discount = 0.99;
  double tau = 0.005;         // target V EMA rate
  double reward_scale = 5.0;  // PEARL's fixed scale (entropy weight = 1 / reward_scale)
  double policy_mean_reg = 1e-3;
  double policy_std_reg = 1e-3;
  // 1: the update on the calling thread (the default; bit-identical to every earlier run).
  // 2: data-parallel on two threads: each computes the losses and gradients of half the batch
  // with the same networks, the halves' gradients are summed (the batch mean's gradient: the same
  // math as one thread, other float rounding) and one optimizer step is taken. Deterministic for
  // a given seed; not bit-identical to threads 1 (docs/mlps_training.md, "Training on two cores").
  int threads = 1;
};

// One RL batch: [N, *] tensors (N = tasks x transitions per task, flattened).
struct SacBatch {
  torch::Tensor obs, action, reward, next_obs, terminal;  // reward, terminal: [N, 1]
};

struct SacStats {
  double q_loss = 0, v_loss = 0, policy_loss = 0, log_pi = 0, q_mean = 0, encoder_loss = 0;
  double bc_loss = 0, bc_kept = 0;  // behaviour cloning: loss, share of rows the Q filter kept
};

// A behaviour-cloning term for the actor (mlps.demonstrations.bc_weight): demonstration rows and
// their z (detached), weight * mean|Q| * the squared error of the mean action, Q-filtered.
struct BehaviourCloning {
  torch::Tensor obs, action, z;
  double weight = 0;
  bool q_filter = true;
};

class Sac {
 public:
  Sac(int obs_dim, int act_dim, int z_dim, const SacConfig& cfg);

  // One gradient step of every network. z: [N, z_dim] with its graph to the encoder (undefined
  // or zero-width when z_dim = 0); encoder_loss: the encoder's own terms (KL, InfoNCE,
  // smoothness), may be undefined; encoder_opt steps the encoder after the Q backward pass.
  // bc: an optional behaviour-cloning term (threads 1 only).
  SacStats update(const SacBatch& b, const torch::Tensor& z, const torch::Tensor& encoder_loss,
                  torch::optim::Optimizer* encoder_opt, const BehaviourCloning* bc = nullptr);

  void setNormalizer(const torch::Tensor& mean, const torch::Tensor& std);

  // For checkpoints and artifacts: every module by a stable name, and every optimizer.
  std::vector<std::pair<std::string, torch::nn::Module*>> modules();
  std::vector<std::pair<std::string, torch::optim::Optimizer*>> optimizers();

  at::Generator& generator() { return gen_; }
  const SacConfig& config() const { return cfg_; }

  TanhGaussianActor actor{nullptr};
  QNetwork q1{nullptr}, q2{nullptr};
  VNetwork v{nullptr}, v_target{nullptr};

 private:
  // threads 2 (sac_two_threads.cpp).
  SacStats updateTwoThreads(const SacBatch& b, const torch::Tensor& z,
                            const torch::Tensor& encoder_loss,
                            torch::optim::Optimizer* encoder_opt);

  torch::Tensor cloningLoss(const BehaviourCloning& bc, const torch::Tensor& q_new, SacStats& st);

  SacConfig cfg_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, q_opt_, v_opt_;
  at::Generator gen_;
  std::unique_ptr<PairRunner> pair_;  // threads 2 only
};

}  // namespace mlps_skills
