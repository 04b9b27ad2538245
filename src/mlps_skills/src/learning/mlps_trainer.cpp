#include "mlps_skills/learning/mlps_trainer.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "mlps_skills/analysis/dtw.h"
#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/replay_memory.h"

namespace mlps_skills {

namespace {

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

torch::Tensor rows(std::vector<float>& v, int n, int d) {
  return torch::from_blob(v.data(), {n, d}, torch::kFloat);
}

// C distinct tasks out of n (partial Fisher-Yates on the trainer's rng).
std::vector<int> sampleDistinct(int n, int c, std::mt19937_64& rng) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  for (int i = 0; i < c; ++i) {
    std::uniform_int_distribution<int> u(i, n - 1);
    std::swap(all[i], all[u(rng)]);
  }
  all.resize(c);
  return all;
}

}  // namespace

MlpsTrainer::MlpsTrainer(const SkillTrainConfig& cfg)
    : cfg_(cfg), gen_(at::make_generator<at::CPUGeneratorImpl>(cfg.mlps.seed + 1)) {
  const MlpsConfig& m = cfg_.mlps;
  env_ =
      mlps_sim::makeEnv(cfg_.robot, mlps_sim::ConfigReader(cfg_.robot_config, "robot_config"),
                        cfg_.family, mlps_sim::ConfigReader(cfg_.family_config, "family_config"));
  mlps_sim::Rng probe(m.seed);
  env_->reset(env_->family().sample(probe), m.seed);
  env_layout_ = env_->layout();
  layout_ = selectLayout(env_layout_, m.policy_dims);  // throws naming an unknown entry
  if (!m.policy_dims.empty()) policy_idx_ = env_layout_.indices(m.policy_dims);
  obs_dim_ = layout_.size();
  act_dim_ = env_->actionDim();
  if (m.latent_dim > 0) {
    enc_idx_ = layout_.indices(m.encoder_dims);
    dtw_idx_ = layout_.indices(m.dtw_dims);
    spec_ = makeContextSpec(m, layout_, m.encoder_dims, act_dim_);
    ctx_dim_ = spec_.dim();
  }
  torch::manual_seed(m.seed);
  sac_ = std::make_unique<Sac>(obs_dim_, act_dim_, m.latent_dim, m.sac);
  sac_->generator().set_current_seed(m.seed + 2);
  if (m.latent_dim > 0) {
    const EncoderSpec es = makeEncoderSpec(m, spec_, m.latent_dim);
    encoder_ = makeEncoder(es);
    target_encoder_ = makeEncoder(es);
    hardUpdate(*target_encoder_, *encoder_);
    nce_w_ = torch::rand({m.latent_dim, m.latent_dim}).requires_grad_(true);
    std::vector<torch::Tensor> params = encoder_->parameters();
    params.push_back(nce_w_);
    encoder_opt_ = std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(m.lr));
  }
  rng_.seed(m.seed);
  // The encoder buffer is cleared before each task's collection, so it never holds more than
  // one collection's worth (the initial one or prior + posterior steps, plus the overshoot of the
  // last whole episode).
  const int64_t enc_cap = std::max<int64_t>(
      1, std::min<int64_t>(
             m.replay_capacity,
             std::max(m.initial_steps, m.steps_prior + m.steps_posterior) + env_->horizon()));
  // Before allocating: a replay that cannot fit is refused naming replay_capacity.
  checkReplayMemory(m.train_tasks, obs_dim_, act_dim_, m.replay_capacity,
                    m.latent_dim > 0 ? enc_cap : 1);
  replay_ = MultiTaskReplay(m.train_tasks, obs_dim_, act_dim_, m.replay_capacity,
                            m.latent_dim > 0 ? enc_cap : 1, dtw_idx_);
  if (m.demonstrations.episodes > 0) demonstrator_ = makeDemonstrator(m.demonstrations, *env_);
  refreshPolicy();
}

int MlpsTrainer::horizon() const { return env_->horizon(); }

std::vector<mlps_sim::TaskParams> MlpsTrainer::sampleTasks(int n, std::uint64_t seed) const {
  mlps_sim::Rng rng(seed);
  std::vector<mlps_sim::TaskParams> out;
  for (int i = 0; i < n; ++i) out.push_back(env_->family().sample(rng));
  return out;
}

