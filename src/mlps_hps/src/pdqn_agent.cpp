#include "mlps_hps/pdqn_agent.h"

#include <algorithm>

namespace mlps_hps {

std::unique_ptr<PamdpAgent> PdqnAgent::create(const AgentContext& ctx,
                                              const mlps_sim::ConfigReader& r) {
  std::string algorithm = "pdqn";
  r.getChoice("algorithm", algorithm, {"pdqn"});
  PdqnConfig c;
  c.hidden = readWidths(r, "hidden", c.hidden);
  r.get("lr_actor", c.lr_actor, 1e-7, 1.0);
  r.get("lr_critic", c.lr_critic, 1e-7, 1.0);
  r.get("gamma", c.gamma, 0.0, 1.0);
  r.get("reward_scale", c.reward_scale, 1e-6, 1e6);
  r.get("target_tau", c.target_tau, 1e-6, 1.0);
  readEpsilon(r, c.epsilon_start, c.epsilon_end, c.epsilon_decay_steps);
  r.get("param_noise", c.param_noise, 0.0, 10.0);
  readStateNorm(r, ctx.state_dim, c.state_mean, c.state_std);
  r.rejectUnknownKeys();
  return std::make_unique<PdqnAgent>(ctx, c);
}

PdqnAgent::PdqnAgent(const AgentContext& ctx, PdqnConfig cfg)
    : AgentBase(ctx, cfg.state_mean, cfg.state_std), cfg_(std::move(cfg)) {
  for (const auto& s : skills_) {
    offset_.push_back(dx_);
    dx_ += s.z_dim;
  }
  torch::manual_seed(ctx.seed);
  // A zero-width actor output is allowed (all skills discrete): then x is empty.
  actor_ = mlps_skills::Mlp(ds_, cfg_.hidden, std::max(dx_, 1));
  actor_target_ = mlps_skills::Mlp(ds_, cfg_.hidden, std::max(dx_, 1));
  q_ = mlps_skills::Mlp(ds_ + dx_, cfg_.hidden, K_);
  q_target_ = mlps_skills::Mlp(ds_ + dx_, cfg_.hidden, K_);
  mlps_skills::hardUpdate(*actor_target_, *actor_);
  mlps_skills::hardUpdate(*q_target_, *q_);
  opt_actor_ = std::make_unique<torch::optim::Adam>(actor_->parameters(),
                                                    torch::optim::AdamOptions(cfg_.lr_actor));
  opt_q_ = std::make_unique<torch::optim::Adam>(q_->parameters(),
                                                torch::optim::AdamOptions(cfg_.lr_critic));
  addModule("actor", *actor_);
  addModule("actor_target", *actor_target_);
  addModule("q", *q_);
  addModule("q_target", *q_target_);
  addOptimizer("opt.actor", *opt_actor_);
  addOptimizer("opt.q", *opt_q_);
  addCounter(env_steps_);
}

double PdqnAgent::epsilon() const {
  return linearEpsilon(cfg_.epsilon_start, cfg_.epsilon_end, cfg_.epsilon_decay_steps, env_steps_);
}

torch::Tensor PdqnAgent::params(mlps_skills::Mlp& actor, const torch::Tensor& sn) {
  torch::Tensor x = torch::tanh(actor->forward(sn));
  return dx_ == 0 ? x.narrow(1, 0, 0) : x;
}

Decision PdqnAgent::act(const std::vector<double>& state, bool explore) {
  torch::NoGradGuard ng;
  torch::Tensor sn = norm(toTensor(state));
  torch::Tensor x = params(actor_, sn);
  if (explore && cfg_.param_noise > 0 && dx_ > 0) {
    x = (x + cfg_.param_noise * torch::randn(x.sizes(), gen_)).clamp(-1.0, 1.0);
  }
  torch::Tensor qs = q_->forward(torch::cat({sn, x}, 1));
  Decision d;
  d.k = static_cast<int>(qs.argmax(-1).item<int64_t>());
  if (explore && torch::rand({1}, gen_).item<double>() < epsilon()) {
    d.k = static_cast<int>(torch::randint(K_, {1}, gen_, torch::kLong).item<int64_t>());
  }
  d.stored = toVector(x);
  d.z.assign(d.stored.begin() + offset_[d.k], d.stored.begin() + offset_[d.k] + skills_[d.k].z_dim);
  d.q = qs[0][d.k].item<double>();
  return d;
}

std::vector<SkillValue> PdqnAgent::skillValues(const std::vector<double>& state) {
  torch::NoGradGuard ng;
  torch::Tensor sn = norm(toTensor(state));
  torch::Tensor qs = q_->forward(torch::cat({sn, params(actor_, sn)}, 1)).reshape({K_});
  std::vector<SkillValue> out(K_);
  for (int k = 0; k < K_; ++k) out[k].q = qs[k].item<double>();
  return out;
}

Losses PdqnAgent::update(const Batch& b) {
  Losses out;
  torch::Tensor sn = norm(b.s), sn2 = norm(b.s2);
  torch::Tensor target;
  {
    torch::NoGradGuard ng;
    torch::Tensor q2 = q_target_->forward(torch::cat({sn2, params(actor_target_, sn2)}, 1));
    target =
        cfg_.reward_scale * b.r + cfg_.gamma * (1.0 - b.terminal) * std::get<0>(q2.max(1, true));
  }
  torch::Tensor q_pred = q_->forward(torch::cat({sn, b.z}, 1)).gather(1, b.k.unsqueeze(1));
  torch::Tensor lq = 0.5 * torch::mse_loss(q_pred, target);
  out["loss_q"] = minimize(lq, {opt_q_.get()});
  out["q_mean"] = q_pred.mean().item<double>();

  torch::Tensor la = -q_->forward(torch::cat({sn, params(actor_, sn)}, 1)).sum(1).mean();
  out["loss_actor"] = minimize(la, {opt_actor_.get()});
  mlps_skills::softUpdate(*q_target_, *q_, cfg_.target_tau);
  mlps_skills::softUpdate(*actor_target_, *actor_, cfg_.target_tau);
  return out;
}

}  // namespace mlps_hps
