// Sweeps the registries of mlps_skills (registries.cpp): every skill kind and every scripted
// controller builds from its defaults, binds to its robot's task (the point robot's gather: x, y,
// proprio and coins; the gripper's make_coffee: hand and mug) and acts finitely through one call,
// twice. A new entry is
// covered by registering it; only a kind this sweep cannot build must be added below.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/synthetic_artifact.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "mlps_skills/runtime/scripted/scripted_skill.h"
#include "mlps_skills/runtime/skill_library.h"

namespace fs = std::filesystem;

namespace mlps_skills {
namespace {

std::unique_ptr<mlps_sim::Env> pointGather() {
  return mlps_sim::makeEnv("point", mlps_sim::ConfigReader::fromString("{}", "robot"), "gather",
                           mlps_sim::ConfigReader::fromString("{}", "family"));
}

// Two calls of `skill` from one reset: z at the middle of its bounds, at most 40 steps each.
void expectActsFinitely(mlps_sim::Env& env, Skill& skill) {
  env.resetSampled(5);
  skill.bind(env.layout());
  const SkillInfo& info = skill.info();
  std::vector<double> z(info.z_dim);
  for (int i = 0; i < info.z_dim; ++i) z[i] = 0.5 * (info.z_lower[i] + info.z_upper[i]);
  std::vector<double> a;
  for (int call = 0; call < 2; ++call) {
    skill.begin(z);
    for (int t = 0; t < std::min(info.duration, 40) && !env.done(); ++t) {
      skill.act(env.observation(), a);
      ASSERT_EQ(static_cast<int>(a.size()), env.actionDim()) << info.name;
      for (double x : a) ASSERT_TRUE(std::isfinite(x)) << info.name;
      const mlps_sim::StepResult r = env.step(a);
      if (skill.finished(env.observation(), r)) break;
    }
  }
}

TEST(Registries, EveryScriptedControllerBuildsFromItsDefaultsAndActs) {
  auto point = pointGather();
  auto gripper =
      mlps_sim::makeEnv("gripper", mlps_sim::ConfigReader::fromString("{}", "robot"), "make_coffee",
                        mlps_sim::ConfigReader::fromString("{}", "family"));
  ASSERT_FALSE(scriptedControllers().empty());
  for (const ScriptedController& c : scriptedControllers()) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(c.robot == "point" || c.robot == "gripper") << c.robot;
    auto& env = c.robot == "point" ? point : gripper;
    SkillLibrary lib =
        SkillLibrary::fromString("[{name: s, kind: scripted, controller: " + c.name + "}]");
    const SkillInfo& info = lib.info(0);
    EXPECT_EQ(info.z_dim, c.z_dim);
    EXPECT_EQ(info.duration, c.duration);
    EXPECT_EQ(info.kind, c.z_dim > 0 ? SkillKind::Parameterized : SkillKind::Discrete);
    expectActsFinitely(*env, lib.at(0));
  }
  EXPECT_EQ(scriptedControllerNames().size(), scriptedControllers().size());
}

TEST(Registries, EverySkillKindBuildsAndActs) {
  auto env = pointGather();
  env->resetSampled(5);
  std::string t = (fs::temp_directory_path() / "registries_XXXXXX").string();
  const fs::path tmp = ::mkdtemp(&t[0]);
  SyntheticArtifactSpec spec;
  spec.layout = env->layout();
  spec.action_dim = env->actionDim();
  writeSyntheticArtifact((tmp / "learned").string(), spec);
  // One entry per kind; a kind registered by another test of this binary is skipped.
  const std::map<std::string, std::string> entries = {
      {"scripted", "{name: s, kind: scripted, controller: doorway}"},
      {"learned", "{name: s, kind: learned, artifact: " + (tmp / "learned").string() + "}"},
  };
  for (const std::string& kind : skillRegistry().names()) {
    SCOPED_TRACE(kind);
    if (kind.rfind("test_", 0) == 0) continue;
    auto it = entries.find(kind);
    if (it == entries.end()) {
      ADD_FAILURE() << "skill kind '" << kind << "' has no entry in this sweep; add one";
      continue;
    }
    SkillLibrary lib = SkillLibrary::fromString("[" + it->second + "]");
    expectActsFinitely(*env, lib.at(0));
  }
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mlps_skills