void MlpsTrainer::initialize() {
  const MlpsConfig& m = cfg_.mlps;
  if (m.task_sampling == "stratified") {
    mlps_sim::Rng rng(rng_());
    train_tasks_ = mlps_sim::sampleLatinHypercube(env_->family(), m.train_tasks, rng);
  } else {
    train_tasks_ = sampleTasks(m.train_tasks, rng_());
  }
  for (int t = 0; t < m.train_tasks; ++t) collect(t, m.initial_steps, true, true);
  if (m.demonstrations.episodes > 0) makeDemonstrations(true);
  fitNormalizers();
  refreshPolicy();
}

void MlpsTrainer::refreshPolicy() {
  policy_ = std::make_unique<EigenTanhGaussianPolicy>(actorWeights());
}

void MlpsTrainer::fitNormalizers() {
  // Mean/std of every stored observation (and context feature), fixed after the initial data.
  std::vector<double> s(obs_dim_, 0.0), s2(obs_dim_, 0.0), c(ctx_dim_, 0.0), c2(ctx_dim_, 0.0);
  long n = 0;
  TransitionBatch b;
  std::vector<float> feat;
  for (int t = 0; t < replay_.numTasks(); ++t) {
    const TaskReplay& r = replay_.rl(t);
    if (r.size() == 0) continue;
    b.resize(static_cast<int>(r.size()), obs_dim_, act_dim_);
    for (int64_t i = 0; i < r.size(); ++i) {
      Transition tr = r.get(i);
      std::copy(tr.obs.begin(), tr.obs.end(), b.obs.begin() + i * obs_dim_);
      std::copy(tr.action.begin(), tr.action.end(), b.action.begin() + i * act_dim_);
      std::copy(tr.next_obs.begin(), tr.next_obs.end(), b.next_obs.begin() + i * obs_dim_);
      b.reward[i] = tr.reward;
      for (int k = 0; k < obs_dim_; ++k) {
        s[k] += tr.obs[k];
        s2[k] += double(tr.obs[k]) * tr.obs[k];
      }
    }
    if (ctx_dim_ > 0) {
      feat.resize(static_cast<size_t>(b.rows) * ctx_dim_);
      contextRows(spec_, b, feat.data());
      for (int i = 0; i < b.rows; ++i)
        for (int k = 0; k < ctx_dim_; ++k) {
          double v = feat[static_cast<size_t>(i) * ctx_dim_ + k];
          c[k] += v;
          c2[k] += v * v;
        }
    }
    n += b.rows;
  }
  if (n == 0) return;
  // The initial data come from the prior policy near the start, so some observation dims barely
  // vary there (z and vz resting on the floor, y before the door) and span far more later: scaling
  // them by that tiny std would feed the actor and critics values tens to thousands of stds out of
  // range once the robot moves on (past the door, into a wall). Observation stds are floored at
  // obs_std_floor (1 on the courses, whose dims are metres and m/s). Context features get the same
  // floor: their state dims are the same positions, and the reward's initial spread (random-walk
  // progress, ~0.1) is far below the door and goal bonuses that arrive later (10-20), which would
  // otherwise be fed as 100+ stds. With context_step_scale: own the per-step columns (reward, s' -
  // s) keep their own std instead, and the encoder clamps what the bonuses would otherwise make
  // huge.
  auto stats = [n](const std::vector<double>& a, const std::vector<double>& a2,
                   const std::vector<double>& floor, torch::Tensor& mu, torch::Tensor& sd) {
    const int d = static_cast<int>(a.size());
    mu = torch::zeros({d});
    sd = torch::ones({d});
    for (int k = 0; k < d; ++k) {
      double mean = a[k] / n, var = std::max(0.0, a2[k] / n - mean * mean);
      mu[k] = mean;
      sd[k] = var < 1e-12 ? 1.0 : std::max(floor[k], std::sqrt(var));  // constant: unscaled
    }
  };
  torch::Tensor mu, sd;
  const double std_floor = cfg_.mlps.obs_std_floor;
  stats(s, s2, std::vector<double>(obs_dim_, std_floor), mu, sd);
  sac_->setNormalizer(mu, sd);
  if (encoder_) {
    std::vector<double> floor(ctx_dim_, std_floor);
    if (cfg_.mlps.context_step_scale == "own")
      for (int k : spec_.stepColumns()) floor[k] = 0.0;
    stats(c, c2, floor, mu, sd);
    encoder_->setNormalizer(mu, sd);
    target_encoder_->setNormalizer(mu, sd);
  }
}

