// HPS (paper Sec. 3.2, App. A.2): pi(k, z | s) = pi_c(z | s, k) pi_d(k | s).
//  - pi_d: MLP (2 x 300) -> logits; k ~ gumbel-softmax (temperature tau_act when acting,
//    tau_update in the update, straight-through so gradients reach pi_d through Q and pi_c).
//  - pi_c: SAC tanh-Gaussian over (s, one-hot k), one shared head of width max z_dim; only the
//    first z_dim_k outputs are used (and enter log pi and Q) for skill k.
//  - one joint critic Q(s, k, z) trained towards reward_scale * r + gamma V_target(s'), and a value
//    network V(s) towards Q(s, k~, z~) - alpha log pi_c(z~ | s, k~) with an EMA target (SAC v1).
//  - actor loss: E_{k ~ GS(pi_d)} [ alpha log pi_c(z | s, k) - Q(s, k, z) ] (the paper's KL).
// Ablations by config: exploration epsilon_greedy (argmax pi_d with epsilon-random k, and a
// noise-free straight-through argmax in the update), critic two (HHQN: Q(s, k) for pi_d and
// Q(s, k, z) for pi_c). Flat SAC = this agent over the single `primitive` skill.
#pragma once

#include <string>
#include <vector>

#include "mlps_hps/agent_base.h"
#include "mlps_skills/learning/networks.h"

namespace mlps_hps {

struct HpsConfig {
  std::vector<int> hidden{300, 300};
  double lr = 3e-4;
  double gamma = 0.99;
  double reward_scale = 5.0;
  double alpha = 1.0;             // entropy weight of pi_c (SAC v1 uses reward scale instead)
  double discrete_entropy = 0.0;  // weight of -log pi_d(k|s); the paper explores with GS only
  double tau_act = 1.0;           // gumbel-softmax temperature when acting
  double tau_update = 0.5;        // smaller temperature in the update (paper: "smaller")
  double target_tau = 0.005;      // EMA rate of the V target
  std::string exploration = "gumbel_softmax";  // or epsilon_greedy (ablation)
  double epsilon_start = 1.0;
  double epsilon_end = 0.05;
  int epsilon_decay_steps = 5000;  // linear, in high-level env steps
  // epsilon_greedy only: when epsilon picks a random k, draw its z uniformly in [-1, 1]^dz too
  // instead of from pi_c (whose z for a skill it never used in a state is close to the z of
  // the states where it did, so a random k alone rarely finds the z a new barrier needs).
  bool epsilon_random_z = false;
  std::string critic = "joint";  // or two (HHQN-style ablation)
  // Clipped double Q (as SAC and TD3): a second joint critic trained on the same target, and the
  // smaller of the two in the actors' loss and V's target. With one critic q_mean kept growing
  // on 10b-3c while the evaluated policy fell from 8 barriers to 0-1 (overestimation).
  bool twin_critic = false;
  // How the update treats k: gumbel_softmax (paper: one straight-through sample of pi_d per
  // state) or expected (every k per state: pi_c's loss for each skill, pi_d's as the exact
  // expectation sum_k pi_d(k) [discrete_entropy log pi_d(k) - Q(s, k, z_k) + alpha log pi_c],
  // and V towards that expectation; as discrete SAC, with the joint critic).
  std::string discrete_update = "gumbel_softmax";
  // With discrete_update expected, how pi_d is fitted to its target exp(soft Q / discrete_entropy):
  // reverse_kl (discrete SAC: E_pi_d[discrete_entropy log pi_d - soft Q]) or forward_kl (the
  // cross-entropy from the target). Both have the target as optimum, but the reverse KL's
  // gradient on a k's logit is pi_d(k) times its advantage: once pi_d gives a k almost no mass
  // it cannot come back, however much the critic comes to prefer it (15b-4c: p 1e-41 on the k
  // whose Q was 113 above the chosen one's). The forward KL's gradient is pi_d - target.
  std::string discrete_loss = "reverse_kl";
  std::vector<double> state_mean;  // optional input normalisation (default 0 / 1)
  std::vector<double> state_std;
};
HpsConfig readHpsConfig(const mlps_sim::ConfigReader& r, int state_dim);

class HpsAgent : public AgentBase {
 public:
  HpsAgent(const AgentContext& ctx, HpsConfig cfg);
  static std::unique_ptr<PamdpAgent> create(const AgentContext& ctx,
                                            const mlps_sim::ConfigReader& r);

