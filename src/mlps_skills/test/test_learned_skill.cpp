// LearnedSkill: artifact loading through the skill registry, exact actions of a known policy,
// binding against an env layout, artifact directories in order, and hot reload between goals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/synthetic_artifact.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/skill_library.h"

namespace fs = std::filesystem;

namespace mlps_skills {
namespace {

std::unique_ptr<mlps_sim::Env> pointGoal() {
  YAML::Node empty(YAML::NodeType::Map);
  return mlps_sim::makeEnv("point", mlps_sim::ConfigReader(empty, "robot"), "goal",
                           mlps_sim::ConfigReader(YAML::Clone(empty), "family"));
}

struct TmpDir {
  fs::path path;
  TmpDir() {
    std::string t = (fs::temp_directory_path() / "learned_skill_XXXXXX").string();
    path = ::mkdtemp(&t[0]);
  }
  ~TmpDir() { fs::remove_all(path); }
};

SyntheticArtifactSpec spec(const mlps_sim::Env& env, double bias0) {
  SyntheticArtifactSpec s;
  s.name = "push";
  s.layout = env.layout();
  s.action_dim = env.actionDim();
  s.z_dim = 2;
  s.duration = 77;
  s.z_lower = {-0.5, -2.0};
  s.z_upper = {0.5, 2.0};
  s.action_bias = {bias0, 0.0};
  s.z_gain = 0.5;
  return s;
}

TEST(LearnedSkill, LoadsThroughTheRegistryAndActsAsTheArtifactSays) {
  auto env = pointGoal();
  env->resetSampled(3);
  TmpDir tmp;
  writeSyntheticArtifact((tmp.path / "push").string(), spec(*env, 0.3));
  setSkillBaseDir(tmp.path.string());
  SkillLibrary lib = SkillLibrary::fromString("[{name: mover, kind: learned, artifact: push}]");
  setSkillBaseDir("");
  ASSERT_EQ(lib.size(), 1);
  const SkillInfo& info = lib.info(0);
  EXPECT_EQ(info.name, "mover");
  EXPECT_EQ(info.z_dim, 2);
  EXPECT_EQ(info.duration, 77);
  EXPECT_EQ(info.z_lower, (std::vector<double>{-0.5, -2.0}));
  lib.bind(env->layout());
  std::vector<double> a;
  lib.at(0).begin({0.4, -1.0});
  lib.at(0).act(env->observation(), a);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], std::tanh(0.3 + 0.5 * 0.4), 1e-5);
  EXPECT_NEAR(a[1], std::tanh(0.5 * -1.0), 1e-5);
}

// A skill trained with action_scale (the box skill) sends the scaled action to the robot.
TEST(LearnedSkill, AppliesTheArtifactsActionScale) {
  auto env = pointGoal();
  env->resetSampled(3);
  TmpDir tmp;
  Artifact a = makeSyntheticArtifact(spec(*env, 0.3));
  setActionScale(a.weights, 0.5);
  saveArtifact((tmp.path / "push").string(), a.meta, a.weights);
  LearnedSkillConfig lc;
  lc.artifact = (tmp.path / "push").string();
  LearnedSkill skill(lc);
  skill.bind(env->layout());
  skill.begin({0.4, -1.0});
  std::vector<double> act;
  skill.act(env->observation(), act);
  ASSERT_EQ(act.size(), 2u);
  EXPECT_NEAR(act[0], 0.5 * std::tanh(0.3 + 0.5 * 0.4), 1e-5);
  EXPECT_NEAR(act[1], 0.5 * std::tanh(0.5 * -1.0), 1e-5);
}

