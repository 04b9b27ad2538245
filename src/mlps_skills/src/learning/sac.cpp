#include "mlps_skills/learning/sac.h"

#include "learning/sac_losses.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mlps_skills {

using sac_detail::concat;
using sac_detail::setRequiresGrad;

Sac::Sac(int obs_dim, int act_dim, int z_dim, const SacConfig& cfg)
    : cfg_(cfg), gen_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  actor = TanhGaussianActor(obs_dim, z_dim, act_dim, cfg.hidden);
  q1 = QNetwork(obs_dim, act_dim, z_dim, cfg.hidden);
  q2 = QNetwork(obs_dim, act_dim, z_dim, cfg.hidden);
  v = VNetwork(obs_dim, 0, z_dim, cfg.hidden);
  v_target = VNetwork(obs_dim, 0, z_dim, cfg.hidden);
  hardUpdate(*v_target, *v);
  if (cfg.threads != 1 && cfg.threads != 2)
    throw std::invalid_argument("SacConfig::threads = " + std::to_string(cfg.threads) +
                                ": allowed 1 or 2");
  if (cfg.threads == 2) pair_ = std::make_unique<PairRunner>();
  auto opts = torch::optim::AdamOptions(cfg.lr);
  actor_opt_ = std::make_unique<torch::optim::Adam>(actor->parameters(), opts);
  q_opt_ = std::make_unique<torch::optim::Adam>(concat(q1->parameters(), q2->parameters()), opts);
  v_opt_ = std::make_unique<torch::optim::Adam>(v->parameters(), opts);
}

void Sac::setNormalizer(const torch::Tensor& mean, const torch::Tensor& std) {
  actor->setNormalizer(mean, std);
  for (auto* c : {&q1, &q2, &v, &v_target}) (*c)->setNormalizer(mean, std);
}

std::vector<std::pair<std::string, torch::nn::Module*>> Sac::modules() {
  return {{"actor", actor.get()},
          {"q1", q1.get()},
          {"q2", q2.get()},
          {"v", v.get()},
          {"v_target", v_target.get()}};
}

std::vector<std::pair<std::string, torch::optim::Optimizer*>> Sac::optimizers() {
  return {{"actor_opt", actor_opt_.get()}, {"q_opt", q_opt_.get()}, {"v_opt", v_opt_.get()}};
}

SacStats Sac::update(const SacBatch& b, const torch::Tensor& z, const torch::Tensor& encoder_loss,
                     torch::optim::Optimizer* encoder_opt, const BehaviourCloning* bc) {
  if (pair_) {
    if (bc) throw std::invalid_argument("Sac::update: behaviour cloning needs threads 1");
    return updateTwoThreads(b, z, encoder_loss, encoder_opt);
  }
  SacStats st;
  const bool has_z = z.defined() && z.size(-1) > 0;
  torch::Tensor zd = has_z ? z.detach() : torch::Tensor();

  // Q loss; its gradient also reaches the encoder through z (PEARL).
  torch::Tensor q1_pred = q1->forward(b.obs, b.action, has_z ? z : torch::Tensor());
  torch::Tensor q2_pred = q2->forward(b.obs, b.action, has_z ? z : torch::Tensor());
  torch::Tensor q_target =
      sac_detail::qTarget(cfg_, v_target, b.reward, b.terminal, b.next_obs, zd);
  torch::Tensor q_loss = sac_detail::qLoss(q1_pred, q2_pred, q_target);
  torch::Tensor total = q_loss;
  if (encoder_loss.defined()) total = total + encoder_loss;
  q_opt_->zero_grad();
  if (encoder_opt) encoder_opt->zero_grad();
  total.backward();
  q_opt_->step();
  if (encoder_opt) encoder_opt->step();

  // V and actor with z detached; Q is evaluated after its step, as PEARL does.
  ActorOutput pi = actor->forward(b.obs, zd, false, gen_);
  torch::Tensor v_pred = v->forward(b.obs, torch::Tensor(), zd);
  // The actor's gradient needs dQ/da only: freezing Q's weights skips their weight gradients.
  setRequiresGrad(*q1, false);
  setRequiresGrad(*q2, false);
  torch::Tensor q_new =
      torch::min(q1->forward(b.obs, pi.action, zd), q2->forward(b.obs, pi.action, zd));
  torch::Tensor v_loss = sac_detail::vLoss(v_pred, q_new, pi);
  v_opt_->zero_grad();
  v_loss.backward();
  v_opt_->step();
  softUpdate(*v_target, *v, cfg_.tau);

  torch::Tensor policy_loss = sac_detail::policyLoss(cfg_, pi, q_new);
  if (bc) policy_loss = policy_loss + cloningLoss(*bc, q_new, st);
  actor_opt_->zero_grad();
  policy_loss.backward();
  actor_opt_->step();
  setRequiresGrad(*q1, true);
  setRequiresGrad(*q2, true);

  st.q_loss = q_loss.item<double>();
  st.v_loss = v_loss.item<double>();
  st.policy_loss = policy_loss.item<double>();
  st.log_pi = pi.log_prob.mean().item<double>();
  st.q_mean = q1_pred.mean().item<double>();
  if (encoder_loss.defined()) st.encoder_loss = encoder_loss.item<double>();
  return st;
}

torch::Tensor Sac::cloningLoss(const BehaviourCloning& bc, const torch::Tensor& q_new,
                               SacStats& st) {
  const bool has_z = bc.z.defined() && bc.z.size(-1) > 0;
  const torch::Tensor zd = has_z ? bc.z.detach() : torch::Tensor();
  const torch::Tensor mean_action = actor->forward(bc.obs, zd, true, gen_).action;
  torch::Tensor keep = torch::ones({bc.obs.size(0), 1});
  if (bc.q_filter) {
    torch::NoGradGuard ng;
    auto q = [&](const torch::Tensor& a) {
      return torch::min(q1->forward(bc.obs, a, zd), q2->forward(bc.obs, a, zd));
    };
    keep = (q(bc.action) > q(mean_action.detach())).to(torch::kFloat);
  }
  const torch::Tensor err = (mean_action - bc.action).pow(2).sum(-1, true);
  const torch::Tensor loss = (keep * err).mean();
  st.bc_loss = loss.item<double>();
  st.bc_kept = keep.mean().item<double>();
  // TD3+BC's scale: the cloning term keeps its weight as the critic's values grow (at least 1,
  // so that it does not vanish while Q is still near 0 and the entropy term rules the loss).
  return bc.weight * std::max(1.0, q_new.abs().mean().item<double>()) * loss;
}

}  // namespace mlps_skills
