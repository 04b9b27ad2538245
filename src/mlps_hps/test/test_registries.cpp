// Sweeps agentRegistry(): every registered PAMDP agent builds from its defaults, acts inside its
// skills' parameter spaces, learns from a batch, and its saved weights act the same when loaded.
// A new agent is covered by registering it (registries.cpp); nothing here names one.
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "mlps_hps/agent.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

AgentContext context() {
  torch::set_num_threads(1);
  AgentContext c;
  c.state_dim = 3;
  mlps_skills::SkillInfo d;
  d.name = "d";
  d.kind = mlps_skills::SkillKind::Discrete;
  d.z_dim = 0;
  c.skills = {test::continuousSkill("a", 1), test::continuousSkill("b", 2), d};
  c.seed = 7;
  return c;
}

std::unique_ptr<PamdpAgent> make(const std::string& algorithm) {
  return agentRegistry().create(
      algorithm, context(),
      mlps_sim::ConfigReader::fromString("{algorithm: " + algorithm + "}", "agent"));
}

Batch batch(int n, int state_dim, int z_dim, int skills) {
  at::Generator gen = at::detail::createCPUGenerator(3);
  Batch b;
  b.s = torch::rand({n, state_dim}, gen);
  b.k = torch::randint(skills, {n}, gen, torch::kLong);
  b.z = torch::rand({n, z_dim}, gen) * 2 - 1;
  b.r = torch::rand({n, 1}, gen);
  b.s2 = torch::rand({n, state_dim}, gen);
  b.terminal = torch::zeros({n, 1});
  return b;
}

void expectFinite(const Losses& losses, const std::string& who) {
  for (const auto& kv : losses) EXPECT_TRUE(std::isfinite(kv.second)) << who << " " << kv.first;
}

TEST(Registries, EveryAgentActsLearnsAndRoundTripsItsWeights) {
  const AgentContext ctx = context();
  const std::vector<double> state{0.5, -0.2, 1.0};
  ASSERT_FALSE(agentRegistry().names().empty());
  for (const std::string& name : agentRegistry().names()) {
    SCOPED_TRACE(name);
    auto agent = make(name);
    EXPECT_EQ(agent->algorithm(), name);
    for (bool explore : {true, false}) {
      Decision d = agent->act(state, explore);
      ASSERT_GE(d.k, 0);
      ASSERT_LT(d.k, static_cast<int>(ctx.skills.size()));
      ASSERT_EQ(static_cast<int>(d.z.size()), ctx.skills[d.k].z_dim);
      for (double z : d.z) EXPECT_TRUE(z >= -1.0 && z <= 1.0) << z;
      EXPECT_EQ(static_cast<int>(d.stored.size()), agent->storedZDim());
      agent->onEnvStep();
    }
    const std::vector<SkillValue> values = agent->skillValues(state);
    EXPECT_TRUE(values.empty() || values.size() == ctx.skills.size());

    const Batch b = batch(16, ctx.state_dim, agent->storedZDim(), ctx.skills.size());
    if (agent->pretrainSteps() > 0) expectFinite(agent->pretrain(b), name + " pretrain");
    expectFinite(agent->update(b), name + " update");

    std::stringstream weights;
    {
      torch::serialize::OutputArchive out;
      agent->saveWeights(out);
      out.save_to(weights);
    }
    auto loaded = make(name);
    torch::serialize::InputArchive in;
    in.load_from(weights);
    loaded->loadWeights(in);
    const Decision want = agent->act(state, false), got = loaded->act(state, false);
    EXPECT_EQ(got.k, want.k);
    EXPECT_EQ(got.z, want.z);

    torch::serialize::OutputArchive state_out;  // the full learner state saves too
    agent->saveState(state_out);
  }
}

}  // namespace
}  // namespace mlps_hps