// run_to_duration: the call goes on past its subtask's end (a push that lets go of the mug after
// it, docs/experiments/coffee_skills.md) and ends at its duration, a success if the subtask ended
// on the way; by default it ends with the subtask.
TEST(LearnedSkill, RunToDurationGoesOnPastTheSubtaskAndSucceedsAtTheEnd) {
  auto env = pointGoal();
  env->resetSampled(3);
  TmpDir tmp;
  writeSyntheticArtifact((tmp.path / "push").string(), spec(*env, 0.3));
  for (const bool to_duration : {false, true}) {
    SCOPED_TRACE(to_duration);
    setSkillBaseDir(tmp.path.string());
    SkillLibrary lib = SkillLibrary::fromString(
        std::string("[{name: push, kind: learned, artifact: push, run_to_duration: ") +
        (to_duration ? "true" : "false") + "}]");
    setSkillBaseDir("");
    Skill& skill = lib.at(0);
    // Served so (ListSkills), hps_node leaves the call running past its subtask's end too.
    EXPECT_EQ(skill.info().run_to_duration, to_duration);
    lib.bind(env->layout());
    skill.begin({0.0, 0.0});
    mlps_sim::StepResult done, running;
    done.subtask_done = true;
    std::vector<double> a;
    int ended_at = -1;
    for (int t = 1; t <= 77 && ended_at < 0; ++t) {
      skill.act(env->observation(), a);
      // The subtask ends at step 10; later steps report it no more, as the env does.
      if (skill.finished(env->observation(), t == 10 ? done : running)) ended_at = t;
    }
    EXPECT_EQ(ended_at, to_duration ? 77 : 10);
    // Without a subtask on the way, a call run to its duration does not succeed.
    skill.begin({0.0, 0.0});
    bool finished = false;
    for (int t = 1; t <= 77; ++t) {
      skill.act(env->observation(), a);
      finished = finished || skill.finished(env->observation(), running);
    }
    EXPECT_FALSE(finished);
  }
}

TEST(LearnedSkill, MissingArtifactAndUnknownKeysNameTheProblem) {
  try {
    SkillLibrary::fromString("[{name: a, kind: learned, artifact: /nonexistent/skill}]");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/skill"), std::string::npos) << e.what();
  }
  try {
    SkillLibrary::fromString("[{name: a, kind: learned, artifact: x, gain: 2}]");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("gain"), std::string::npos) << e.what();
  }
}

TEST(LearnedSkill, BindRejectsALayoutWithoutThePolicyInputs) {
  auto env = pointGoal();
  env->resetSampled(0);
  TmpDir tmp;
  writeSyntheticArtifact((tmp.path / "s").string(), spec(*env, 0.0));
  LearnedSkill skill({"", (tmp.path / "s").string(), 0, true, 0});
  mlps_sim::ObsLayout other;
  other.add("x", 1);
  other.add("q", 4);
  try {
    skill.bind(other);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'y'"), std::string::npos) << e.what();
  }
  std::vector<double> a;
  EXPECT_THROW(skill.act(env->observation(), a), std::logic_error);  // never bound
}

