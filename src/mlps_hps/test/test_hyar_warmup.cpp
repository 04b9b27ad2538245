// HyAR's random warm-up (agent.random_warmup_steps, the paper's warm-up stage): the first N
// exploring actions are uniform over k and over skill k's parameters, stored as the policy's
// are; afterwards, and always with the default 0, the policy acts. And the decay of its
// exploration noise (exploration_noise_start, exploration_decay_steps; the authors' code).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "mlps_hps/hyar_agent.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

AgentContext warmupContext() {
  torch::set_num_threads(1);
  AgentContext c;
  c.state_dim = 2;
  mlps_skills::SkillInfo d;
  d.name = "d";
  d.kind = mlps_skills::SkillKind::Discrete;
  d.z_dim = 0;
  c.skills = {test::continuousSkill("a", 1), test::continuousSkill("b", 2), d};
  c.seed = 5;
  return c;
}

// No exploration noise: without the warm-up every exploring action at a state is the policy's.
HyarConfig quiet(int warmup) {
  HyarConfig c;
  c.hidden = {32, 32};
  c.vae_hidden = {32, 32};
  c.exploration_noise = 0.0;
  c.random_warmup_steps = warmup;
  return c;
}

const std::vector<double> kState{0.3, -0.2};

void expectThePolicy(HyarAgent& agent, int n) {
  const Decision greedy = agent.act(kState, false);
  for (int i = 0; i < n; ++i) {
    const Decision d = agent.act(kState, true);
    agent.onEnvStep();
    ASSERT_EQ(d.k, greedy.k) << "exploring action " << i;
    ASSERT_EQ(d.z, greedy.z) << "exploring action " << i;
  }
}

TEST(HyarWarmup, FirstActionsAreUniformOverKAndZThenThePolicyActs) {
  const int n = 6000;
  HyarAgent agent(warmupContext(), quiet(n));
  std::array<int, 3> count{};
  std::array<int, 4> bins{};  // z of the continuous skills, 4 equal bins over [-1, 1]
  int zs = 0;
  for (int i = 0; i < n; ++i) {
    const Decision d = agent.act(kState, true);
    agent.onEnvStep();
    ASSERT_GE(d.k, 0);
    ASSERT_LT(d.k, 3);
    ++count[d.k];
    const int dk = d.k == 0 ? 1 : d.k == 1 ? 2 : 0;
    ASSERT_EQ(static_cast<int>(d.z.size()), dk);
    ASSERT_EQ(d.stored.size(), 2u);  // HyAR's replay: the shared head, skill k's entries first
    for (int j = 0; j < 2; ++j) EXPECT_EQ(d.stored[j], j < dk ? d.z[j] : 0.0);
    for (double z : d.z) {
      ASSERT_TRUE(z >= -1.0 && z <= 1.0) << z;
      ++bins[std::min(3, static_cast<int>((z + 1.0) * 2.0))];
      ++zs;
    }
    EXPECT_TRUE(std::isfinite(d.q)) << "the critic's value of the encoded random action";
  }
  // Binomial sd of a share: sqrt(p (1 - p) / n) = 0.006 for k (p 1/3), 0.005 for a z bin.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(count[k] / double(n), 1.0 / 3, 0.03) << "k " << k;
  for (int b = 0; b < 4; ++b) EXPECT_NEAR(bins[b] / double(zs), 0.25, 0.025) << "z bin " << b;
  expectThePolicy(agent, 200);  // the warm-up is over
}

TEST(HyarWarmup, OffByDefaultAndInEvaluation) {
  EXPECT_EQ(HyarConfig{}.random_warmup_steps, 0);
  auto fromYaml = [](const std::string& extra) {
    return HyarAgent::create(
        warmupContext(),
        mlps_sim::ConfigReader::fromString("{algorithm: hyar, exploration_noise: 0.0, hidden: "
                                           "[32, 32]" +
                                               extra + "}",
                                           "agent"));
  };
  auto agent = fromYaml("");
  expectThePolicy(static_cast<HyarAgent&>(*agent), 200);
  HyarAgent warm(warmupContext(), quiet(1000));
  const Decision greedy = warm.act(kState, false);
  for (int i = 0; i < 50; ++i) {  // evaluation never draws the warm-up's random actions
    const Decision d = warm.act(kState, false);
    EXPECT_EQ(d.k, greedy.k);
    EXPECT_EQ(d.z, greedy.z);
  }
  try {
    fromYaml(", random_warmup_steps: -5");
    FAIL() << "a negative warm-up must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("random_warmup_steps"), std::string::npos) << e.what();
  }
}

TEST(HyarWarmup, AResumedCheckpointContinuesTheWarmupWhereItStopped) {
  HyarAgent agent(warmupContext(), quiet(30));
  for (int i = 0; i < 20; ++i) {
    agent.act(kState, true);
    agent.onEnvStep();
  }
  std::stringstream state;
  {
    torch::serialize::OutputArchive out;
    agent.saveState(out);
    out.save_to(state);
  }
  HyarAgent resumed(warmupContext(), quiet(30));
  torch::serialize::InputArchive in;
  in.load_from(state);
  resumed.loadState(in);
  for (int i = 0; i < 10; ++i) {  // the last 10 random actions, drawn as the original would
    const Decision a = agent.act(kState, true), b = resumed.act(kState, true);
    agent.onEnvStep();
    resumed.onEnvStep();
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.z, b.z);
  }
  expectThePolicy(resumed, 20);
}

TEST(HyarWarmup, ExplorationNoiseDecaysFromItsStartAfterTheWarmup) {
  HyarConfig cfg = quiet(100);
  cfg.exploration_noise_start = 1.0;  // down to exploration_noise 0 over 400 policy actions
  cfg.exploration_decay_steps = 400;
  HyarAgent agent(warmupContext(), cfg);
  for (int i = 0; i < 100; ++i) {
    agent.act(kState, true);
    agent.onEnvStep();
  }
  const Decision greedy = agent.act(kState, false);
  int off_policy = 0;
  for (int i = 0; i < 100; ++i) {  // noise 1.0 -> 0.75: the latent action moves far
    const Decision d = agent.act(kState, true);
    agent.onEnvStep();
    off_policy += d.k != greedy.k || d.z != greedy.z;
  }
  EXPECT_GT(off_policy, 90) << "a noise near 1 must move nearly every exploring action";
  for (int i = 0; i < 300; ++i) {
    agent.act(kState, true);
    agent.onEnvStep();
  }
  expectThePolicy(agent, 50);  // decayed to exploration_noise 0
}

}  // namespace
}  // namespace mlps_hps
