#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>

#include "mlps_hps/hps_agent.h"
#include "mlps_hps/hyar_agent.h"
#include "mlps_hps/pdqn_agent.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

AgentContext context() {
  torch::set_num_threads(1);
  AgentContext c;
  c.state_dim = 2;
  c.skills = {test::continuousSkill("a", 1), test::continuousSkill("b", 2)};
  c.seed = 3;
  return c;
}

HpsConfig small() {
  HpsConfig c;
  c.hidden = {64, 64};
  c.lr = 1e-3;
  return c;
}

TEST(HpsAgent, CriticTargetIsScaledRewardPlusDiscountedTargetValue) {
  HpsConfig cfg = small();
  cfg.reward_scale = 5.0;
  cfg.gamma = 0.9;
  HpsAgent agent(context(), cfg);
  {  // V_target(s) = 2 everywhere.
    torch::NoGradGuard ng;
    for (auto& p : agent.vTarget()->parameters()) p.zero_();
    agent.vTarget()->parameters().back().fill_(2.0);
  }
  Batch b;
  b.s = torch::randn({3, 2});
  b.s2 = torch::randn({3, 2});
  b.k = torch::tensor({0, 1, 1}, torch::kLong);
  b.z = torch::zeros({3, 2});
  b.r = torch::tensor({{1.0f}, {3.0f}, {0.0f}});
  b.terminal = torch::tensor({{0.0f}, {1.0f}, {0.0f}});
  torch::Tensor t = agent.criticTarget(b);
  EXPECT_NEAR(t[0].item<double>(), 5.0 * 1 + 0.9 * 2, 1e-5);
  EXPECT_NEAR(t[1].item<double>(), 5.0 * 3, 1e-5);  // terminal: no bootstrap
  EXPECT_NEAR(t[2].item<double>(), 0.9 * 2, 1e-5);
}

TEST(HpsAgent, ActorLossGradientReachesTheDiscretePolicyThroughTheOneHot) {
  HpsAgent agent(context(), small());
  for (auto& p : agent.piD()->parameters()) p.mutable_grad() = torch::Tensor();
  agent.actorLoss(torch::randn({16, 2})).backward();
  double g = 0;
  for (auto& p : agent.piD()->parameters())
    if (p.grad().defined()) g += p.grad().abs().sum().item<double>();
  EXPECT_GT(g, 0.0) << "straight-through gumbel-softmax must pass Q's gradient to pi_d";
}

TEST(HpsAgent, DiscreteEntropyGradientIsTheExactEntropysGradient) {
  // Q = 0 everywhere and alpha = 0: the actor loss is -discrete_entropy H(pi_d), and its gradient
  // on the logits must be the closed form beta pi_j (log pi_j - sum_k pi_k log pi_k) for every
  // gumbel draw (a one-sample log pi_d(k~) gave a draw-dependent, biased one; pi_d collapsed).
  for (const std::string mode : {"gumbel_softmax", "expected"}) {
    HpsConfig cfg = small();
    cfg.alpha = 0.0;
    cfg.discrete_entropy = 0.5;
    cfg.discrete_update = mode;
    HpsAgent agent(context(), cfg);
    torch::NoGradGuard ng_init;
    for (auto& p : agent.qNet()->parameters()) p.zero_();
    auto params = agent.piD()->parameters();
    params[params.size() - 2].zero_();  // logits = the last bias, whatever the state
    params.back().copy_(torch::tensor({1.5f, -0.5f}));
    torch::Tensor logits = params.back().detach().clone();
    torch::Tensor pi = torch::softmax(logits, -1), logpi = torch::log_softmax(logits, -1);
    torch::Tensor expected = 0.5 * pi * (logpi - (pi * logpi).sum());
    for (int draw = 0; draw < 3; ++draw) {
      torch::AutoGradMode grad_on(true);
      for (auto& p : agent.piD()->parameters()) p.mutable_grad() = torch::Tensor();
      agent.actorLoss(torch::randn({64, 2})).backward();
      torch::Tensor g = agent.piD()->parameters().back().grad();
      EXPECT_TRUE(torch::allclose(g, expected, 1e-5, 1e-6)) << mode << "\n"
                                                            << g << "\nexpected\n"
                                                            << expected;
    }
  }
}

