// HpsStreamTrainer (hps_trainer_node's core): recorded high-level transitions in, hps_train's
// update schedule, artifacts hps_node can load out; transitions of other dims are refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "mlps_hps/stream_trainer.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

class StreamTrainer : public ::testing::Test {
 protected:
  void SetUp() override {
    e = test::experiment();
    e.agent["hidden"] = std::vector<int>{16, 16};
    e.train.start_steps = 8;
    e.train.batch_size = 8;
    e.train.updates_per_step = 2;
    dir = (fs::temp_directory_path() / ("hps_stream_test_" + std::to_string(::getpid()))).string();
  }
  void TearDown() override { fs::remove_all(dir); }

  // Transitions as hps_node records them: an exploring agent on the in-process TPAMDP.
  std::vector<HighLevelTransition> record(int n) {
    auto tp = makeTpamdp(e);
    auto agent = makeAgent(e, agentContext(e, *tp));
    const auto task = experimentTask(e, tp->env().family());
    std::vector<HighLevelTransition> out;
    std::vector<double> s = tp->reset(task, 0);
    while (static_cast<int>(out.size()) < n) {
      if (tp->done()) s = tp->reset(task, out.size());
      Decision d = agent->act(s, true);
      HighLevelStep h = tp->step(d.k, d.z);
      HighLevelTransition t;
      t.state = s;
      t.k = d.k;
      t.stored = d.stored;
      t.reward = h.reward;
      t.next_state = h.state;
      t.terminal = h.done && !h.truncated;
      t.done = h.done;
      out.push_back(t);
      s = h.state;
    }
    return out;
  }

  Experiment e;
  std::string dir;
};

TEST_F(StreamTrainer, UpdatesFromStartStepsOnAndWritesLoadableArtifacts) {
  HpsStreamTrainer tr(e, dir, 10);
  const auto ts = record(25);
  int written = 0;
  for (const auto& t : ts) written += tr.add(t) ? 1 : 0;
  EXPECT_EQ(written, 2);  // after 10 and 20 transitions
  EXPECT_EQ(tr.transitions(), 25);
  EXPECT_EQ(tr.updates(), (25 - 8 + 1) * 2);  // from the 8th transition on, 2 per transition
  auto tp = makeTpamdp(e);
  auto loaded = loadArtifact(tr.artifactDir(), e.tpamdp.state, agentContext(e, *tp));
  tr.writeArtifact();  // the latest weights, then the loaded policy must act like the trainer's
  loaded = loadArtifact(tr.artifactDir(), e.tpamdp.state, agentContext(e, *tp));
  for (const auto& t : ts) {
    const Decision a = tr.agent().act(t.state, false), b = loaded->act(t.state, false);
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.z, b.z);
  }
}

TEST_F(StreamTrainer, RefusesTransitionsOfOtherDimsNamingThem) {
  HpsStreamTrainer tr(e, dir, 1000);
  HighLevelTransition t = record(1)[0];
  auto error = [&](HighLevelTransition bad) {
    try {
      tr.add(bad);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string();
  };
  HighLevelTransition s = t;
  s.state.push_back(0.0);
  EXPECT_NE(error(s).find("state dims 4 / 3"), std::string::npos) << error(s);
  HighLevelTransition k = t;
  k.k = 2;
  EXPECT_NE(error(k).find("k = 2 outside 0..1"), std::string::npos) << error(k);
  HighLevelTransition z = t;
  z.stored = {0.1, 0.2, 0.3};
  EXPECT_NE(error(z).find("z_stored has 3 entries"), std::string::npos) << error(z);
  EXPECT_EQ(tr.transitions(), 0);
  EXPECT_FALSE(tr.add(t));
  EXPECT_EQ(tr.transitions(), 1);
}

// hps_trainer_node checks every transition of a bag with mismatch() before it adds any (a bag
// from another agent, course or skill set is refused before any update).
TEST_F(StreamTrainer, MismatchNamesTheAgentThatRecordedATransitionAndAddsNothing) {
  HpsStreamTrainer tr(e, dir, 1000);
  const HighLevelTransition t = record(1)[0];
  EXPECT_EQ(tr.mismatch(t), "");
  EXPECT_EQ(tr.mismatch(t, e.algorithm), "");
  const std::string other = e.algorithm == "pdqn" ? "hyar" : "pdqn";
  EXPECT_EQ(tr.mismatch(t, other),
            "recorded by a " + other + " agent, the experiment trains " + e.algorithm);
  HighLevelTransition s = t;
  s.next_state.pop_back();
  EXPECT_NE(tr.mismatch(s).find("state dims 3 / 2, the experiment's high-level state has 3"),
            std::string::npos)
      << tr.mismatch(s);
  EXPECT_EQ(tr.transitions(), 0);
  EXPECT_EQ(tr.updates(), 0);
}

TEST(IdleCallPenalty, ChargesOnlyCallsThatGainNothingAndIsValidatedOnLoad) {
  TrainConfig t;
  EXPECT_EQ(storedReward(0.0, t), 0.0);  // default: the paper's reward
  t.idle_call_penalty = 2.0;
  EXPECT_EQ(storedReward(0.0, t), -2.0);   // passed no barrier (sparse course reward)
  EXPECT_EQ(storedReward(-1.0, t), -3.0);  // a dense reward that lost ground
  EXPECT_EQ(storedReward(5.0, t), 5.0);    // passed a barrier: unchanged
  EXPECT_EQ(storedReward(105.0, t), 105.0);
  const std::string skills = "skills: [{name: box, controller: box}], ";
  EXPECT_EQ(parseExperiment(YAML::Load("{" + skills + "train: {idle_call_penalty: 2.5}}"), "exp")
                .train.idle_call_penalty,
            2.5);
  try {
    parseExperiment(YAML::Load("{" + skills + "train: {idle_call_penalty: -1}}"), "exp");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("train.idle_call_penalty"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
}

TEST(HpsTrainerNodeConfig, NeedsAnExperimentAndRefusesUnknownKeys) {
  auto error = [](const std::string& yaml) {
    try {
      readHpsTrainerNodeConfig(mlps_sim::ConfigReader(YAML::Load(yaml), ""));
    } catch (const mlps_sim::ConfigError& ex) {
      return std::string(ex.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{out_dir: /tmp/x}").find("experiment"), std::string::npos);
  EXPECT_NE(error("{experiment: a.yaml, artifact_evry: 3}").find("artifact_evry"),
            std::string::npos);
  HpsTrainerNodeConfig c = readHpsTrainerNodeConfig(mlps_sim::ConfigReader(
      YAML::Load("{experiment: a.yaml, topics: [/a, /b], artifact_every: 7}"), ""));
  EXPECT_EQ(c.topics, (std::vector<std::string>{"/a", "/b"}));
  EXPECT_EQ(c.artifact_every, 7);
  EXPECT_TRUE(c.bags.empty());
  // Bags instead of topics; neither is refused naming topics.
  c = readHpsTrainerNodeConfig(mlps_sim::ConfigReader(
      YAML::Load("{experiment: a.yaml, topics: [], bags: [/x.bag], bag_topic: /t}"), ""));
  EXPECT_EQ(c.bags, (std::vector<std::string>{"/x.bag"}));
  EXPECT_EQ(c.bag_topic, "/t");
  EXPECT_NE(error("{experiment: a.yaml, topics: []}").find("at least one topic or one bag"),
            std::string::npos)
      << error("{experiment: a.yaml, topics: []}");
}

}  // namespace
}  // namespace mlps_hps