TEST(LearnedSkill, ArtifactDirectoriesDefineKInTheConfiguredOrder) {
  auto env = pointGoal();
  env->resetSampled(0);
  TmpDir tmp;
  for (const char* n : {"b_skill", "a_skill", "c_skill"}) {
    auto s = spec(*env, 0.0);
    s.name = n;
    writeSyntheticArtifact((tmp.path / n).string(), s);
  }
  fs::create_directory(tmp.path / "not_an_artifact");
  SkillLibrary sorted = loadArtifactLibrary(tmp.path.string());
  EXPECT_EQ(sorted.names(), (std::vector<std::string>{"a_skill", "b_skill", "c_skill"}));
  SkillLibrary ordered = loadArtifactLibrary(tmp.path.string(), {"c_skill", "a_skill"});
  EXPECT_EQ(ordered.names(), (std::vector<std::string>{"c_skill", "a_skill"}));
  EXPECT_EQ(ordered.index("a_skill"), 1);
  try {
    artifactDirs(tmp.path.string(), {"a_skill", "zzz"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zzz"), std::string::npos) << e.what();
  }
  EXPECT_THROW(artifactDirs((tmp.path / "not_an_artifact").string()), std::invalid_argument);
}

// skill_server serves one skill per name (skill.yaml's): two folders holding the same name are
// refused with every clash and both folders named, not served first-come (today: "already has
// a skill named"); skill_order picks one folder per name.
TEST(LearnedSkill, ArtifactDirectoryWithTwoFoldersOfOneNameIsRefusedNamingBoth) {
  auto env = pointGoal();
  env->resetSampled(0);
  TmpDir tmp;
  for (const auto& [folder, name] :
       std::vector<std::pair<std::string, std::string>>{{"box", "box"},
                                                        {"box_gentle", "box"},
                                                        {"goal", "goal"},
                                                        {"goal_600", "goal"},
                                                        {"bridge", "bridge"}}) {
    auto s = spec(*env, 0.0);
    s.name = name;
    writeSyntheticArtifact((tmp.path / folder).string(), s);
  }
  try {
    loadArtifactLibrary(tmp.path.string());
    FAIL() << "a directory with two artifacts of one name loaded";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'box' in folders box, box_gentle"), std::string::npos) << what;
    EXPECT_NE(what.find("'goal' in folders goal, goal_600"), std::string::npos) << what;
    EXPECT_NE(what.find("skill_order"), std::string::npos) << what;
    EXPECT_NE(what.find(tmp.path.string()), std::string::npos) << what;
  }
  SkillLibrary chosen = loadArtifactLibrary(tmp.path.string(), {"goal_600", "bridge", "box"});
  EXPECT_EQ(chosen.names(), (std::vector<std::string>{"goal", "bridge", "box"}));
  EXPECT_THROW(loadArtifactLibrary(tmp.path.string(), {"box", "box_gentle"}),
               std::invalid_argument);
}

// A broken artifact in a skill directory stops the load naming its folder and what is wrong,
// rather than the rest being served without a word about it.
TEST(LearnedSkill, ArtifactDirectoryWithABrokenArtifactFailsNamingTheFolder) {
  auto env = pointGoal();
  env->resetSampled(0);
  auto expectNamed = [](const std::string& dir, const std::string& folder, const std::string& why) {
    try {
      loadArtifactLibrary(dir);
      ADD_FAILURE() << "a directory with a broken '" << folder << "' loaded";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("folder '" + folder + "' is a broken artifact"), std::string::npos)
          << what;
      EXPECT_NE(what.find(why), std::string::npos) << what;
    }
  };
  {  // skill.yaml lost: only weights.bin left
    TmpDir tmp;
    writeSyntheticArtifact((tmp.path / "good").string(), spec(*env, 0.0));
    writeSyntheticArtifact((tmp.path / "lost").string(), spec(*env, 0.0));
    fs::remove(tmp.path / "lost" / "skill.yaml");
    fs::create_directory(tmp.path / "checkpoint");  // not an artifact: skipped
    expectNamed(tmp.path.string(), "lost", "no skill.yaml");
  }
  {  // weights.bin cut short
    TmpDir tmp;
    auto good = spec(*env, 0.0);
    good.name = "good";
    writeSyntheticArtifact((tmp.path / "good").string(), good);
    writeSyntheticArtifact((tmp.path / "cut").string(), spec(*env, 0.0));
    fs::resize_file(tmp.path / "cut" / "weights.bin", 10);
    expectNamed(tmp.path.string(), "cut", "weights.bin");
  }
}

TEST(LearnedSkill, HotReloadAppliesOnlyWhenTheServerSaysSo) {
  auto env = pointGoal();
  env->resetSampled(0);
  TmpDir tmp;
  const std::string dir = (tmp.path / "s").string();
  writeSyntheticArtifact(dir, spec(*env, 0.5));
  LearnedSkill skill({"", dir, 0, true, 0});
  skill.bind(env->layout());
  skill.begin({0.0, 0.0});
  std::vector<double> a;
  skill.act(env->observation(), a);
  EXPECT_NEAR(a[0], std::tanh(0.5), 1e-5);
  EXPECT_FALSE(skill.reloadIfChanged());  // unchanged files: nothing to do

  writeSyntheticArtifact(dir, spec(*env, -0.5));  // a trainer replaced it mid-goal
  EXPECT_TRUE(skill.reloadIfChanged());
  EXPECT_TRUE(skill.hasStaged());
  skill.act(env->observation(), a);  // the active goal keeps its weights
  EXPECT_NEAR(a[0], std::tanh(0.5), 1e-5);
  EXPECT_TRUE(skill.applyStaged());  // between goals
  EXPECT_EQ(skill.generation(), 2);
  skill.begin({0.0, 0.0});
  skill.act(env->observation(), a);  // binding kept across the swap
  EXPECT_NEAR(a[0], std::tanh(-0.5), 1e-5);
  EXPECT_FALSE(skill.applyStaged());

  auto bad = spec(*env, 0.0);
  bad.z_dim = 1;
  bad.z_lower = {-1};
  bad.z_upper = {1};
  writeSyntheticArtifact(dir, bad);  // no longer fits: refused, old weights stay
  EXPECT_THROW(skill.reloadIfChanged(), ArtifactError);
  EXPECT_FALSE(skill.reloadIfChanged());  // reported once per change
  EXPECT_FALSE(skill.hasStaged());
  skill.act(env->observation(), a);
  EXPECT_NEAR(a[0], std::tanh(-0.5), 1e-5);
}

}  // namespace
}  // namespace mlps_skills
