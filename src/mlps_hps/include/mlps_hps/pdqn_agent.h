// P-DQN (Xiong et al. 2018; the TD3-flavoured variant of the HyAR authors' code): a deterministic
// actor x(s) that outputs the parameters of every skill at once (tanh, concatenated) and a critic
// Q(s, x) with one output per skill. Acting: epsilon-greedy over argmax_k Q(s, x(s)) with Gaussian
// parameter noise. Update: Q(s, x)[k] -> reward_scale r + gamma max_k' Q'(s', x'(s')); the actor
// ascends sum_k Q(s, x(s)). Replay stores the whole parameter vector.
#pragma once

#include "mlps_hps/agent_base.h"
#include "mlps_skills/learning/networks.h"

namespace mlps_hps {

struct PdqnConfig {
  std::vector<int> hidden{300, 300};
  double lr_actor = 3e-4;
  double lr_critic = 3e-4;
  double gamma = 0.99;
  double reward_scale = 5.0;
  double target_tau = 0.005;
  double epsilon_start = 1.0;
  double epsilon_end = 0.05;
  int epsilon_decay_steps = 5000;
  double param_noise = 0.1;  // std of the Gaussian noise on x when exploring
  std::vector<double> state_mean, state_std;
};

class PdqnAgent : public AgentBase {
 public:
  PdqnAgent(const AgentContext& ctx, PdqnConfig cfg);
  static std::unique_ptr<PamdpAgent> create(const AgentContext& ctx,
                                            const mlps_sim::ConfigReader& r);
  std::string algorithm() const override { return "pdqn"; }
  Decision act(const std::vector<double>& state, bool explore) override;
  int storedZDim() const override { return dx_; }
  // q: Q(s, x(s))[k], the values act's argmax picks from; prob NaN (no discrete distribution).
  std::vector<SkillValue> skillValues(const std::vector<double>& state) override;
  Losses update(const Batch& batch) override;
  void onEnvStep() override { ++env_steps_; }
  double epsilon() const;

 private:
  torch::Tensor params(mlps_skills::Mlp& actor, const torch::Tensor& sn);

  PdqnConfig cfg_;
  int dx_ = 0;
  std::vector<int> offset_;  // start of skill k's parameters in x
  mlps_skills::Mlp actor_{nullptr}, actor_target_{nullptr}, q_{nullptr}, q_target_{nullptr};
  std::unique_ptr<torch::optim::Adam> opt_actor_, opt_q_;
  int64_t env_steps_ = 0;
};

}  // namespace mlps_hps