torch::Tensor MlpsTrainer::trajectoryContext(const TaskReplay& buf,
                                             const TrajectoryRecord& t) const {
  TransitionBatch b;
  buf.trajectoryTransitions(t, b);
  std::vector<float> r(static_cast<size_t>(b.rows) * ctx_dim_);
  contextRows(spec_, b, r.data());
  return sequenceContext(spec_, r, b.rows);
}

std::vector<float> MlpsTrainer::priorSample(at::Generator& gen) const {
  torch::Tensor z = torch::randn({cfg_.mlps.latent_dim}, gen, torch::kFloat);
  return std::vector<float>(z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
}

std::vector<float> MlpsTrainer::posteriorSample(int task) {
  const MlpsConfig& m = cfg_.mlps;
  const TaskReplay& enc = replay_.encoder(task);
  torch::NoGradGuard ng;
  torch::Tensor ctx;
  if (m.encoder == "sequential") {
    if (enc.trajectories().empty()) return priorSample(gen_);
    ctx = trajectoryContext(enc, enc.trajectories().back());
  } else {
    if (enc.size() == 0) return priorSample(gen_);
    TransitionBatch b;
    replay_.sample({task}, m.embedding_batch, MultiTaskReplay::Buffer::kEncoder, rng_, b);
    std::vector<float> r(static_cast<size_t>(b.rows) * ctx_dim_);
    contextRows(spec_, b, r.data());
    ctx = torch::from_blob(r.data(), {1, b.rows, ctx_dim_}, torch::kFloat).clone();
  }
  torch::Tensor z = samplePosterior(encoder_->encode(ctx), gen_).reshape({-1}).contiguous();
  return std::vector<float>(z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
}

void MlpsTrainer::collect(int task, int steps, bool prior, bool to_encoder) {
  const bool latent = cfg_.mlps.latent_dim > 0;
  int done = 0;
  while (done < steps) {
    std::vector<float> z;
    if (latent) z = prior ? priorSample(gen_) : posteriorSample(task);
    // Whole episodes, as PEARL's sampler collects them: cutting the last one at the step budget
    // would hide the end of the task (the goal bonus) whenever the budget is shorter than the
    // time the exploring policy needs to get there.
    Episode e = rollout(*env_, train_tasks_[task], rng_(), *policy_, z, false, rng_,
                        env_->horizon(), policy_idx_);
    store(task, e, to_encoder && latent, e.success);
    done += e.steps;
    env_steps_ += e.steps;
    acc_return_ += e.ret;
    acc_success_ += e.success ? 1.0 : 0.0;
    ++acc_episodes_;
  }
}

void MlpsTrainer::store(int task, const Episode& e, bool to_encoder, bool success) {
  for (int t = 0; t < e.steps; ++t) {
    const size_t o = static_cast<size_t>(t) * obs_dim_;
    replay_.add(task, e.obs.data() + o, e.action.data() + static_cast<size_t>(t) * act_dim_,
                e.reward[t], e.next_obs.data() + o, e.terminal[t] > 0.5f, to_encoder);
  }
  replay_.endTrajectory(task, success);
}

void MlpsTrainer::makeDemonstrations(bool to_rl) {
  const MlpsConfig& m = cfg_.mlps;
  const DemonstrationConfig& d = m.demonstrations;
  const int horizon = env_->horizon();
  demo_ = MultiTaskReplay(m.train_tasks, obs_dim_, act_dim_,
                          static_cast<int64_t>(d.episodes) * horizon, 1);
  std::mt19937_64 rng(m.seed ^ 0x64656d6fULL);  // "demo": independent of the trainer's rng_
  double ret = 0, solved = 0;
  long steps = 0;
  for (int task = 0; task < m.train_tasks; ++task)
    for (int i = 0; i < d.episodes; ++i) {
      Episode e = demonstrate(*env_, train_tasks_[task], rng(), *demonstrator_, d, m.action_scale,
                              rng, policy_idx_);
      for (int t = 0; t < e.steps; ++t) {
        const size_t o = static_cast<size_t>(t) * obs_dim_;
        demo_.add(task, e.obs.data() + o, e.action.data() + static_cast<size_t>(t) * act_dim_,
                  e.reward[t], e.next_obs.data() + o, e.terminal[t] > 0.5f, false);
      }
      demo_.endTrajectory(task, e.success);
      // RL buffer only, and not a success record: the smoothness loss compares the policy's own
      // successful trajectories, as in the paper.
      if (to_rl) store(task, e, false, false);
      ret += e.ret;
      solved += e.success ? 1 : 0;
      steps += e.steps;
    }
  const int n = m.train_tasks * d.episodes;
  demo_summary_ = {n, steps, solved / n, ret / n};
}

BehaviourCloning MlpsTrainer::cloningBatch(const std::vector<int>& tasks, const torch::Tensor& z) {
  const MlpsConfig& m = cfg_.mlps;
  const int c = static_cast<int>(tasks.size()), n = m.batch_size;
  TransitionBatch db;
  demo_.sample(tasks, n, MultiTaskReplay::Buffer::kRl, rng_, db);
  BehaviourCloning bc;
  bc.obs = rows(db.obs, c * n, obs_dim_).clone();
  bc.action = rows(db.action, c * n, act_dim_).clone();
  bc.z = z;  // the RL batch's z: the same tasks, the same number of rows per task
  bc.weight = m.demonstrations.bc_weight;
  bc.q_filter = m.demonstrations.q_filter;
  return bc;
}

MlpsTrainer::StepOut MlpsTrainer::trainStep() {
  const MlpsConfig& m = cfg_.mlps;
  StepOut out;
  std::vector<int> tasks = sampleDistinct(m.train_tasks, m.meta_batch, rng_);
  const int c = static_cast<int>(tasks.size()), n = m.batch_size;
  TransitionBatch rb;
  replay_.sample(tasks, n, MultiTaskReplay::Buffer::kRl, rng_, rb);
  SacBatch b;
  b.obs = rows(rb.obs, c * n, obs_dim_);
  b.action = rows(rb.action, c * n, act_dim_);
  b.reward = rows(rb.reward, c * n, 1);
  b.next_obs = rows(rb.next_obs, c * n, obs_dim_);
  b.terminal = rows(rb.done, c * n, 1);
  const bool clone = m.demonstrations.bc_weight > 0;
  if (m.latent_dim == 0) {
    BehaviourCloning bc;
    if (clone) bc = cloningBatch(tasks, torch::Tensor());
    out.sac = sac_->update(b, {}, {}, nullptr, clone ? &bc : nullptr);
    return out;
  }

  torch::Tensor ctx1, ctx2;
  Eigen::MatrixXd dist;
  const auto norm = m.dtw_normalization == "sum" ? DtwNormalization::Sum : DtwNormalization::Mean;
  auto dtwStates = [&](const TrajectoryRecord& t) {
    Eigen::MatrixXd s = t.stateMatrix();
    return m.dtw_length > 0 ? resampleTrajectory(s, m.dtw_length) : s;
  };
  if (m.encoder == "sequential") {
    // Algorithm 2: two whole trajectories per task, any pair enters the smoothness loss.
    std::vector<torch::Tensor> c1, c2;
    std::vector<Eigen::MatrixXd> s1, s2;
    for (int t : tasks) {
      const TaskReplay& r = replay_.rl(t);
      const TrajectoryRecord& a = r.sampleTrajectory(rng_);
      const TrajectoryRecord& bb = r.sampleTrajectory(rng_);
      c1.push_back(trajectoryContext(r, a));
      c2.push_back(trajectoryContext(r, bb));
      if (m.beta > 0) {
        s1.push_back(dtwStates(a));
        s2.push_back(dtwStates(bb));
      }
    }
    ctx1 = torch::cat(c1, 0);
    ctx2 = torch::cat(c2, 0);
    if (m.beta > 0) {
      dist = dtwCross(s1, s2, norm);
      out.dtw_active = true;
    }
  } else {
    // Algorithm 1: two context batches per task from its encoder buffer.
    const int k = m.embedding_batch;
    TransitionBatch e1, e2;
    replay_.sample(tasks, k, MultiTaskReplay::Buffer::kEncoder, rng_, e1);
    replay_.sample(tasks, k, MultiTaskReplay::Buffer::kEncoder, rng_, e2);
    ctx1 = torch::empty({c, k, ctx_dim_});
    ctx2 = torch::empty({c, k, ctx_dim_});
    contextRows(spec_, e1, ctx1.data_ptr<float>());
    contextRows(spec_, e2, ctx2.data_ptr<float>());
    if (m.beta > 0 && replay_.allHaveSuccess(tasks)) {
      std::vector<Eigen::MatrixXd> s;
      for (int t : tasks) s.push_back(dtwStates(replay_.rl(t).sampleSuccess(rng_)));
      dist = dtwMatrix(s, norm);
      out.dtw_active = true;
    }
  }

  Posterior post = encoder_->encode(ctx1);
  torch::Tensor z1 = samplePosterior(post, gen_);
  torch::Tensor zt;
  {
    torch::NoGradGuard ng;
    zt = samplePosterior(target_encoder_->encode(ctx2), gen_);
  }
  torch::Tensor kl = klToStandardNormal(post);
  torch::Tensor loss = m.kl_weight * kl;
  out.kl = kl.item<double>();
  if (m.alpha > 0) {
    torch::Tensor nce = infoNceBilinear(z1, zt, nce_w_);
    loss = loss + m.alpha * nce;
    out.nce = nce.item<double>();
  }
  if (out.dtw_active) {
    torch::Tensor sm = smoothnessLoss(z1, zt, dist, m.kappa);
    loss = loss + m.beta * sm;
    out.smooth = sm.item<double>();
  }
  torch::Tensor zrep = z1.unsqueeze(1).expand({c, n, m.latent_dim}).reshape({c * n, m.latent_dim});
  BehaviourCloning bc;
  if (clone) bc = cloningBatch(tasks, zrep);
  out.sac = sac_->update(b, zrep, loss, encoder_opt_.get(), clone ? &bc : nullptr);
  softUpdate(*target_encoder_, *encoder_, m.encoder_tau);
  out.z_norm = post.mu.detach().norm(2, 1).mean().item<double>();
  out.z_var = post.var.detach().mean().item<double>();
  return out;
}

IterationMetrics MlpsTrainer::iterate() {
  const MlpsConfig& m = cfg_.mlps;
  const double t0 = seconds();
  acc_return_ = acc_success_ = 0;
  acc_episodes_ = 0;
  const bool latent = m.latent_dim > 0;
  for (int i = 0; i < m.tasks_per_iteration; ++i) {
    std::uniform_int_distribution<int> u(0, m.train_tasks - 1);
    const int t = u(rng_);
    if (latent) {
      replay_.encoder(t).clear();  // fresh context for this task, as PEARL does
      collect(t, m.steps_prior, true, true);
      collect(t, m.steps_posterior, false, true);
      collect(t, m.steps_extra_posterior, false, false);
    } else {
      collect(t, m.steps_prior + m.steps_posterior + m.steps_extra_posterior, true, true);
    }
  }
  IterationMetrics im;
  im.collect_return = acc_episodes_ ? acc_return_ / acc_episodes_ : 0;
  im.collect_success = acc_episodes_ ? acc_success_ / acc_episodes_ : 0;
  int active = 0;
  for (int s = 0; s < m.train_steps; ++s) {
    StepOut o = trainStep();
    im.sac.q_loss += o.sac.q_loss;
    im.sac.v_loss += o.sac.v_loss;
    im.sac.policy_loss += o.sac.policy_loss;
    im.sac.log_pi += o.sac.log_pi;
    im.sac.q_mean += o.sac.q_mean;
    im.sac.encoder_loss += o.sac.encoder_loss;
    im.sac.bc_loss += o.sac.bc_loss;
    im.sac.bc_kept += o.sac.bc_kept;
    im.kl += o.kl;
    im.nce += o.nce;
    im.smooth += o.smooth;
    im.z_norm += o.z_norm;
    im.z_var += o.z_var;
    active += o.dtw_active ? 1 : 0;
    ++train_steps_;
  }
  if (m.train_steps > 0) {
    const double k = 1.0 / m.train_steps;
    for (double* v : {&im.sac.q_loss, &im.sac.v_loss, &im.sac.policy_loss, &im.sac.log_pi,
                      &im.sac.q_mean, &im.sac.encoder_loss, &im.sac.bc_loss, &im.sac.bc_kept,
                      &im.kl, &im.nce, &im.z_norm, &im.z_var})
      *v *= k;
    im.smooth = active ? im.smooth / active : 0.0;
  }
  im.dtw_active = active > 0;
  ++iteration_;
  refreshPolicy();
  im.iteration = iteration_;
  im.env_steps = env_steps_;
  im.train_steps = train_steps_;
  im.seconds = seconds() - t0;
  return im;
}

}  // namespace mlps_skills
