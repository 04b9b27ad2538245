#include <gtest/gtest.h>

#include "mlps_sim/env.h"
#include "mlps_skills/runtime/scripted/primitive.h"
#include "mlps_skills/runtime/skill_library.h"

namespace mlps_skills {
namespace {

std::unique_ptr<mlps_sim::Env> goalEnv() {
  return mlps_sim::makeEnv("point", mlps_sim::ConfigReader::fromString("{}", "robot"), "goal",
                           mlps_sim::ConfigReader::fromString("{}", "family"));
}

// Runs one call of skill 0 to its end; returns the last step.
mlps_sim::StepResult runCall(mlps_sim::Env& env, Skill& skill, const std::vector<double>& z,
                             int* steps = nullptr) {
  skill.bind(env.layout());
  skill.begin(z);
  mlps_sim::StepResult r;
  std::vector<double> a;
  int t = 0;
  for (; t < skill.info().duration; ++t) {
    skill.act(env.observation(), a);
    r = env.step(a);
    if (r.done || skill.finished(env.observation(), r)) break;
  }
  if (steps) *steps = t + 1;
  return r;
}

TEST(SkillLibrary, BuildsTheOrderedListFromYaml) {
  auto lib = SkillLibrary::fromString(R"(
- {name: door, kind: scripted, controller: doorway, duration: 150}
- {name: push, controller: box}
- {name: go, kind: scripted, controller: waypoint, z_lower: [-2, -2], z_upper: [2, 2]}
)");
  ASSERT_EQ(lib.size(), 3);
  EXPECT_EQ(lib.names(), (std::vector<std::string>{"door", "push", "go"}));
  EXPECT_EQ(lib.index("go"), 2);
  EXPECT_EQ(lib.info(0).duration, 150);
  EXPECT_EQ(lib.info(0).kind, SkillKind::Parameterized);
  EXPECT_EQ(lib.info(1).kind, SkillKind::Discrete);
  EXPECT_EQ(lib.info(1).z_dim, 0);
  EXPECT_EQ(lib.info(2).z_upper, (std::vector<double>{2, 2}));
  EXPECT_EQ(lib.maxZDim(), 2);
  EXPECT_THROW(lib.at(3), std::out_of_range);
}

TEST(SkillLibrary, ErrorsNameTheEntryAndWhatIsAllowed) {
  auto error = [](const std::string& yaml) {
    try {
      SkillLibrary::fromString(yaml);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // An unregistered kind is reported with the valid kinds.
  std::string e = error("- {name: a, kind: mystery, artifact: x}");
  EXPECT_NE(e.find("skills[0].kind"), std::string::npos) << e;
  EXPECT_NE(e.find("scripted"), std::string::npos) << e;
  e = error("- {name: a, controller: doorway, speed: 3}");
  EXPECT_NE(e.find("speed"), std::string::npos) << e;
  e = error("- {name: a, controller: teleport}");
  EXPECT_NE(e.find("doorway"), std::string::npos) << e;
  e = error("- {name: a, controller: doorway}\n- {name: a, controller: box}");
  EXPECT_NE(e.find("already has a skill named 'a'"), std::string::npos) << e;
  e = error("- {name: a, controller: doorway, z_lower: [-1, -1]}");
  EXPECT_NE(e.find("z_lower"), std::string::npos) << e;
}

TEST(SkillLibrary, LearnedKindHookTakesOverThroughTheRegistry) {
  // What the learning core does for LearnedSkill: register a factory for kind `learned`.
  skillRegistry().add("test_kind", [](const mlps_sim::ConfigReader& r) {
    std::string name, kind;
    r.get("name", name);
    r.get("kind", kind);
    SkillInfo i;
    i.name = name;
    i.z_dim = 1;
    i.z_lower = {-3};
    i.z_upper = {3};
    r.rejectUnknownKeys();
    return std::make_unique<PrimitiveSkill>(i);
  });
  auto lib = SkillLibrary::fromString("- {name: l, kind: test_kind}");
  EXPECT_EQ(lib.info(0).z_upper, (std::vector<double>{3}));
}

TEST(ScriptedDoorway, PassesTheDoorAtTheMatchingZOnly) {
  auto lib = SkillLibrary::fromString("- {name: door, controller: doorway, duration: 200}");
  auto env = goalEnv();
  for (double door : {-8.0, 3.0, 7.5}) {
    env->reset({door}, 1);
    int steps = 0;
    auto r = runCall(*env, lib.at(0), {door / 10.0}, &steps);
    EXPECT_TRUE(r.success) << "door " << door << " " << r.reason;
    EXPECT_TRUE(r.subtask_done);
    EXPECT_LT(steps, 200);
    env->reset({door}, 1);
    r = runCall(*env, lib.at(0), {(door > 0 ? door - 4.0 : door + 4.0) / 10.0});
    EXPECT_FALSE(r.success) << "a door 4 m off must not be passable, door " << door;
  }
}

TEST(ScriptedWaypoint, GoesToTheOffsetAndReportsItsOwnEnd) {
  auto lib = SkillLibrary::fromString("- {name: go, controller: waypoint, duration: 100}");
  auto env = goalEnv();
  env->reset({0.0}, 1);
  int steps = 0;
  runCall(*env, lib.at(0), {0.5, 0.4}, &steps);
  EXPECT_LT(steps, 100);
  const auto& o = env->observation();
  EXPECT_NEAR(o[env->layout().entry("x").start], 5.0, 0.6);
  EXPECT_NEAR(o[env->layout().entry("y").start], -10.0 + 4.0, 0.6);
}

TEST(ScriptedSkill, ValidatesZ) {
  auto lib = SkillLibrary::fromString("- {name: door, controller: doorway}");
  EXPECT_THROW(lib.at(0).begin({0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(lib.at(0).begin({std::nan("")}), std::invalid_argument);
  SkillInfo i = lib.info(0);
  EXPECT_THROW(validateZ(i, {1.5}), std::invalid_argument);
  EXPECT_NO_THROW(validateZ(i, {0.5}));
}

}  // namespace
}  // namespace mlps_skills

namespace mlps_skills {
namespace {

std::unique_ptr<mlps_sim::Env> familyEnv(const std::string& family) {
  return mlps_sim::makeEnv("point", mlps_sim::ConfigReader::fromString("{}", "robot"), family,
                           mlps_sim::ConfigReader::fromString("{}", "family"));
}

mlps_sim::StepResult runToEnd(mlps_sim::Env& env, Skill& skill, const std::vector<double>& z) {
  skill.bind(env.layout());
  skill.begin(z);
  mlps_sim::StepResult r;
  std::vector<double> a;
  for (int t = 0; t < skill.info().duration && !r.done; ++t) {
    skill.act(env.observation(), a);
    r = env.step(a);
    if (skill.finished(env.observation(), r)) break;
  }
  return r;
}

TEST(ScriptedBridge, CounterSteersTheMatchingWind) {
  auto lib = SkillLibrary::fromString("- {name: bridge, controller: bridge, duration: 300}");
  auto env = familyEnv("bridge");
  for (double wind : {-3.0, 0.0, 2.5}) {
    env->reset({wind}, 1);
    auto r = runToEnd(*env, lib.at(0), {wind / 3.0});
    EXPECT_TRUE(r.success) << "wind " << wind << ": " << r.reason;
  }
  env->reset({3.0}, 1);
  EXPECT_FALSE(runToEnd(*env, lib.at(0), {-1.0}).success) << "the opposite estimate must fail";
}

TEST(ScriptedGather, VisitsTheCoinsAtTheGivenX) {
  auto lib = SkillLibrary::fromString("- {name: gather, controller: gather, duration: 400}");
  auto env = familyEnv("gather");
  env->reset({3.0, -2.0}, 1);
  auto r = runToEnd(*env, lib.at(0), {3.0 / 4.5, -2.0 / 4.5});
  EXPECT_TRUE(r.success) << r.reason;
  env->reset({3.0, -2.0}, 1);
  EXPECT_FALSE(runToEnd(*env, lib.at(0), {-3.0 / 4.5, 2.0 / 4.5}).success);
}

TEST(ScriptedBox, PushesTheBoxInAndCrosses) {
  auto lib = SkillLibrary::fromString("- {name: box, controller: box, duration: 500}");
  auto env = familyEnv("box");
  env->reset({}, 1);
  auto r = runToEnd(*env, lib.at(0), {});
  EXPECT_TRUE(r.success) << r.reason;
}

}  // namespace
}  // namespace mlps_skills
