// Layered config files (`base:`) and command-line overrides (--set), mlps_sim/config_layers.h.
#include "mlps_sim/config_layers.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mlps_sim/config_reader.h"

namespace mlps_sim {
namespace {

namespace fs = std::filesystem;

class ConfigLayers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mlps_sim_config_layers_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string expectError(const std::string& file, const std::string& needle) {
    try {
      loadConfigFile(file);
      ADD_FAILURE() << "no error loading " << file;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

// An overlay that changes one key of a section its base names by file (a make-coffee layout:
// env.family_config: {seed: 3} over family_config: ../families/make_coffee.yaml) keeps the
// file's other keys; it used to replace the section with that one key, the rest defaulted.
TEST_F(ConfigLayers, AnOverlayOfASectionFileKeepsTheFilesOtherKeys) {
  write("sub/family.yaml", "horizon: 2500\nseed: 0\nreward: sparse\n");
  write("sub/base.yaml", "env: {robot: gripper, family_config: family.yaml}\n");
  const YAML::Node n =
      loadConfigFile(write("over.yaml", "base: sub/base.yaml\nenv: {family_config: {seed: 3}}\n"));
  EXPECT_EQ(n["env"]["robot"].as<std::string>(), "gripper");
  ASSERT_TRUE(n["env"]["family_config"].IsMap()) << YAML::Dump(n["env"]);
  EXPECT_EQ(n["env"]["family_config"]["seed"].as<int>(), 3);
  EXPECT_EQ(n["env"]["family_config"]["horizon"].as<int>(), 2500);
  EXPECT_EQ(n["env"]["family_config"]["reward"].as<std::string>(), "sparse");
  // A whole new file still replaces the section.
  write("other.yaml", "horizon: 10\n");
  const YAML::Node m = loadConfigFile(
      write("over2.yaml", "base: sub/base.yaml\nenv: {family_config: other.yaml}\n"));
  EXPECT_EQ(m["env"]["family_config"].as<std::string>(), "other.yaml");
}

TEST_F(ConfigLayers, TheOverlayMergesMapsReplacesListsAndRemovesNulls) {
  write("base.yaml",
        "seed: 0\nagent: {algorithm: hps, gamma: 0.99, hidden: [300, 300], drop: 1}\n"
        "train: {steps: 10}\n");
  const YAML::Node n = loadConfigFile(write(
      "over.yaml", "base: base.yaml\nagent: {gamma: 0.9, hidden: [64], drop: ~, twin: true}\n"));
  EXPECT_FALSE(n["base"]);
  EXPECT_EQ(n["seed"].as<int>(), 0);
  EXPECT_EQ(n["train"]["steps"].as<int>(), 10);
  EXPECT_EQ(n["agent"]["algorithm"].as<std::string>(), "hps");
  EXPECT_EQ(n["agent"]["gamma"].as<double>(), 0.9);
  EXPECT_EQ(n["agent"]["hidden"].as<std::vector<int>>(), std::vector<int>{64});
  EXPECT_FALSE(n["agent"]["drop"]);
  EXPECT_TRUE(n["agent"]["twin"].as<bool>());
  // The base's key order, new keys after it: a resolved file dumps as the file it replaced.
  std::vector<std::string> keys;
  for (const auto& kv : n["agent"]) keys.push_back(kv.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"algorithm", "gamma", "hidden", "twin"}));
}

TEST_F(ConfigLayers, ChainsResolveRecursivelyAndACycleIsAnError) {
  write("a.yaml", "x: 1\ny: 1\n");
  write("b.yaml", "base: a.yaml\ny: 2\n");
  const YAML::Node n = loadConfigFile(write("c.yaml", "base: b.yaml\nz: 3\n"));
  EXPECT_EQ(n["x"].as<int>(), 1);
  EXPECT_EQ(n["y"].as<int>(), 2);
  EXPECT_EQ(n["z"].as<int>(), 3);
  write("p.yaml", "base: q.yaml\n");
  write("q.yaml", "base: p.yaml\n");
  const std::string what = expectError((dir_ / "p.yaml").string(), "cycle");
  EXPECT_NE(what.find("q.yaml"), std::string::npos) << what;
  expectError(write("self.yaml", "base: self.yaml\n"), "cycle");
}

TEST_F(ConfigLayers, AMissingOrInvalidBaseNamesTheFile) {
  const std::string what = expectError(write("m.yaml", "base: nowhere.yaml\n"), "nowhere.yaml");
  EXPECT_NE(what.find("m.yaml"), std::string::npos) << what;
  expectError(write("l.yaml", "base: [a, b]\n"), "'base'");
  write("list.yaml", "- 1\n- 2\n");
  expectError(write("o.yaml", "base: list.yaml\n"), "must hold a map");
}

TEST_F(ConfigLayers, RelativePathsOfABaseElsewhereKeepPointingWhereTheyDid) {
  write("sub/base.yaml",
        "env: {family_config: ../families/x.yaml}\nskills:\n  - {name: a, artifact: ../art/a}\n"
        "  - {name: b, artifact: /abs/b}\nnote: ../not_a_path_key\n");
  YAML::Node n = loadConfigFile(write("top.yaml", "base: sub/base.yaml\n"));
  EXPECT_EQ(n["env"]["family_config"].as<std::string>(), (dir_ / "families" / "x.yaml").string());
  EXPECT_EQ(n["skills"][0]["artifact"].as<std::string>(), (dir_ / "art" / "a").string());
  EXPECT_EQ(n["skills"][1]["artifact"].as<std::string>(), "/abs/b");
  EXPECT_EQ(n["note"].as<std::string>(), "../not_a_path_key");
  // In the same folder they stay as written (a run records them as the file wrote them).
  n = loadConfigFile(write("sub/top.yaml", "base: base.yaml\n"));
  EXPECT_EQ(n["skills"][0]["artifact"].as<std::string>(), "../art/a");
}

TEST_F(ConfigLayers, ValidationStaysWithTheReaderAndNamesAnUnknownKey) {
  write("base.yaml", "known: 1\n");
  ConfigReader r = ConfigReader::fromFile(write("over.yaml", "base: base.yaml\nknwon: 2\n"));
  int known = 0;
  r.get("known", known, 0, 10);
  EXPECT_EQ(known, 1);
  try {
    r.rejectUnknownKeys();
    ADD_FAILURE() << "the misspelt key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("knwon"), std::string::npos) << e.what();
  }
}

TEST_F(ConfigLayers, AFamilyFileWithABaseIsItsBaseWithTheChange) {
  const fs::path families = fs::path(MLPS_CONFIG_DIR) / "families";
  YAML::Node dense = loadConfigFile((families / "course_10b3c_dense.yaml").string());
  YAML::Node sparse = loadConfigFile((families / "course_10b3c.yaml").string());
  EXPECT_EQ(dense["reward"].as<std::string>(), "dense");
  sparse["reward"] = "dense";
  EXPECT_EQ(YAML::Dump(dense), YAML::Dump(sparse));
}

TEST(ConfigOverrides, DottedKeysListEntriesByNameAndRemoval) {
  YAML::Node root = YAML::Load(
      "agent: {gamma: 0.99, drop: 1}\nskills:\n  - {name: goal, duration: 200}\n"
      "  - {name: box, duration: 300}\n");
  applyOverrides(root, {"agent.gamma=0.9", "train.steps=2000", "skills.box.duration=500",
                        "skills.0.duration=250", "agent.drop=~", "agent.hidden=[64, 64]"});
  EXPECT_EQ(root["agent"]["gamma"].as<double>(), 0.9);
  EXPECT_EQ(root["train"]["steps"].as<int>(), 2000);
  EXPECT_EQ(root["skills"][1]["duration"].as<int>(), 500);
  EXPECT_EQ(root["skills"][0]["duration"].as<int>(), 250);
  EXPECT_FALSE(root["agent"]["drop"]);
  EXPECT_EQ(root["agent"]["hidden"].as<std::vector<int>>(), (std::vector<int>{64, 64}));
  // A relative path value means the current directory, as on any command line.
  applyOverride(root, "skills.goal.artifact=artifacts/point/goal_b5");
  EXPECT_EQ(root["skills"][0]["artifact"].as<std::string>(),
            (fs::current_path() / "artifacts" / "point" / "goal_b5").string());
  auto expectError = [&](const std::string& o, const std::string& needle) {
    try {
      applyOverride(root, o);
      ADD_FAILURE() << "accepted " << o;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("agent.gamma", "key=value");
  expectError("=1", "key=value");
  expectError("agent..gamma=1", "empty part");
  expectError("skills.gather.duration=1", "goal, box");
  expectError("skills.box=~", "cannot be removed");
  expectError("agent.gamma=[1", "not YAML");
}

}  // namespace
}  // namespace mlps_sim

namespace mlps_sim {
namespace {

// yaml-cpp keeps the first of two equal keys and rosparam the last: a duplicate is refused on
// every path into a ConfigReader, naming the key and both lines.
TEST_F(ConfigLayers, ADuplicateKeyIsRefusedNamingItAndBothLines) {
  const std::string file =
      write("dup.yaml", "mlps:\n  lr: 1.0e-3\n  batch_size: 64\n  lr: 3.0e-4\n");
  const std::string what = expectError(file, "key 'mlps.lr' appears twice (lines 2 and 4)");
  EXPECT_NE(what.find("dup.yaml"), std::string::npos) << what;
  EXPECT_THROW(ConfigReader::fromFile(file), ConfigError);
}

TEST_F(ConfigLayers, ADuplicateKeyInsideAListEntryOrABaseIsRefused) {
  const std::string base = write("base.yaml", "skills:\n  - {name: goal, name: bridge}\n");
  expectError(base, "key 'skills[0].name' appears twice");
  const std::string top = write("top.yaml", "base: base.yaml\nseed: 1\n");
  expectError(top, "appears twice");  // the base's duplicate surfaces through the overlay
}

TEST(ConfigReaderDuplicates, FromStringRefusesADuplicateKey) {
  try {
    ConfigReader::fromString("a: 1\nb: {c: 2, c: 3}\n", "family");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'b.c' appears twice"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ConfigReader::fromString("a: 1\nb: {c: 2, d: 3}\n", "family"));
}

}  // namespace
}  // namespace mlps_sim
