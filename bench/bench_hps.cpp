// HPS throughput on one thread. Prints:
//   hps.updates_per_s            one HPS update (Q, pi_d + pi_c, V, EMA) at the paper's sizes:
//                                2 x 300 nets, batch 128, 4 skills with z dims (2, 2, 2, 0)
//   hps.baseline_critic_steps_per_s  one Adam step of a single 2 x 300 critic, batch 128 (the
//                                unit of work; same run): an HPS update is about 4-6 of these
//   hps.high_level_steps_per_s   TPAMDP decisions on the 2-door point course in-process with the
//                                scripted skills (config/hps/doors_2b/base.yaml), uniform
//                                random (k, z)
//   hps.low_level_steps_per_s    primitive steps inside those decisions, and
//   hps.baseline_env_steps_per_s the bare Env::step rate of the same env (same run)
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "mlps_hps/experiment.h"
#include "mlps_hps/hps_agent.h"
#include "mlps_sim/common/threads.h"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class F>
double rate(F&& f, double seconds) {
  f();  // warm-up
  int n = 0;
  const double t0 = now();
  double t = t0;
  while (t - t0 < seconds) {
    f();
    ++n;
    t = now();
  }
  return n / (t - t0);
}

mlps_hps::Batch batch(int n, int ds, int dz, int K) {
  mlps_hps::Batch b;
  b.s = torch::randn({n, ds});
  b.s2 = torch::randn({n, ds});
  b.k = torch::randint(K, {n}, torch::kLong);
  b.z = torch::rand({n, dz}) * 2 - 1;
  b.r = torch::randn({n, 1});
  b.terminal = torch::zeros({n, 1});
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  torch::manual_seed(0);
  const std::string config = argc > 1 ? argv[1] : "config/hps/doors_2b/base.yaml";

  // Updates at paper sizes.
  mlps_hps::AgentContext ctx;
  ctx.state_dim = 3;
  for (int k = 0; k < 4; ++k) {
    mlps_skills::SkillInfo i;
    i.name = "s" + std::to_string(k);
    i.z_dim = k < 3 ? 2 : 0;
    i.kind = i.z_dim ? mlps_skills::SkillKind::Parameterized : mlps_skills::SkillKind::Discrete;
    i.z_lower.assign(i.z_dim, -1.0);
    i.z_upper.assign(i.z_dim, 1.0);
    ctx.skills.push_back(i);
  }
  mlps_hps::HpsAgent agent(ctx, mlps_hps::HpsConfig{});
  mlps_hps::Batch b = batch(128, 3, 2, 4);
  const double ups = rate([&] { agent.update(b); }, 3.0);
  std::printf("BENCH hps.updates_per_s %.1f updates/s\n", ups);

  mlps_skills::Critic critic(3, 2, 4, std::vector<int>{300, 300});
  torch::optim::Adam opt(critic->parameters(), torch::optim::AdamOptions(3e-4));
  torch::Tensor onehot = torch::one_hot(b.k, 4).to(torch::kFloat);
  const double cps = rate(
      [&] {
        torch::Tensor l = (critic->forward(b.s, b.z, onehot) - b.r).pow(2).mean();
        opt.zero_grad();
        l.backward();
        opt.step();
      },
      2.0);
  std::printf("BENCH hps.baseline_critic_steps_per_s %.1f steps/s\n", cps);

  // TPAMDP decisions with scripted skills.
  mlps_hps::Experiment e;
  try {
    e = mlps_hps::loadExperiment(config);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bench_hps: %s (run from the workspace root or pass the config)\n",
                 ex.what());
    return 1;
  }
  auto tp = mlps_hps::makeTpamdp(e);
  auto task = mlps_hps::experimentTask(e, tp->env().family());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long low = 0, decisions = 0;
  std::uint64_t episode = 0;
  tp->reset(task, episode);
  const double t0 = now();
  while (now() - t0 < 3.0) {
    const int k = static_cast<int>(rng() % tp->numSkills());
    std::vector<double> z(tp->skills().info(k).z_dim);
    for (auto& x : z) x = u(rng);
    low += tp->step(k, z).low_steps;
    ++decisions;
    if (tp->done()) tp->reset(task, ++episode);
  }
  const double dt = now() - t0;
  std::printf("BENCH hps.high_level_steps_per_s %.1f decisions/s\n", decisions / dt);
  std::printf("BENCH hps.low_level_steps_per_s %.0f steps/s\n", low / dt);

  auto& env = tp->env();
  env.reset(task, 0);
  const std::vector<double> a{0.0, 1.0};
  const double eps = rate(
      [&] {
        if (env.done()) env.reset(task, 0);
        env.step(a);
      },
      2.0);
  std::printf("BENCH hps.baseline_env_steps_per_s %.0f steps/s\n", eps);
  return 0;
}