TEST(HpsAgent, TwinCriticActorsFollowTheSmallerCritic) {
  // Both critics constant (5 and 1, in either order), alpha = 0, no pi_d entropy: the actor loss
  // is -Q of the smaller critic, i.e. -1 per term (the expected update sums pi_c's loss over the
  // K skills / K and pi_d's expectation: -2); a single critic would give -5 or -1 by position.
  for (const std::string mode : {"gumbel_softmax", "expected"}) {
    for (const bool first_is_larger : {true, false}) {
      HpsConfig cfg = small();
      cfg.alpha = 0.0;
      cfg.discrete_update = mode;
      cfg.twin_critic = true;
      HpsAgent agent(context(), cfg);
      ASSERT_TRUE(agent.q2Net());
      torch::NoGradGuard ng;
      const auto setConstant = [](mlps_skills::Critic& q, float value) {
        for (auto& p : q->parameters()) p.zero_();
        q->parameters().back().fill_(value);
      };
      setConstant(agent.qNet(), first_is_larger ? 5.0f : 1.0f);
      setConstant(agent.q2Net(), first_is_larger ? 1.0f : 5.0f);
      const double loss = agent.actorLoss(torch::randn({8, 2})).item<double>();
      EXPECT_NEAR(loss, mode == "expected" ? -2.0 : -1.0, 1e-5) << mode << " " << first_is_larger;
    }
  }
  try {
    readHpsConfig(mlps_sim::ConfigReader::fromString("{critic: two, twin_critic: true}", "agent"),
                  2);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.twin_critic"), std::string::npos) << e.what();
  }
}

// A one-state bandit over (k, z): skill b pays 1 - (z0 - 0.5)^2 - z1^2, skill a pays 0. The
// joint critic learns it and both actors follow: argmax k = b, z near (0.5, 0).
Batch banditBatch(at::Generator& gen, int n) {
  Batch b;
  b.s = torch::ones({n, 2});
  b.s2 = torch::ones({n, 2});
  b.k = torch::randint(2, {n}, gen, torch::kLong);
  b.z = torch::rand({n, 2}, gen) * 2 - 1;
  torch::Tensor pay = 1.0 - (b.z.select(1, 0) - 0.5).pow(2) - b.z.select(1, 1).pow(2);
  b.r = (pay * (b.k == 1).to(torch::kFloat)).unsqueeze(1);
  b.terminal = torch::ones({n, 1});
  return b;
}

TEST(HpsAgent, LearnsTheBestSkillAndParameterOfABandit) {
  for (const std::string critic : {"joint", "two", "joint/expected", "joint/twin"}) {
    HpsConfig cfg = small();
    cfg.critic = critic.substr(0, critic.find('/'));
    if (critic == "joint/expected") cfg.discrete_update = "expected";
    cfg.twin_critic = critic == "joint/twin";
    cfg.alpha = 0.05;
    HpsAgent agent(context(), cfg);
    at::Generator gen = at::detail::createCPUGenerator(11);
    for (int i = 0; i < 800; ++i) agent.update(banditBatch(gen, 128));
    Decision d = agent.act({1.0, 1.0}, false);
    EXPECT_EQ(d.k, 1) << critic;
    ASSERT_EQ(d.z.size(), 2u);
    EXPECT_NEAR(d.z[0], 0.5, 0.2) << critic;
    EXPECT_NEAR(d.z[1], 0.0, 0.2) << critic;
    EXPECT_NEAR(d.q, 5.0, 1.0) << critic;  // reward scale 5 x pay 1
  }
}

TEST(HpsAgent, EpsilonGreedyDecaysLinearly) {
  HpsConfig cfg = small();
  cfg.exploration = "epsilon_greedy";
  cfg.epsilon_start = 1.0;
  cfg.epsilon_end = 0.1;
  cfg.epsilon_decay_steps = 100;
  HpsAgent agent(context(), cfg);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);
  for (int i = 0; i < 50; ++i) agent.onEnvStep();
  EXPECT_NEAR(agent.epsilon(), 0.55, 1e-12);
  for (int i = 0; i < 500; ++i) agent.onEnvStep();
  EXPECT_NEAR(agent.epsilon(), 0.1, 1e-12);
}

