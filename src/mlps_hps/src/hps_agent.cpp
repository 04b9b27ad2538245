#include "mlps_hps/hps_agent.h"

#include <cmath>
#include <stdexcept>

#include "mlps_hps/gumbel.h"

namespace mlps_hps {

namespace {

// Per-dimension tanh-Gaussian log density of the actor's sample (the network's own log_prob
// sums over all dims; skills use only their first z_dim of the shared head).
torch::Tensor perDimLogProb(const mlps_skills::ActorOutput& o) {
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  torch::Tensor u = o.pre_tanh;
  torch::Tensor normal = -0.5 * ((u - o.mean) / o.log_std.exp()).pow(2) - o.log_std - half_log_2pi;
  torch::Tensor correction = 2.0 * (std::log(2.0) - u - torch::softplus(-2.0 * u));
  return normal - correction;
}

}  // namespace

HpsConfig readHpsConfig(const mlps_sim::ConfigReader& r, int state_dim) {
  HpsConfig c;
  c.hidden = readWidths(r, "hidden", c.hidden);
  r.get("lr", c.lr, 1e-7, 1.0);
  r.get("gamma", c.gamma, 0.0, 1.0);
  r.get("reward_scale", c.reward_scale, 1e-6, 1e6);
  r.get("alpha", c.alpha, 0.0, 1e3);
  r.get("discrete_entropy", c.discrete_entropy, 0.0, 1e3);
  r.get("tau_act", c.tau_act, 1e-3, 100.0);
  r.get("tau_update", c.tau_update, 1e-3, 100.0);
  r.get("target_tau", c.target_tau, 1e-6, 1.0);
  r.getChoice("exploration", c.exploration, {"gumbel_softmax", "epsilon_greedy"});
  readEpsilon(r, c.epsilon_start, c.epsilon_end, c.epsilon_decay_steps);
  r.get("epsilon_random_z", c.epsilon_random_z);
  if (c.epsilon_random_z && c.exploration != "epsilon_greedy") {
    r.fail("epsilon_random_z", "true", "false unless exploration is epsilon_greedy");
  }
  r.getChoice("critic", c.critic, {"joint", "two"});
  r.get("twin_critic", c.twin_critic);
  if (c.twin_critic && c.critic != "joint") {
    r.fail("twin_critic", "true", "false with critic: two");
  }
  r.getChoice("discrete_update", c.discrete_update, {"gumbel_softmax", "expected"});
  if (c.discrete_update == "expected" && c.critic != "joint") {
    r.fail("discrete_update", c.discrete_update, "gumbel_softmax with critic: two");
  }
  r.getChoice("discrete_loss", c.discrete_loss, {"reverse_kl", "forward_kl"});
  if (c.discrete_loss == "forward_kl" && c.discrete_update != "expected") {
    r.fail("discrete_loss", c.discrete_loss, "reverse_kl unless discrete_update is expected");
  }
  if (c.discrete_loss == "forward_kl" && c.discrete_entropy <= 0.0) {
    r.fail("discrete_loss", c.discrete_loss,
           "reverse_kl unless discrete_entropy > 0 (the target's temperature)");
  }
  readStateNorm(r, state_dim, c.state_mean, c.state_std);
  return c;
}

std::unique_ptr<PamdpAgent> HpsAgent::create(const AgentContext& ctx,
                                             const mlps_sim::ConfigReader& r) {
  std::string algorithm = "hps";
  r.getChoice("algorithm", algorithm, {"hps"});
  HpsConfig c = readHpsConfig(r, ctx.state_dim);
  r.rejectUnknownKeys();
  return std::make_unique<HpsAgent>(ctx, c);
}

HpsAgent::HpsAgent(const AgentContext& ctx, HpsConfig cfg)
    : AgentBase(ctx, cfg.state_mean, cfg.state_std), cfg_(std::move(cfg)), dz_(maxZDim()) {
  masks_ = skillMasks(dz_);

  torch::manual_seed(ctx.seed);  // network initialisation
  pi_d_ = mlps_skills::Mlp(ds_, cfg_.hidden, K_);
  {
    // Near-uniform initial pi_d, like the small last-layer init of the SAC actor.
    torch::NoGradGuard ng;
    auto params = pi_d_->parameters();
    params[params.size() - 2].mul_(1e-2);
    params.back().zero_();
  }
  q_ = mlps_skills::Critic(ds_, dz_, K_, cfg_.hidden);
  if (cfg_.twin_critic) q2_ = mlps_skills::Critic(ds_, dz_, K_, cfg_.hidden);
  v_ = mlps_skills::Critic(ds_, 0, 0, cfg_.hidden);
  v_target_ = mlps_skills::Critic(ds_, 0, 0, cfg_.hidden);
  mlps_skills::hardUpdate(*v_target_, *v_);
  auto adam = [&](const std::vector<torch::Tensor>& p) {
    return std::make_unique<torch::optim::Adam>(p, torch::optim::AdamOptions(cfg_.lr));
  };
  opt_d_ = adam(pi_d_->parameters());
  opt_q_ = adam(q_->parameters());
  if (q2_) opt_q2_ = adam(q2_->parameters());
  opt_v_ = adam(v_->parameters());
  if (dz_ > 0) {
    pi_c_ = mlps_skills::TanhGaussianActor(ds_, K_, dz_, cfg_.hidden);
    opt_c_ = adam(pi_c_->parameters());
  }
  if (cfg_.critic == "two") {
    qd_ = mlps_skills::Critic(ds_, 0, K_, cfg_.hidden);
    opt_qd_ = adam(qd_->parameters());
  }
  addModule("pi_d", *pi_d_);
  if (pi_c_) addModule("pi_c", *pi_c_);
  addModule("q", *q_);
  if (q2_) addModule("q2", *q2_);
  if (qd_) addModule("qd", *qd_);
  addModule("v", *v_);
  addModule("v_target", *v_target_);
  addOptimizer("opt.d", *opt_d_);
  if (opt_c_) addOptimizer("opt.c", *opt_c_);
  addOptimizer("opt.q", *opt_q_);
  if (opt_q2_) addOptimizer("opt.q2", *opt_q2_);
  if (opt_qd_) addOptimizer("opt.qd", *opt_qd_);
  addOptimizer("opt.v", *opt_v_);
  addCounter(env_steps_);
  addCounter(updates_);
}

double HpsAgent::epsilon() const {
  return linearEpsilon(cfg_.epsilon_start, cfg_.epsilon_end, cfg_.epsilon_decay_steps, env_steps_);
}

torch::Tensor HpsAgent::onehot(const torch::Tensor& k) const {
  return torch::one_hot(k, K_).to(torch::kFloat);
}

torch::Tensor HpsAgent::logits(const torch::Tensor& s) { return pi_d_->forward(norm(s)); }

torch::Tensor HpsAgent::q(const torch::Tensor& s, const torch::Tensor& k, const torch::Tensor& z) {
  torch::Tensor y = onehot(k);
  return q_->forward(norm(s), z * torch::matmul(y, masks_), y);
}

torch::Tensor HpsAgent::actorQ(const torch::Tensor& sn, const torch::Tensor& z,
                               const torch::Tensor& y) {
  torch::Tensor q1 = q_->forward(sn, z, y);
  return q2_ ? torch::min(q1, q2_->forward(sn, z, y)) : q1;
}

torch::Tensor HpsAgent::v(const torch::Tensor& s, bool target) {
  return (target ? v_target_ : v_)->forward(norm(s), torch::Tensor(), torch::Tensor());
}

Decision HpsAgent::act(const std::vector<double>& state, bool explore) {
  torch::NoGradGuard ng;
  torch::Tensor s = toTensor(state);
  torch::Tensor sn = norm(s);
  torch::Tensor lg = pi_d_->forward(sn);
  Decision d;
  bool random_k = false;
  if (!explore) {
    d.k = static_cast<int>(lg.argmax(-1).item<int64_t>());
  } else if (cfg_.exploration == "gumbel_softmax") {
    d.k = static_cast<int>(gumbelSoftmax(lg, cfg_.tau_act, true, gen_).argmax(-1).item<int64_t>());
  } else {
    random_k = torch::rand({1}, gen_).item<double>() < epsilon();
    d.k = random_k ? static_cast<int>(torch::randint(K_, {1}, gen_, torch::kLong).item<int64_t>())
                   : static_cast<int>(lg.argmax(-1).item<int64_t>());
  }
  torch::Tensor y = onehot(torch::tensor({static_cast<int64_t>(d.k)}));
  torch::Tensor z = torch::zeros({1, dz_});
  if (dz_ > 0 && random_k && cfg_.epsilon_random_z) {
    z = (2.0 * torch::rand({1, dz_}, gen_) - 1.0) * masks_[d.k];
  } else if (dz_ > 0) {
    z = pi_c_->forward(sn, y, !explore, gen_).action * masks_[d.k];
  }
  d.stored = toVector(z);
  d.z.assign(d.stored.begin(), d.stored.begin() + skills_[d.k].z_dim);
  d.q = q_->forward(sn, z, y).item<double>();
  return d;
}

std::vector<SkillValue> HpsAgent::skillValues(const std::vector<double>& state) {
  torch::NoGradGuard ng;
  torch::Tensor sn = norm(toTensor(state)).expand({K_, ds_});
  torch::Tensor y = torch::eye(K_);
  torch::Tensor z = torch::zeros({K_, dz_});
  if (dz_ > 0) z = pi_c_->forward(sn, y, true, gen_).action * masks_;  // the mean: no draw
  torch::Tensor q = q_->forward(sn, z, y).reshape({K_});
  torch::Tensor prob = torch::softmax(pi_d_->forward(sn.slice(0, 0, 1)), -1).reshape({K_});
  std::vector<SkillValue> out(K_);
  for (int k = 0; k < K_; ++k) {
    out[k].prob = prob[k].item<double>();
    out[k].q = q[k].item<double>();
  }
  return out;
}

HpsAgent::PolicySample HpsAgent::samplePolicy(const torch::Tensor& sn) {
  PolicySample p;
  torch::Tensor lg = pi_d_->forward(sn);
  p.y = cfg_.exploration == "gumbel_softmax" ? gumbelSoftmax(lg, cfg_.tau_update, true, gen_)
                                             : straightThrough(torch::softmax(lg, -1));
  torch::Tensor log_pd = torch::log_softmax(lg, -1);
  p.logp_d = (log_pd * p.y).sum(-1, true);
  p.neg_entropy_d = (log_pd.exp() * log_pd).sum(-1, true);
  const int64_t n = sn.size(0);
  if (dz_ == 0) {
    p.z = torch::zeros({n, 0});
    p.logp_c = torch::zeros({n, 1});
    return p;
  }
  mlps_skills::ActorOutput o = pi_c_->forward(sn, p.y, false, gen_);
  torch::Tensor mask = torch::matmul(p.y, masks_);
  p.z = o.action * mask;
  p.logp_c = (perDimLogProb(o) * mask).sum(-1, true);
  return p;
}

torch::Tensor HpsAgent::criticTarget(const Batch& b) {
  torch::NoGradGuard ng;
  return cfg_.reward_scale * b.r + cfg_.gamma * (1.0 - b.terminal) * v(b.s2, true);
}

HpsAgent::ActorTerms HpsAgent::expectedActorTerms(const torch::Tensor& sn) {
  ActorTerms a;
  const int64_t n = sn.size(0);
  torch::Tensor log_pd = torch::log_softmax(pi_d_->forward(sn), -1);  // [N, K]
  torch::Tensor pd = log_pd.exp();
  std::vector<torch::Tensor> soft_q, logp_c;  // per k: Q(s, k, z_k) - alpha log pi_c, log pi_c
  torch::Tensor loss_c = torch::zeros({n, 1});
  for (int k = 0; k < K_; ++k) {
    torch::Tensor y = onehot(torch::full({n}, k, torch::kLong));
    torch::Tensor z = torch::zeros({n, dz_}), lp = torch::zeros({n, 1});
    if (dz_ > 0 && skills_[k].z_dim > 0) {
      mlps_skills::ActorOutput o = pi_c_->forward(sn, y, false, gen_);
      z = o.action * masks_[k];
      lp = (perDimLogProb(o) * masks_[k]).sum(-1, true);
    }
    torch::Tensor q = actorQ(sn, z, y);
    loss_c = loss_c + cfg_.alpha * lp - q;  // each skill's z policy, whatever pi_d prefers
    soft_q.push_back(q - cfg_.alpha * lp);
    logp_c.push_back(lp);
  }
  torch::Tensor sq = torch::cat(soft_q, 1).detach();  // [N, K]
  torch::Tensor loss_d;
  if (cfg_.discrete_loss == "forward_kl") {
    const torch::Tensor target = torch::softmax(sq / cfg_.discrete_entropy, -1);
    loss_d = -cfg_.discrete_entropy * (target * log_pd).sum(-1, true);
  } else {
    loss_d = (pd * (cfg_.discrete_entropy * log_pd - sq)).sum(-1, true);
  }
  a.loss = (loss_c / K_ + loss_d).mean();
  a.v_target = (pd * (sq - cfg_.discrete_entropy * log_pd)).sum(-1, true).detach();
  a.p.logp_c = (pd * torch::cat(logp_c, 1)).sum(-1, true).detach();
  a.q = (pd * sq).sum(-1, true).detach();
  return a;
}

HpsAgent::ActorTerms HpsAgent::actorTerms(const torch::Tensor& sn) {
  if (cfg_.discrete_update == "expected") return expectedActorTerms(sn);
  ActorTerms a;
  a.p = samplePolicy(sn);
  const PolicySample& p = a.p;
  // The entropy of pi_d in closed form: the gradient of log pi_d(k~) through the straight-through
  // sample is biased and its score part averages to zero, so pi_d still collapsed with it.
  torch::Tensor loss = cfg_.alpha * p.logp_c + cfg_.discrete_entropy * p.neg_entropy_d;
  if (qd_) {
    // HHQN: pi_d follows Q(s, k), pi_c follows Q(s, k, z) with k fixed.
    a.q = q_->forward(sn, p.z, p.y.detach());
    loss = loss - qd_->forward(sn, torch::Tensor(), p.y);
  } else {
    a.q = actorQ(sn, p.z, p.y);
  }
  a.loss = (loss - a.q).mean();
  a.v_target = (a.q - cfg_.alpha * p.logp_c - cfg_.discrete_entropy * p.neg_entropy_d).detach();
  return a;
}

torch::Tensor HpsAgent::actorLoss(const torch::Tensor& s) { return actorTerms(norm(s)).loss; }

Losses HpsAgent::update(const Batch& b) {
  Losses out;
  torch::Tensor sn = norm(b.s);
  torch::Tensor y = onehot(b.k);
  torch::Tensor target = criticTarget(b);

  // Critic(s).
  const torch::Tensor z = b.z * torch::matmul(y, masks_);  // the stored z, masked to skill k
  torch::Tensor q_pred = q_->forward(sn, z, y);
  torch::Tensor lq = 0.5 * torch::mse_loss(q_pred, target);
  out["loss_q"] = minimize(lq, {opt_q_.get()});
  out["q_mean"] = q_pred.mean().item<double>();
  if (q2_) {
    torch::Tensor q2_pred = q2_->forward(sn, z, y);
    minimize(0.5 * torch::mse_loss(q2_pred, target), {opt_q2_.get()});
  }
  if (qd_) {
    torch::Tensor qd_pred = qd_->forward(sn, torch::Tensor(), y);
    torch::Tensor lqd = 0.5 * torch::mse_loss(qd_pred, target);
    out["loss_qd"] = minimize(lqd, {opt_qd_.get()});
  }

  // Actors, then V towards the soft value of the fresh sample.
  ActorTerms a = actorTerms(sn);
  const PolicySample& p = a.p;
  out["loss_actor"] = minimize(a.loss, {opt_d_.get(), opt_c_.get()});
  out["entropy_c"] = -p.logp_c.mean().item<double>();

  torch::Tensor lv =
      0.5 * torch::mse_loss(v_->forward(sn, torch::Tensor(), torch::Tensor()), a.v_target);
  out["loss_v"] = minimize(lv, {opt_v_.get()});
  mlps_skills::softUpdate(*v_target_, *v_, cfg_.target_tau);
  ++updates_;
  return out;
}

}  // namespace mlps_hps
