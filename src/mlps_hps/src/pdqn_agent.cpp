#include "mlps_hps/pdqn_agent.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "mlps_hps/hps_agent.h"

namespace mlps_hps {

std::unique_ptr<PamdpAgent> PdqnAgent::create(const AgentContext& ctx, const mlps_sim::ConfigReader& r) {
  std::string algorithm = "pdqn";
  r.getChoice("algorithm", algorithm, {"pdqn"});
  PdqnConfig c;
  std::vector<double> h(c.hidden.begin(), c.hidden.end());
  r.get("hidden", h);
  c.hidden.clear();
  for (double x : h) {
    if (x < 1 || x != std::floor(x)) r.fail("hidden", std::to_string(x), "positive integer widths");
    c.hidden.push_back(static_cast<int>(x));
  }
  r.get("lr_actor", c.lr_actor, 1e-7, 1.0);
  r.get("lr_critic", c.lr_critic, 1e-7, 1.0);
  r.get("gamma", c.gamma, 0.0, 1.0);
  r.get("reward_scale", c.reward_scale, 1e-6, 1e6);
  r.get("target_tau", c.target_tau, 1e-6, 1.0);
  r.get("epsilon_start", c.epsilon_start, 0.0, 1.0);
  r.get("epsilon_end", c.epsilon_end, 0.0, 1.0);
  r.get("epsilon_decay_steps", c.epsilon_decay_steps, 1, 100000000);
  r.get("param_noise", c.param_noise, 0.0, 10.0);
  r.get("state_mean", c.state_mean);
  r.get("state_std", c.state_std);
  for (const char* key : {"state_mean", "state_std"}) {
    const auto& v = std::string(key) == "state_mean" ? c.state_mean : c.state_std;
    if (!v.empty() && static_cast<int>(v.size()) != ctx.state_dim) {
      r.fail(key, std::to_string(v.size()) + " entries", std::to_string(ctx.state_dim) + " entries");
    }
  }
  r.rejectUnknownKeys();
  return std::make_unique<PdqnAgent>(ctx, c);
}

PdqnAgent::PdqnAgent(const AgentContext& ctx, PdqnConfig cfg)
    : cfg_(std::move(cfg)),
      ds_(ctx.state_dim),
      K_(static_cast<int>(ctx.skills.size())),
      dx_(0),
      skills_(ctx.skills),
      gen_(at::detail::createCPUGenerator(ctx.seed)) {
  for (const auto& s : skills_) {
    offset_.push_back(dx_);
    dx_ += s.z_dim;
  }
  mean_ = cfg_.state_mean.empty() ? torch::zeros({ds_}) : toTensor(cfg_.state_mean).reshape({-1});
  std_ = cfg_.state_std.empty() ? torch::ones({ds_}) : toTensor(cfg_.state_std).reshape({-1});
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
}

double PdqnAgent::epsilon() const {
  const double f = std::min(1.0, static_cast<double>(env_steps_) / cfg_.epsilon_decay_steps);
  return cfg_.epsilon_start + f * (cfg_.epsilon_end - cfg_.epsilon_start);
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

Losses PdqnAgent::update(const Batch& b) {
  Losses out;
  torch::Tensor sn = norm(b.s), sn2 = norm(b.s2);
  torch::Tensor target;
  {
    torch::NoGradGuard ng;
    torch::Tensor q2 = q_target_->forward(torch::cat({sn2, params(actor_target_, sn2)}, 1));
    target = cfg_.reward_scale * b.r +
             cfg_.gamma * (1.0 - b.terminal) * std::get<0>(q2.max(1, true));
  }
  torch::Tensor q_pred = q_->forward(torch::cat({sn, b.z}, 1)).gather(1, b.k.unsqueeze(1));
  torch::Tensor lq = 0.5 * torch::mse_loss(q_pred, target);
  opt_q_->zero_grad();
  lq.backward();
  opt_q_->step();
  out["loss_q"] = lq.item<double>();
  out["q_mean"] = q_pred.mean().item<double>();

  torch::Tensor la = -q_->forward(torch::cat({sn, params(actor_, sn)}, 1)).sum(1).mean();
  opt_actor_->zero_grad();
  la.backward();
  opt_actor_->step();
  out["loss_actor"] = la.item<double>();
  mlps_skills::softUpdate(*q_target_, *q_, cfg_.target_tau);
  mlps_skills::softUpdate(*actor_target_, *actor_, cfg_.target_tau);
  return out;
}

void PdqnAgent::saveWeights(torch::serialize::OutputArchive& a) {
  a.write("norm.mean", mean_, true);
  a.write("norm.std", std_, true);
  saveModule(a, "actor", *actor_);
  saveModule(a, "actor_target", *actor_target_);
  saveModule(a, "q", *q_);
  saveModule(a, "q_target", *q_target_);
}

void PdqnAgent::loadWeights(torch::serialize::InputArchive& a) {
  a.read("norm.mean", mean_, true);
  a.read("norm.std", std_, true);
  loadModule(a, "actor", *actor_);
  loadModule(a, "actor_target", *actor_target_);
  loadModule(a, "q", *q_);
  loadModule(a, "q_target", *q_target_);
}

void PdqnAgent::saveState(torch::serialize::OutputArchive& a) {
  saveWeights(a);
  saveOptimizer(a, "opt.actor", *opt_actor_);
  saveOptimizer(a, "opt.q", *opt_q_);
  saveGenerator(a, "gen", gen_);
  a.write("counters", torch::tensor({env_steps_}));
}

void PdqnAgent::loadState(torch::serialize::InputArchive& a) {
  loadWeights(a);
  loadOptimizer(a, "opt.actor", *opt_actor_);
  loadOptimizer(a, "opt.q", *opt_q_);
  loadGenerator(a, "gen", gen_);
  torch::Tensor c;
  a.read("counters", c);
  env_steps_ = c[0].item<int64_t>();
}

}  // namespace mlps_hps