  std::string algorithm() const override { return "hps"; }
  Decision act(const std::vector<double>& state, bool explore) override;
  int storedZDim() const override { return dz_; }
  // pi_d(k | s) and Q(s, k, z_k) with z_k pi_c's mean for k (the joint critic).
  std::vector<SkillValue> skillValues(const std::vector<double>& state) override;
  Losses update(const Batch& batch) override;
  void onEnvStep() override { ++env_steps_; }

  // Pieces exposed for tests (hand-built batches).
  const HpsConfig& config() const { return cfg_; }
  double epsilon() const;
  torch::Tensor logits(const torch::Tensor& s);  // pi_d on raw states
  torch::Tensor q(const torch::Tensor& s, const torch::Tensor& k, const torch::Tensor& z);
  torch::Tensor v(const torch::Tensor& s, bool target);
  // The critic's regression target reward_scale * r + gamma (1 - terminal) V_target(s').
  torch::Tensor criticTarget(const Batch& b);
  // Actor loss on states s with k drawn in the update way (for tests of its gradient).
  torch::Tensor actorLoss(const torch::Tensor& s);
  mlps_skills::Mlp& piD() { return pi_d_; }
  mlps_skills::TanhGaussianActor& piC() { return pi_c_; }
  mlps_skills::Critic& qNet() { return q_; }
  mlps_skills::Critic& q2Net() { return q2_; }  // null unless twin_critic
  mlps_skills::Critic& vTarget() { return v_target_; }

 private:
  struct PolicySample {
    torch::Tensor y;              // [N, K] one-hot (straight-through)
    torch::Tensor z;              // [N, dz] masked
    torch::Tensor logp_c;         // [N, 1]
    torch::Tensor logp_d;         // [N, 1] log pi_d of the sampled k
    torch::Tensor neg_entropy_d;  // [N, 1] sum_k pi_d log pi_d, exact (a one-sample log pi_d(k)
                                  // through the straight-through one-hot has a biased gradient)
  };
  struct ActorTerms {
    PolicySample p;
    torch::Tensor q;         // Q(s, k~, z~) of the sample
    torch::Tensor loss;      // E[alpha log pi_c - Q] - discrete_entropy H(pi_d)
    torch::Tensor v_target;  // [N, 1] detached soft value of the policy at s
  };
  ActorTerms expectedActorTerms(const torch::Tensor& sn);
  PolicySample samplePolicy(const torch::Tensor& sn);
  ActorTerms actorTerms(const torch::Tensor& sn);
  torch::Tensor onehot(const torch::Tensor& k) const;
  // Q(s, k, z) for the actors and V: the joint critic, or the smaller of the twins.
  torch::Tensor actorQ(const torch::Tensor& sn, const torch::Tensor& z, const torch::Tensor& y);

  HpsConfig cfg_;
  int dz_;
  torch::Tensor masks_;  // [K, dz]
  mlps_skills::Mlp pi_d_{nullptr};
  mlps_skills::TanhGaussianActor pi_c_{nullptr};
  mlps_skills::Critic q_{nullptr}, q2_{nullptr}, qd_{nullptr}, v_{nullptr}, v_target_{nullptr};
  std::unique_ptr<torch::optim::Adam> opt_d_, opt_c_, opt_q_, opt_q2_, opt_qd_, opt_v_;
  int64_t env_steps_ = 0, updates_ = 0;
};

}  // namespace mlps_hps