TEST(HpsAgent, EpsilonRandomZDrawsTheParameterOfARandomSkillUniformly) {
  HpsConfig cfg = small();
  cfg.exploration = "epsilon_greedy";
  cfg.epsilon_start = cfg.epsilon_end = 1.0;  // every k random
  for (bool random_z : {false, true}) {
    cfg.epsilon_random_z = random_z;
    HpsAgent agent(context(), cfg);
    {
      // pi_c puts every z at tanh(3) ~ 0.995 with almost no noise.
      torch::NoGradGuard ng;
      for (auto& p : agent.piC()->parameters()) p.zero_();
      agent.piC()->mean->bias.fill_(3.0);
      agent.piC()->log_std->bias.fill_(-5.0);
    }
    double lowest = 1.0, sum = 0.0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const Decision d = agent.act({0.0, 0.0}, true);
      ASSERT_EQ(static_cast<int>(d.z.size()), d.k == 0 ? 1 : 2);
      for (double z : d.z) {
        EXPECT_LE(std::abs(z), 1.0);
        lowest = std::min(lowest, z);
      }
      sum += d.z[0];
    }
    if (random_z) {
      EXPECT_LT(lowest, -0.9);
      EXPECT_NEAR(sum / n, 0.0, 0.15);  // uniform in [-1, 1]: mean 0, sd 0.58 / sqrt(400)
    } else {
      EXPECT_GT(lowest, 0.99);
    }
    // Evaluation ignores exploration.
    EXPECT_GT(agent.act({0.0, 0.0}, false).z[0], 0.99);
  }
}

TEST(HpsAgent, EpsilonRandomZNeedsEpsilonGreedyExploration) {
  const auto read = [](const std::string& yaml) {
    return readHpsConfig(mlps_sim::ConfigReader::fromString(yaml, "agent"), 2);
  };
  EXPECT_TRUE(read("{exploration: epsilon_greedy, epsilon_random_z: true}").epsilon_random_z);
  try {
    read("{epsilon_random_z: true}");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("agent.epsilon_random_z"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("epsilon_greedy"), std::string::npos) << e.what();
  }
}

// pi_d saturated on the k the critic rates lower (the 15b-4c failure: p 1e-41 on the better k).
// The reverse KL's gradient on the better k's logit is pi_d(k) times its advantage, so nothing;
// the forward KL's is pi_d - target, so the update raises that logit.
TEST(HpsAgent, ForwardKlMovesASaturatedDiscretePolicyTowardsTheCriticsChoice) {
  const torch::Tensor s = torch::randn({32, 2});
  for (const std::string loss : {"reverse_kl", "forward_kl"}) {
    HpsConfig cfg = small();
    cfg.discrete_update = "expected";
    cfg.discrete_entropy = 1.0;
    cfg.discrete_loss = loss;
    cfg.alpha = 0.0;  // soft Q = Q: the target is softmax((0, 10))
    HpsAgent agent(context(), cfg);
    torch::NoGradGuard ng_init;
    {  // Q(s, k, z) = 10 [k == 1]: one hidden unit carries y_1 (the critic's input is [s, z, y]).
      auto q = agent.qNet()->parameters();  // W0, b0, W1, b1, W2, b2
      for (auto& p : q) p.zero_();
      q[0][0][q[0].size(1) - 1] = 1.0;
      for (std::size_t l = 2; l + 2 < q.size(); l += 2) q[l][0][0] = 1.0;
      q[q.size() - 2][0][0] = 10.0;
    }
    auto params = agent.piD()->parameters();
    params[params.size() - 2].zero_();
    params.back().copy_(torch::tensor({60.0f, -60.0f}));  // pi_d(1) ~ e^-120
    for (int k = 0; k < 2; ++k) {
      const double expected_q = 10.0 * k;
      EXPECT_NEAR(agent.skillValues({0.3, -0.2})[k].q, expected_q, 1e-4) << loss << " k " << k;
    }
    torch::AutoGradMode grad_on(true);
    for (auto& p : agent.piD()->parameters()) p.mutable_grad() = torch::Tensor();
    agent.actorLoss(s).backward();
    const double g1 = agent.piD()->parameters().back().grad()[1].item<double>();
    if (loss == "reverse_kl") {
      EXPECT_LT(std::abs(g1), 1e-20) << "the reverse KL cannot leave a saturated pi_d";
    } else {
      // target softmax((0, 10)) ~ (0, 1): d loss / d logit_1 = pi_d(1) - target(1) ~ -1
      EXPECT_NEAR(g1, -1.0, 1e-3);
    }
  }
}

TEST(HpsAgent, SkillValuesArePiDAndTheCriticOfTheDeterministicChoice) {
  HpsConfig cfg = small();
  cfg.exploration = "epsilon_greedy";
  HpsAgent agent(context(), cfg);
  at::Generator gen = at::detail::createCPUGenerator(5);
  for (int i = 0; i < 50; ++i) agent.update(banditBatch(gen, 64));  // some non-uniform pi_d
  for (const std::vector<double>& s : {std::vector<double>{1.0, 1.0}, {-0.5, 2.0}}) {
    const std::vector<SkillValue> v = agent.skillValues(s);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_NEAR(v[0].prob + v[1].prob, 1.0, 1e-6);
    const Decision d = agent.act(s, false);
    EXPECT_EQ(d.k, v[1].prob > v[0].prob ? 1 : 0);  // the deterministic k is pi_d's argmax
    EXPECT_NEAR(v[d.k].q, d.q, 1e-4);               // and its Q is the one act reports
  }
}

