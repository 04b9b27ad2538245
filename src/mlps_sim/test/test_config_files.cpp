// Every robot and family YAML under config/ loads through the registries and runs. A file is
// named <registry name>[_<variant>].yaml (e.g. course_10b3c.yaml configures `course`) and holds
// the section that the entry's create() reads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mlps_sim/env.h"

namespace mlps_sim {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> yamlFiles(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(MLPS_CONFIG_DIR) / dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The registry entry a file configures: its stem, or the longest registered `<name>_` prefix.
std::string entryFor(const fs::path& file, const std::vector<std::string>& names) {
  const std::string stem = file.stem().string();
  std::string best;
  for (const auto& n : names) {
    if ((stem == n || stem.rfind(n + "_", 0) == 0) && n.size() > best.size()) best = n;
  }
  return best;
}

void resetAndStep(Env& env) {
  env.resetSampled(1);
  std::vector<double> a(env.actionDim(), 0.0);
  for (int t = 0; t < 10 && !env.done(); ++t) env.step(a);
  for (double v : env.observation()) ASSERT_TRUE(std::isfinite(v));
}

TEST(ConfigFiles, EveryRobotFileLoadsAndRuns) {
  const auto files = yamlFiles("robots");
  ASSERT_GE(files.size(), 2u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const std::string name = entryFor(f, robotRegistry().names());
    ASSERT_FALSE(name.empty()) << "no registered robot for this file name";
    auto cfg = ConfigReader::fromFile(f.string());
    std::unique_ptr<Env> env;
    ASSERT_NO_THROW(env = makeEnv(name, cfg, "goal", ConfigReader::fromString("{}")));
    resetAndStep(*env);
  }
}

TEST(ConfigFiles, EveryFamilyFileLoadsAndRuns) {
  const auto files = yamlFiles("families");
  ASSERT_GE(files.size(), 9u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const std::string name = entryFor(f, taskFamilyRegistry().names());
    ASSERT_FALSE(name.empty()) << "no registered family for this file name";
    for (const auto& robot : robotRegistry().names()) {
      SCOPED_TRACE(robot);
      std::unique_ptr<Env> env;
      ASSERT_NO_THROW(env = makeEnv(robot, ConfigReader::fromString("{}"), name,
                                    ConfigReader::fromFile(f.string())));
      resetAndStep(*env);
    }
  }
}

TEST(ConfigFiles, FilesMatchTheStructDefaults) {
  // The YAML files restate the defaults: loading one must give the same family as no config.
  for (const char* name : {"goal", "bridge", "gather", "gather_one_coin", "box"}) {
    SCOPED_TRACE(name);
    auto from_file = makeEnv(
        "point", ConfigReader::fromString("{}"), name,
        ConfigReader::fromFile(std::string(MLPS_CONFIG_DIR) + "/families/" + name + ".yaml"));
    auto defaults =
        makeEnv("point", ConfigReader::fromString("{}"), name, ConfigReader::fromString("{}"));
    from_file->resetSampled(3);
    defaults->resetSampled(3);
    EXPECT_EQ(from_file->horizon(), defaults->horizon());
    EXPECT_EQ(from_file->family().paramSpec().lower, defaults->family().paramSpec().lower);
    EXPECT_EQ(from_file->family().paramSpec().upper, defaults->family().paramSpec().upper);
    EXPECT_EQ(from_file->mjcf(), defaults->mjcf());
  }
}

}  // namespace
}  // namespace mlps_sim
