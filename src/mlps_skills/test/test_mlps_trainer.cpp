// MLPS trainer: config validation, resume equivalence (N straight vs N/2 + checkpoint + fresh
// trainer + N/2 gives identical weights), and a short learning run on the point-robot goal family.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/mlps_trainer.h"
#include "mlps_skills/learning/replay_memory.h"
#include "mlps_skills/learning/rollout.h"
#include "mlps_skills/learning/stream_trainer.h"
#include "repo_root.h"

namespace mlps_skills {
namespace {

namespace fs = std::filesystem;

// A tiny run: seconds per configuration. `extra` is a YAML map of mlps overrides.
std::string tinyConfig(const std::string& extra) {
  YAML::Node mlps = YAML::Load(
      "{train_tasks: 4, meta_batch: 3, embedding_batch: 16, encoder_hidden: [16, 16],"
      " hidden: [16, 16], batch_size: 16, iterations: 4, initial_steps: 60,"
      " tasks_per_iteration: 2, steps_prior: 30, steps_extra_posterior: 30, train_steps: 5,"
      " replay_capacity: 2000, seq_length: 16, seq_channels: 8, seq_layers: 2, seed: 7}");
  YAML::Node over = YAML::Load(extra.empty() ? "{}" : extra);
  for (const auto& kv : over) mlps[kv.first.as<std::string>()] = kv.second;
  YAML::Node top;
  top["robot"] = "point";
  top["family"] = "goal";
  top["family_config"]["horizon"] = 60;
  top["mlps"] = mlps;
  return YAML::Dump(top);
}

WeightFile allWeights(MlpsTrainer& t) {
  WeightFile w = t.exportWeights();
  for (auto& [name, mod] : t.sac().modules()) exportModule(*mod, "sac." + name + ".", w);
  return w;
}

void expectResumeIdentical(const std::string& extra) {
  torch::set_num_threads(1);
  SkillTrainConfig cfg = readSkillTrainConfigString(tinyConfig(extra));
  MlpsTrainer straight(cfg);
  straight.initialize();
  while (!straight.finished()) straight.iterate();

  const fs::path dir = fs::temp_directory_path() / ("mlps_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    MlpsTrainer first(cfg);
    first.initialize();
    first.iterate();
    first.iterate();
    first.saveCheckpoint((dir / "checkpoint").string(), 2);
  }  // the first half's process state is gone
  MlpsTrainer resumed(cfg);
  EXPECT_EQ(resumed.loadCheckpoint((dir / "checkpoint").string()), 2);
  EXPECT_EQ(resumed.iteration(), 2);
  while (!resumed.finished()) resumed.iterate();
  fs::remove_all(dir);

  EXPECT_EQ(resumed.envSteps(), straight.envSteps());
  EXPECT_EQ(resumed.trainSteps(), straight.trainSteps());
  WeightFile a = allWeights(straight), b = allWeights(resumed);
  ASSERT_EQ(a.names(), b.names());
  for (const auto& name : a.names())
    EXPECT_EQ(a.get(name).data, b.get(name).data) << "tensor " << name << " differs after resume";
}

TEST(MlpsTrainer, ResumeFromCheckpointGivesIdenticalWeights) { expectResumeIdentical(""); }

TEST(MlpsTrainer, ResumeIdenticalWithSequentialEncoderAndSmoothness) {
  expectResumeIdentical("{encoder: sequential, beta: 1}");
}

TEST(MlpsTrainer, ResumeIdenticalWithMeanPoolEncoder) { expectResumeIdentical("{encoder: mean}"); }

TEST(MlpsTrainer, ResumeIdenticalForDiscreteSkill) {
  expectResumeIdentical("{latent_dim: 0, train_tasks: 1, meta_batch: 1, tasks_per_iteration: 1}");
}

TEST(MlpsTrainer, ResumeIdenticalOnTwoThreads) { expectResumeIdentical("{threads: 2}"); }

TEST(MlpsTrainer, ResumeIdenticalOnTwoThreadsForDiscreteSkill) {
  expectResumeIdentical(
      "{threads: 2, latent_dim: 0, train_tasks: 1, meta_batch: 1, tasks_per_iteration: 1}");
}

// A one-core run may go on with threads: 2 (the key changes how an update is computed, not what
// it computes), and does the same training: its weights stay within rounding of the one-core
// run's (SacTwoThreads.* bounds one step's difference).
TEST(MlpsTrainer, OneThreadCheckpointResumesOnTwoThreads) {
  torch::set_num_threads(1);
  const SkillTrainConfig one = readSkillTrainConfigString(tinyConfig(""));
  const fs::path dir = fs::temp_directory_path() / ("mlps_threads_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  MlpsTrainer straight(one);
  straight.initialize();
  straight.iterate();
  straight.saveCheckpoint((dir / "checkpoint").string(), 1);
  straight.iterate();
  MlpsTrainer two(readSkillTrainConfigString(tinyConfig("{threads: 2}")));
  EXPECT_EQ(two.loadCheckpoint((dir / "checkpoint").string()), 1);
  two.iterate();
  fs::remove_all(dir);
  EXPECT_EQ(two.trainSteps(), straight.trainSteps());
  WeightFile a = allWeights(straight), b = allWeights(two);
  ASSERT_EQ(a.names(), b.names());
  double max_diff = 0;
  bool all_equal = true;
  for (const auto& name : a.names()) {
    const auto &x = a.get(name).data, &y = b.get(name).data;
    ASSERT_EQ(x.size(), y.size()) << name;
    for (size_t i = 0; i < x.size(); ++i) {
      max_diff = std::max(max_diff, std::abs(double(x[i]) - y[i]));
      all_equal = all_equal && x[i] == y[i];
    }
  }
  EXPECT_LE(max_diff, 1e-3) << "5 Adam steps at lr 3e-4 move a weight by at most 1.5e-3";
  EXPECT_FALSE(all_equal) << "the resumed trainer did not compute on two threads";
}

TEST(MlpsTrainer, CheckpointWithOtherSettingsIsRefused) {
  SkillTrainConfig cfg = readSkillTrainConfigString(tinyConfig(""));
  const fs::path dir = fs::temp_directory_path() / ("mlps_refuse_" + std::to_string(::getpid()));
  MlpsTrainer t(cfg);
  t.initialize();
  t.saveCheckpoint((dir / "checkpoint").string());
  MlpsTrainer other(readSkillTrainConfigString(tinyConfig("{alpha: 3}")));
  try {
    other.loadCheckpoint((dir / "checkpoint").string());
    ADD_FAILURE() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("different mlps settings"), std::string::npos) << what;
    // the checkpoint's alpha is the default in effect (10), not "(unset)"
    EXPECT_NE(what.find("alpha: 10 -> 3"), std::string::npos) << "must name the key: " << what;
  }
  // The same settings in another key order (a reformatted config file) resume.
  YAML::Node top = YAML::Load(tinyConfig(""));
  YAML::Node reordered;
  std::vector<std::string> keys;
  for (const auto& kv : top["mlps"]) keys.push_back(kv.first.as<std::string>());
  for (auto k = keys.rbegin(); k != keys.rend(); ++k) reordered[*k] = top["mlps"][*k];
  top["mlps"] = reordered;
  MlpsTrainer same(readSkillTrainConfigString(YAML::Dump(top)));
  EXPECT_EQ(same.loadCheckpoint((dir / "checkpoint").string()), 0);
  // Spelling out defaults the checkpoint's config left out (alpha 10, meta_test as in effect) is
  // the same training, so it resumes too.
  MlpsTrainer spelled_out(readSkillTrainConfigString(tinyConfig("{alpha: 10.0, beta: 1}")));
  EXPECT_EQ(spelled_out.loadCheckpoint((dir / "checkpoint").string()), 0);
  fs::remove_all(dir);
}

// The point robot's height and vertical speed barely move while it rests on the floor during the
// initial collection (std ~1e-4 and ~4e-3); scaling them by that std fed the actor and critics
// values hundreds to thousands of stds out of range whenever a contact nudged them later.
TEST(MlpsTrainer, ObservationScalingNeverAmplifiesADim) {
  torch::set_num_threads(1);
  MlpsTrainer t(readSkillTrainConfigString(tinyConfig("")));
  t.initialize();
  for (const torch::Tensor& sd : {t.sac().actor->obs_std, t.sac().q1->obs_std}) {
    ASSERT_EQ(sd.numel(), t.obsDim());
    for (int k = 0; k < t.obsDim(); ++k) EXPECT_GE(sd[k].item<float>(), 1.0f) << "obs dim " << k;
  }
  // The context features too: a reward spread of ~0.1 in the initial data made the later door and
  // goal bonuses hundreds of stds large at the encoder's input.
  const WeightFile w = t.exportWeights();
  const WeightTensor& cs = w.get("encoder.in_std");
  ASSERT_EQ(cs.numel(), t.contextDim());
  for (int k = 0; k < t.contextDim(); ++k) EXPECT_GE(cs.data[k], 1.0f) << "context dim " << k;
}

// obs_std_floor lowers the floor for scenes measured in centimetres (the coffee table top), where
// the floor of 1 left every position nearly unscaled: the stds then follow the data down to it.
TEST(MlpsTrainer, ObservationStdFloorIsConfigurable) {
  torch::set_num_threads(1);
  MlpsTrainer t(readSkillTrainConfigString(tinyConfig("{obs_std_floor: 0.01}")));
  t.initialize();
  const torch::Tensor sd = t.sac().actor->obs_std;
  int below_one = 0;
  for (int k = 0; k < t.obsDim(); ++k) {
    EXPECT_GE(sd[k].item<float>(), 0.01f - 1e-7f) << "obs dim " << k;
    below_one += sd[k].item<float>() < 1.0f ? 1 : 0;
  }
  EXPECT_GT(below_one, 0) << "no std followed the data below the default floor of 1";
}

// context_step_scale: own: the reward and displacement columns keep their own (sub-metre) std,
// so per-step progress reaches the encoder at unit scale; the state columns keep the floor, and
// the encoder clamps every normalised column to +-context_clip.
TEST(MlpsTrainer, OwnStepScaleKeepsTheRewardAndDisplacementSpreadAndClamps) {
  torch::set_num_threads(1);
  MlpsTrainer t(readSkillTrainConfigString(
      tinyConfig("{context_obs_delta: true, context_step_scale: own, context_clip: 4}")));
  t.initialize();
  const WeightFile w = t.exportWeights();
  const WeightTensor& cs = w.get("encoder.in_std");
  const std::vector<int> step = t.contextSpec().stepColumns();
  ASSERT_EQ(step.size(), 3u);  // reward, dx, dy
  for (int k = 0; k < t.contextDim(); ++k) {
    const bool is_step = std::find(step.begin(), step.end(), k) != step.end();
    if (is_step)
      EXPECT_LT(cs.data[k], 0.5f) << "step column " << k << " was floored";
    else
      EXPECT_GE(cs.data[k], 1.0f) << "state/action column " << k;
  }
  // A door bonus (10) lands at the clamp, not at 100+ stds: same posterior as a reward of 1e3.
  torch::NoGradGuard ng;
  torch::Tensor ctx = torch::zeros({1, 1, t.contextDim()});
  ctx[0][0][step[0]] = 10.0f;
  const Posterior a = t.encoder()->encode(ctx);
  ctx[0][0][step[0]] = 1000.0f;
  const Posterior b = t.encoder()->encode(ctx);
  EXPECT_TRUE(torch::allclose(a.mu, b.mu));
  EXPECT_TRUE(torch::allclose(a.var, b.var));
}

TEST(MlpsTrainer, OwnStepScaleWithoutAClampIsRefusedNamingTheKey) {
  try {
    readSkillTrainConfigString(tinyConfig("{context_step_scale: own}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("context_clip"), std::string::npos) << e.what();
  }
}

// The replay is allocated up front (capacity x tasks x transition size): a replay_capacity whose
// replay cannot fit is refused at construction, before allocating, naming replay_capacity, the
// bytes needed and the bytes available (it used to die in bad_alloc, or take the machine's memory).
std::string constructionError(const std::string& extra) {
  try {
    MlpsTrainer t(readSkillTrainConfigString(tinyConfig(extra)));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(MlpsTrainer, ReplayThatDoesNotFitInMemoryIsRefusedBeforeAllocating) {
  // 4 tasks x 100000 transitions of the goal family: tens of MB, against 1 MB available.
  detail::availableMemoryHook() = [] { return std::uint64_t{1} << 20; };
  const std::string e = constructionError("{replay_capacity: 100000}");
  detail::availableMemoryHook() = nullptr;
  EXPECT_NE(e.find("'mlps.replay_capacity': value '100000'"), std::string::npos) << e;
  EXPECT_NE(e.find("but only 1048576 bytes of memory are available"), std::string::npos) << e;
  // The bytes needed, as the rings add up: 4 x (100000 + encoder) x one transition.
  const std::size_t at = e.find(" needs ");
  ASSERT_NE(at, std::string::npos) << e;
  const unsigned long long needed = std::stoull(e.substr(at + 7));
  EXPECT_GT(needed, 4ull * 100000 * replayTransitionBytes(1, 2)) << e;
  EXPECT_NE(e.find(std::to_string(needed) + " bytes of replay (4 train_tasks x (100000 + "),
            std::string::npos)
      << e;
  // The same capacity with the memory it needs builds.
  detail::availableMemoryHook() = [needed] { return needed; };
  EXPECT_EQ(constructionError("{replay_capacity: 100000}"), "");
  detail::availableMemoryHook() = nullptr;
}

TEST(MlpsTrainer, ReplayCapacityAtItsMaximumIsRefusedWithTheRealAvailableMemory) {
  // 16 tasks x 10^8 transitions of >= 60 bytes: about 100 GB.
  const std::uint64_t needed = 16ull * 100000000ull * replayTransitionBytes(1, 2);
  const std::uint64_t available = availableMemoryBytes();
  ASSERT_GT(available, 0u) << "no MemAvailable in /proc/meminfo";
  if (available >= needed) GTEST_SKIP() << "this machine has " << available << " bytes available";
  const std::string extra = "{replay_capacity: 100000000, train_tasks: 16}";
  const std::string e = constructionError(extra);
  EXPECT_NE(e.find("'mlps.replay_capacity': value '100000000' needs "), std::string::npos) << e;
  EXPECT_NE(e.find("bytes of memory are available"), std::string::npos) << e;
  // The stream trainer (trainer_node) builds the same replay: refused the same way.
  try {
    StreamTrainer st(readSkillTrainConfigString(tinyConfig(extra)), StreamTrainerConfig{});
    ADD_FAILURE() << "the stream trainer allocated a replay of " << needed << " bytes";
  } catch (const std::exception& err) {
    EXPECT_NE(std::string(err.what()).find("replay_capacity"), std::string::npos) << err.what();
  }
}

// trainer_node refuses a bag from another robot, family or skill by this check, before any
// update: the error names both sides, and nothing of the refused transition is stored.
TEST(StreamTrainer, RefusesTransitionsOfAnotherEnvNamingTheMismatch) {
  StreamTrainer st(readSkillTrainConfigString(tinyConfig("")), StreamTrainerConfig{});
  const int obs = st.trainer().envLayout().size(), act = st.trainer().actDim();
  StreamTransition t;
  t.robot = "point";
  t.family = "goal";
  t.obs.assign(obs, 0.0);
  t.next_obs.assign(obs, 0.0);
  t.action.assign(act, 0.0);
  std::string error;
  ASSERT_TRUE(st.add(t, error)) << error;
  auto refused = [&](StreamTransition bad) {
    std::string e;
    EXPECT_FALSE(st.add(bad, e));
    EXPECT_EQ(st.added(), 1);
    return e;
  };
  StreamTransition ant = t;
  ant.robot = "ant";
  EXPECT_NE(refused(ant).find("recorded on ant x goal, the skill 'goal' trains on point x goal"),
            std::string::npos)
      << refused(ant);
  StreamTransition bridge = t;
  bridge.family = "bridge";
  EXPECT_NE(refused(bridge).find("point x bridge"), std::string::npos) << refused(bridge);
  StreamTransition wide = t;
  wide.robot.clear();  // not recorded by sim_node: only the dims are checked
  wide.obs.assign(obs + 3, 0.0);
  wide.next_obs.assign(obs + 3, 0.0);
  const std::string dims = "obs " + std::to_string(obs + 3);
  EXPECT_NE(refused(wide).find(dims), std::string::npos) << refused(wide);
  EXPECT_NE(refused(wide).find("has obs " + std::to_string(obs) + " and action"), std::string::npos)
      << refused(wide);
  StreamTransition task = t;
  task.task = 4;  // train_tasks: 4
  EXPECT_NE(refused(task).find("task id 4 is outside [0, 4)"), std::string::npos) << refused(task);
}

// A transition of the dims the stream trainer's env expects (values irrelevant to the test).
StreamTransition blankTransition(const StreamTrainer& st) {
  StreamTransition t;
  t.obs.assign(st.trainer().envLayout().size(), 0.1);
  t.next_obs.assign(st.trainer().envLayout().size(), 0.2);
  t.action.assign(st.trainer().actDim(), 0.0);
  return t;
}

// trainer_node with paced collectors: after the first round, a round waits for
// new_transitions_per_round fresh transitions, so updates per collected step stay mlps_train's
// instead of following how fast the collectors run.
TEST(StreamTrainer, ARoundWaitsForNewTransitionsOnceTrainingStarted) {
  torch::set_num_threads(1);
  StreamTrainerConfig s;
  s.updates_per_round = 2;
  s.min_transitions_per_task = 20;
  s.new_transitions_per_round = 30;
  StreamTrainer st(readSkillTrainConfigString(tinyConfig("")), s);
  StreamTransition t = blankTransition(st);
  std::string error;
  auto addSteps = [&](int n) {
    for (int i = 0; i < n; ++i) {
      t.task = i % 4;
      ASSERT_TRUE(st.add(t, error)) << error;
    }
  };
  addSteps(80);  // 20 per task: the first round needs no new data beyond that
  ASSERT_TRUE(st.ready()) << st.readiness();
  st.round();
  EXPECT_FALSE(st.ready());
  EXPECT_EQ(st.readiness(), "0/30 new transitions since round 1");
  addSteps(29);
  EXPECT_FALSE(st.ready()) << st.readiness();
  addSteps(1);
  EXPECT_TRUE(st.ready()) << st.readiness();
  st.round();
  EXPECT_FALSE(st.ready());
  EXPECT_EQ(st.rounds(), 2);
  s.new_transitions_per_round = 0;  // the default: rounds back to back on the data there is
  StreamTrainer unpaced(readSkillTrainConfigString(tinyConfig("")), s);
  for (int i = 0; i < 80; ++i) {
    t.task = i % 4;
    ASSERT_TRUE(unpaced.add(t, error)) << error;
  }
  unpaced.round();
  EXPECT_TRUE(unpaced.ready()) << unpaced.readiness();
}

// trainer_node's buffers follow mlps_train's collection when the collector says the phase: each
// visit starts a fresh context, and extra-posterior transitions (z from the posterior) stay out
// of it, so the encoder trains on contexts like the ones it is given at meta-test.
TEST(StreamTrainer, ExtraPosteriorStaysOutOfTheContextAndAVisitStartsAFreshOne) {
  StreamTrainerConfig sc;
  sc.min_transitions_per_task = 20;
  sc.updates_per_round = 2;
  StreamTrainer st(readSkillTrainConfigString(tinyConfig("")), sc);
  StreamTransition t = blankTransition(st);
  std::string error;
  auto add = [&](int task, std::optional<CollectionPhase> phase, std::int64_t visit, int n) {
    t.task = task;
    t.phase = phase;
    t.visit = visit;
    for (int i = 0; i < n; ++i) ASSERT_TRUE(st.add(t, error)) << error;
  };
  add(0, CollectionPhase::Prior, 1, 5);
  add(0, CollectionPhase::ExtraPosterior, 1, 3);
  EXPECT_EQ(st.replay().encoder(0).size(), 5);
  EXPECT_EQ(st.replay().rl(0).size(), 8);
  add(0, CollectionPhase::Posterior, 1, 1);  // the posterior phase joins the context
  EXPECT_EQ(st.replay().encoder(0).size(), 6);
  add(0, CollectionPhase::Prior, 7, 2);  // the next visit of task 0
  EXPECT_EQ(st.replay().encoder(0).size(), 2);
  EXPECT_EQ(st.replay().rl(0).size(), 11);
  // A whole 60-step prior episode (the collector never cuts one) stays whole, though
  // steps_prior is 30: the context the encoder is given at meta-test is a whole episode too.
  add(0, CollectionPhase::Prior, 8, 60);
  EXPECT_EQ(st.replay().encoder(0).size(), 60);
  add(1, std::nullopt, 0, 4);  // no phase said (not a collector): both buffers, as before
  EXPECT_EQ(st.replay().encoder(1).size(), 4);
  EXPECT_EQ(st.replay().rl(1).size(), 4);
  // A task whose prior phase went unheard has no context: no round until it has some.
  add(2, CollectionPhase::ExtraPosterior, 12, 60);
  add(3, CollectionPhase::ExtraPosterior, 13, 60);
  EXPECT_FALSE(st.ready());
  EXPECT_NE(st.readiness().find("task 2: no context"), std::string::npos) << st.readiness();
  // And a round trains on them: every task with a visit of prior then extra-posterior episodes.
  for (int task = 1; task < 4; ++task) {
    add(task, CollectionPhase::Prior, 20 + task, 60);
    add(task, CollectionPhase::ExtraPosterior, 20 + task, 60);
  }
  ASSERT_TRUE(st.ready()) << st.readiness();
  torch::set_num_threads(1);
  st.round();
  EXPECT_EQ(st.rounds(), 1);
}

// task_sampling: stratified puts one training door in each of the train_tasks equal stretches of
// the door range (uniform draws of 8 doors with this seed leave some stretches empty); resume
// keeps them (expectResumeIdentical compares the whole run).
TEST(MlpsTrainer, StratifiedTaskSamplingCoversTheDoorRangeEvenly) {
  torch::set_num_threads(1);
  auto strataHit = [](const MlpsTrainer& t) {
    std::vector<int> hits(8, 0);
    for (const auto& task : t.trainTasks())
      ++hits[std::min(7, static_cast<int>((task[0] + 10.0) / 2.5))];
    return hits;
  };
  const std::string sizes = "train_tasks: 8, initial_steps: 0, iterations: 0";
  MlpsTrainer uniform(readSkillTrainConfigString(tinyConfig("{" + sizes + "}")));
  uniform.initialize();
  EXPECT_NE(strataHit(uniform), std::vector<int>(8, 1)) << "the seed no longer shows the gap";
  MlpsTrainer stratified(
      readSkillTrainConfigString(tinyConfig("{" + sizes + ", task_sampling: stratified}")));
  stratified.initialize();
  EXPECT_EQ(strataHit(stratified), std::vector<int>(8, 1));
  try {
    readSkillTrainConfigString(tinyConfig("{task_sampling: sobol}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("task_sampling"), std::string::npos) << e.what();
  }
}

TEST(MlpsTrainer, ResumeIdenticalWithStratifiedTasks) {
  expectResumeIdentical("{task_sampling: stratified}");
}

// mlps_train --set: overrides land after the profile, nested keys work, and the section is
// validated again (the experiments of docs/mlps_training.md are the shipped config plus --set).
TEST(MlpsConfigOverrides, ApplyAfterTheProfileAndAreValidated) {
  SkillTrainConfig cfg = readSkillTrainConfigString(tinyConfig(""));
  applyMlpsOverrides(
      cfg, {"train_tasks=6", "meta_test.tasks=3", "context_step_scale=own", "context_clip=5"});
  EXPECT_EQ(cfg.mlps.train_tasks, 6);
  EXPECT_EQ(cfg.mlps.meta_test.tasks, 3);
  EXPECT_EQ(cfg.mlps.context_step_scale, "own");
  EXPECT_EQ(cfg.mlps_node["train_tasks"].as<int>(), 6);  // recorded for the artifact
  EXPECT_EQ(cfg.mlps.meta_batch, 3);                     // the rest untouched
  auto expectError = [&](const std::string& o, const std::string& needle) {
    SkillTrainConfig c = readSkillTrainConfigString(tinyConfig(""));
    try {
      applyMlpsOverrides(c, {o});
      ADD_FAILURE() << "expected a ConfigError for " << o;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("no_such_key=1", "no_such_key");
  expectError("train_tasks", "key=value");
  expectError("train_tasks=0", "train_tasks");
  expectError("meta_batch=99", "meta_batch");  // more than train_tasks
}

// A skill trained on one family runs in courses, whose course-wide entries (y_course, barriers)
// take values the family never shows: with policy_dims the actor, critics and replay see only
// the listed entries, and the artifact says so, so LearnedSkill feeds the same inputs.
TEST(MlpsTrainer, PolicyDimsRestrictWhatTheActorAndTheArtifactRead) {
  torch::set_num_threads(1);
  MlpsTrainer t(readSkillTrainConfigString(tinyConfig("{policy_dims: [x, y, proprio, coins]}")));
  const int proprio = t.envLayout().entry("proprio").size;
  EXPECT_EQ(t.obsDim(), 3 + proprio);
  EXPECT_LT(t.obsDim(), t.envLayout().size());
  EXPECT_EQ(t.policyIndices(), t.envLayout().indices({"x", "y", "proprio", "coins"}));
  EXPECT_EQ(t.contextSpec().enc_idx, t.layout().indices({"x", "y"}));
  t.initialize();
  t.iterate();
  EXPECT_EQ(t.sac().actor->obs_std.numel(), t.obsDim());
  SkillMeta meta;
  t.describeInputs(meta);
  EXPECT_EQ(meta.layout(), t.envLayout());
  EXPECT_EQ(meta.policy_inputs, (std::vector<std::string>{"x", "y", "proprio", "coins"}));
  EXPECT_EQ(meta.policyLayout(), t.layout());
  EXPECT_EQ(meta.encoder_inputs, (std::vector<std::string>{"x", "y"}));
}

// action_scale: the replay keeps the policy's tanh actions (what SAC's losses are about) while
// the env receives the scaled ones, and the exported weights carry the scale to every runtime.
TEST(MlpsTrainer, ActionScaleReachesTheEnvAndTheArtifactButNotTheReplay) {
  torch::set_num_threads(1);
  MlpsTrainer t(readSkillTrainConfigString(tinyConfig("{action_scale: 0.25}")));
  t.initialize();
  t.iterate();
  const WeightFile w = t.exportWeights();
  ASSERT_TRUE(w.has("actor.action_scale"));
  EXPECT_FLOAT_EQ(w.get("actor.action_scale").data[0], 0.25f);
  EXPECT_FLOAT_EQ(EigenTanhGaussianPolicy(w).actionScale(), 0.25f);
  EXPECT_FALSE(MlpsTrainer(readSkillTrainConfigString(tinyConfig("")))
                   .exportWeights()
                   .has("actor.action_scale"));

  // The same policy with and without the scale, from the same state and noise: the same stored
  // action, a quarter of the first step's displacement.
  WeightFile unscaled = w;
  unscaled.erase("actor.action_scale");
  EigenTanhGaussianPolicy scaled_policy(w), full_policy(unscaled);
  auto env =
      mlps_sim::makeEnv("point", mlps_sim::ConfigReader(YAML::Load("{reset_noise: 0.0}"), "robot"),
                        "goal", mlps_sim::ConfigReader(YAML::Load("{horizon: 5}"), "family"));
  mlps_sim::Rng task_rng(3);
  const mlps_sim::TaskParams task = env->family().sample(task_rng);
  std::mt19937_64 rng_a(5), rng_b(5);
  const Episode a = rollout(*env, task, 1, scaled_policy, {0.0f, 0.0f}, false, rng_a, 5, {});
  const Episode b = rollout(*env, task, 1, full_policy, {0.0f, 0.0f}, false, rng_b, 5, {});
  ASSERT_GE(a.steps, 1);
  EXPECT_EQ(a.action[0], b.action[0]);
  EXPECT_EQ(a.action[1], b.action[1]);
  const double da = std::hypot(a.next_obs[0] - a.obs[0], a.next_obs[1] - a.obs[1]);
  const double db = std::hypot(b.next_obs[0] - b.obs[0], b.next_obs[1] - b.obs[1]);
  ASSERT_GT(db, 1e-6);
  EXPECT_NEAR(da / db, 0.25, 0.05);
}

TEST(MlpsConfig, PolicyDimsMustHoldTheEncoderAndDtwDims) {
  try {
    readSkillTrainConfigString(tinyConfig("{policy_dims: [y, proprio]}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("encoder_dims"), std::string::npos) << what;
    EXPECT_NE(what.find("x"), std::string::npos) << what;
    EXPECT_NE(what.find("[y, proprio]"), std::string::npos) << what;
  }
  EXPECT_THROW(
      readSkillTrainConfigString(tinyConfig("{policy_dims: [x, y], dtw_dims: [x, proprio]}")),
      mlps_sim::ConfigError);
  // An unknown entry is named when the trainer meets the env's layout.
  EXPECT_THROW(MlpsTrainer(readSkillTrainConfigString(tinyConfig("{policy_dims: [x, y, lidar]}"))),
               std::invalid_argument);
}

TEST(MlpsConfig, UnknownKeysAndBadValuesAreNamed) {
  try {
    readSkillTrainConfigString(tinyConfig("{alpah: 3}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mlps.alpah"), std::string::npos) << e.what();
  }
  try {
    readSkillTrainConfigString(tinyConfig("{encoder: lstm}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("product, sequential, mean"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(readSkillTrainConfigString(tinyConfig("{meta_batch: 9}")), mlps_sim::ConfigError);
  EXPECT_THROW(readSkillTrainConfigString(tinyConfig(""), "fast"), mlps_sim::ConfigError);
  EXPECT_EQ(readSkillTrainConfigString(tinyConfig("")).mlps.sac.threads, 1);  // the default
  EXPECT_EQ(readSkillTrainConfigString(tinyConfig("{threads: 2}")).mlps.sac.threads, 2);
  try {
    readSkillTrainConfigString(tinyConfig("{threads: 4}"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mlps.threads"), std::string::npos) << e.what();
  }
}

TEST(MlpsConfig, ProfileOverridesOnlyItsKeys) {
  SkillTrainConfig c = readSkillTrainConfigString(
      "robot: point\nfamily: goal\nmlps: {alpha: 10, train_tasks: 8, meta_batch: 4}\n"
      "profiles: {fast: {alpha: 2, meta_test: {tasks: 3}}}\n",
      "fast");
  EXPECT_DOUBLE_EQ(c.mlps.alpha, 2.0);
  EXPECT_EQ(c.mlps.train_tasks, 8);
  EXPECT_EQ(c.mlps.meta_test.tasks, 3);
  EXPECT_EQ(c.mlps.meta_test.context_episodes, 2);
}

TEST(MlpsConfig, EveryShippedSkillConfigLoadsAndBuildsItsTrainerUnderEachProfile) {
  // A typo or an observation entry the family lacks in config/skills/*.yaml is an error here,
  // not minutes into a training run. The full-size sections are only parsed (their replay
  // buffers are large); each profile also builds its trainer (env, layout, nets).
  torch::set_num_threads(1);
  const fs::path dir = test::kRepoRoot / "config" / "skills";
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    ++files;
    const SkillTrainConfig full = readSkillTrainConfig(e.path().string());
    EXPECT_FALSE(full.name.empty());
    const YAML::Node profiles = YAML::LoadFile(e.path().string())["profiles"];
    for (const auto& kv : profiles) {
      const std::string profile = kv.first.as<std::string>();
      SCOPED_TRACE(profile);
      SkillTrainConfig cfg = readSkillTrainConfig(e.path().string(), profile);
      EXPECT_EQ(cfg.name, full.name);
      // Built with a small replay: the profile's own is allocated up front (the Ant pilot's
      // 100 tasks x 20k transitions took most of this test's time and 0.9 GB).
      cfg.mlps.replay_capacity = std::min(cfg.mlps.replay_capacity, 2000);
      MlpsTrainer t(cfg);
      EXPECT_GT(t.layout().size(), 0);
    }
  }
  EXPECT_GE(files, 8);
}

// An episode counts as solved when success held at some step, as MetaWorld counts it and as a
// skill call ends (a button pressed at step 2 and released by the end is solved); the success at
// the last step is kept beside it. Families that end at success give the same for both.
TEST(EpisodeSuccess, ReachedAtAnyStepAndAtTheEndAreBothKept) {
  auto step = [](bool success, bool done, const std::string& reason = "") {
    mlps_sim::StepResult r;
    r.reward = 1.0;
    r.success = success;
    r.done = done;
    r.reason = reason;
    return r;
  };
  Episode pressed_then_released;
  for (bool s : {false, true, true, false}) recordStep(pressed_then_released, step(s, false));
  recordStep(pressed_then_released, step(false, true, "timeout"));
  EXPECT_TRUE(pressed_then_released.success);
  EXPECT_FALSE(pressed_then_released.success_at_end);
  EXPECT_EQ(pressed_then_released.steps, 5);
  EXPECT_DOUBLE_EQ(pressed_then_released.ret, 5.0);
  EXPECT_EQ(pressed_then_released.reason, "timeout");

  Episode ended_at_success;
  recordStep(ended_at_success, step(false, false));
  recordStep(ended_at_success, step(true, true, "success"));
  EXPECT_TRUE(ended_at_success.success);
  EXPECT_TRUE(ended_at_success.success_at_end);

  Episode never;
  recordStep(never, step(false, true, "fell"));
  EXPECT_FALSE(never.success || never.success_at_end);
  EXPECT_EQ(never.reason, "fell");
}

}  // namespace
}  // namespace mlps_skills