TEST(HpsAgent, ForwardKlNeedsTheExpectedUpdateAndATemperature) {
  const auto read = [](const std::string& yaml) {
    return readHpsConfig(mlps_sim::ConfigReader::fromString(yaml, "agent"), 2);
  };
  EXPECT_EQ(read("{discrete_update: expected, discrete_entropy: 1, discrete_loss: forward_kl}")
                .discrete_loss,
            "forward_kl");
  EXPECT_EQ(read("{}").discrete_loss, "reverse_kl");
  for (const std::string bad :
       {"{discrete_entropy: 1, discrete_loss: forward_kl}",
        "{discrete_update: expected, discrete_loss: forward_kl}", "{discrete_loss: kl}"}) {
    try {
      read(bad);
      ADD_FAILURE() << "expected a ConfigError for " << bad;
    } catch (const mlps_sim::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("agent.discrete_loss"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("reverse_kl"), std::string::npos) << e.what();
    }
  }
}

TEST(PdqnAgent, LearnsTheBestSkillAndParameterOfABandit) {
  PdqnConfig cfg;
  cfg.hidden = {64, 64};
  cfg.lr_actor = 1e-3;
  cfg.lr_critic = 1e-3;
  PdqnAgent agent(context(), cfg);
  EXPECT_EQ(agent.storedZDim(), 3);  // all parameters of all skills
  at::Generator gen = at::detail::createCPUGenerator(5);
  for (int i = 0; i < 1500; ++i) {
    Batch b = banditBatch(gen, 128);
    // P-DQN stores x = [z_a, z_b]; skill b's parameters are the last two.
    torch::Tensor x = torch::cat({torch::rand({128, 1}, gen) * 2 - 1, b.z}, 1);
    b.z = x;
    agent.update(b);
  }
  Decision d = agent.act({1.0, 1.0}, false);
  EXPECT_EQ(d.k, 1);
  ASSERT_EQ(d.z.size(), 2u);
  EXPECT_NEAR(d.z[0], 0.5, 0.2);
  EXPECT_NEAR(d.z[1], 0.0, 0.2);
}

TEST(PdqnAgent, SkillValuesAreTheCriticAtTheActorsParametersAndActTakesTheirArgmax) {
  PdqnConfig cfg;
  cfg.hidden = {64, 64};
  PdqnAgent agent(context(), cfg);
  at::Generator gen = at::detail::createCPUGenerator(5);
  for (int i = 0; i < 50; ++i) {
    Batch b = banditBatch(gen, 64);
    b.z = torch::cat({torch::rand({64, 1}, gen) * 2 - 1, b.z}, 1);
    agent.update(b);
  }
  for (const std::vector<double>& s : {std::vector<double>{1.0, 1.0}, {-0.5, 2.0}}) {
    const std::vector<SkillValue> v = agent.skillValues(s);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_TRUE(std::isnan(v[0].prob) && std::isnan(v[1].prob)) << "P-DQN has no pi_d";
    const Decision d = agent.act(s, false);
    EXPECT_EQ(d.k, v[1].q > v[0].q ? 1 : 0);
    EXPECT_NEAR(v[d.k].q, d.q, 1e-4);
  }
}

TEST(HyarAgent, VaeReconstructsParametersAndThePolicyFindsTheBanditOptimum) {
  HyarConfig cfg;
  cfg.hidden = {64, 64};
  cfg.vae_hidden = {64, 64};
  cfg.lr_actor = 1e-3;
  cfg.lr_critic = 1e-3;
  cfg.vae_pretrain_steps = 1000;
  HyarAgent agent(context(), cfg);
  at::Generator gen = at::detail::createCPUGenerator(9);
  double recon = 0;
  for (int i = 0; i < agent.pretrainSteps(); ++i)
    recon = agent.pretrain(banditBatch(gen, 128))["loss_recon"];
  EXPECT_LT(recon, 0.05) << "the conditional VAE must reconstruct x_k from (s, k, latent)";
  for (int i = 0; i < 1000; ++i) agent.update(banditBatch(gen, 128));
  Decision d = agent.act({1.0, 1.0}, false);
  EXPECT_EQ(d.k, 1);
  ASSERT_EQ(d.z.size(), 2u);
  EXPECT_NEAR(d.z[0], 0.5, 0.3);
  EXPECT_NEAR(d.z[1], 0.0, 0.3);
}

}  // namespace
}  // namespace mlps_hps
