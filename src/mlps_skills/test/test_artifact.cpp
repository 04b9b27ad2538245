#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/artifacts/digest.h"
#include "mlps_skills/runtime/policy_eigen.h"
#include "repo_root.h"

namespace fs = std::filesystem;

namespace mlps_skills {
namespace {

// A point-goal-like skill: layout x(1) y(1) vel(2) rel(3); the actor sees vel + rel (5), z 2.
SkillMeta sampleMeta(const std::string& kind = "parameterized") {
  SkillMeta m;
  m.name = "goal";
  m.robot = "point";
  m.family = "goal";
  m.kind = kind;
  m.z_dim = kind == "parameterized" ? 2 : 0;
  m.action_dim = 2;
  m.duration = 150;
  if (m.z_dim) m.bounds = ParamBounds{{-1.25, 0.1}, {0.3333333333333333, 2.0}};
  m.observation = {{"x", 1}, {"y", 1}, {"vel", 2}, {"rel", 3}};
  m.policy_inputs = {"vel", "rel"};
  if (m.z_dim) m.encoder_inputs = {"x", "y"};
  m.hyperparameters = YAML::Load("{alpha: 1.0, beta: 0.5, kappa: 0.1, hidden: [300, 300]}");
  m.provenance = {"abc123", 7, 100000, {{"success_rate", 0.875}, {"return", -12.5}}, "Haswell"};
  return m;
}

WeightFile sampleWeights(int in_obs = 5, int z = 2, bool encoder = true) {
  std::mt19937_64 rng(1);
  std::normal_distribution<float> n;
  WeightFile w;
  auto fill = [&](const std::string& name, std::vector<int64_t> shape) {
    int64_t k = 1;
    for (auto d : shape) k *= d;
    std::vector<float> v(static_cast<size_t>(k));
    for (auto& x : v) x = n(rng);
    w.set(name, shape, v);
  };
  fill("actor.trunk.0.weight", {8, in_obs + z});
  fill("actor.trunk.0.bias", {8});
  fill("actor.mean.weight", {2, 8});
  fill("actor.mean.bias", {2});
  fill("actor.log_std.weight", {2, 8});
  fill("actor.log_std.bias", {2});
  fill("actor.obs_mean", {in_obs});
  w.set("actor.obs_std", {in_obs}, std::vector<float>(static_cast<size_t>(in_obs), 2.0f));
  if (encoder) {
    fill("encoder.net.0.weight", {4, 5});
    fill("encoder.net.0.bias", {4});
  }
  return w;
}

class ArtifactTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("mlps_artifact_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    dir_ = (root_ / "skill").string();
  }
  void TearDown() override {
    detail::artifactSaveHook() = nullptr;
    fs::remove_all(root_);
  }
  void saveSample() { saveArtifact(dir_, sampleMeta(), sampleWeights()); }
  std::string loadError() {
    try {
      loadArtifact(dir_);
    } catch (const ArtifactError& e) {
      return e.what();
    }
    return "(no error)";
  }
  // Edits skill.yaml in place.
  template <class F>
  void editYaml(F f) {
    YAML::Node n = YAML::LoadFile(dir_ + "/skill.yaml");
    f(n);
    std::ofstream(dir_ + "/skill.yaml") << n;
  }
  std::string readWeights() {
    std::ifstream in(dir_ + "/weights.bin", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void writeWeights(const std::string& s) {
    std::ofstream(dir_ + "/weights.bin", std::ios::binary | std::ios::trunc) << s;
  }
  std::vector<std::string> entries() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(root_)) out.push_back(e.path().filename().string());
    return out;
  }
  fs::path root_;
  std::string dir_;
};

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST_F(ArtifactTest, RoundTripKeepsEveryField) {
  saveSample();
  EXPECT_EQ(entries(), std::vector<std::string>{"skill"});  // no temporary left behind
  const auto a = loadArtifact(dir_);
  const auto m = sampleMeta();
  EXPECT_EQ(a.meta.name, m.name);
  EXPECT_EQ(a.meta.robot, m.robot);
  EXPECT_EQ(a.meta.family, m.family);
  EXPECT_EQ(a.meta.kind, m.kind);
  EXPECT_EQ(a.meta.z_dim, 2);
  EXPECT_EQ(a.meta.action_dim, 2);
  EXPECT_EQ(a.meta.duration, 150);
  EXPECT_EQ(a.meta.bounds.lower, m.bounds.lower);  // bit-exact doubles
  EXPECT_EQ(a.meta.bounds.upper, m.bounds.upper);
  ASSERT_EQ(a.meta.observation.size(), 4u);
  EXPECT_EQ(a.meta.observation[3].name, "rel");
  EXPECT_EQ(a.meta.observation[3].size, 3);
  EXPECT_EQ(a.meta.policy_inputs, m.policy_inputs);
  EXPECT_EQ(a.meta.encoder_inputs, m.encoder_inputs);
  EXPECT_EQ(a.meta.policyIndices(), (std::vector<int>{2, 3, 4, 5, 6}));
  EXPECT_EQ(a.meta.encoderIndices(), (std::vector<int>{0, 1}));
  EXPECT_EQ(a.meta.hyperparameters["beta"].as<double>(), 0.5);
  EXPECT_EQ(a.meta.hyperparameters["hidden"][1].as<int>(), 300);
  EXPECT_EQ(a.meta.provenance.git_commit, "abc123");
  EXPECT_EQ(a.meta.provenance.seed, 7u);
  EXPECT_EQ(a.meta.provenance.steps, 100000u);
  EXPECT_EQ(a.meta.provenance.metrics, m.provenance.metrics);
  EXPECT_EQ(a.meta.provenance.blas_core, "Haswell");
  EXPECT_TRUE(a.weights == sampleWeights());
  // The loaded weights drive the Eigen policy directly.
  EigenTanhGaussianPolicy p(a.weights);
  EXPECT_EQ(p.obsDim(), a.meta.policyInputDim());
}

TEST_F(ArtifactTest, SavingAgainReplacesTheOldArtifact) {
  saveSample();
  auto m = sampleMeta();
  m.provenance.steps = 5;
  saveArtifact(dir_, m, sampleWeights());
  EXPECT_EQ(loadArtifact(dir_).meta.provenance.steps, 5u);
  EXPECT_EQ(entries(), std::vector<std::string>{"skill"});
}

TEST_F(ArtifactTest, DiscreteSkillHasNoZAndNoEncoder) {
  saveArtifact(dir_, sampleMeta("discrete"), sampleWeights(5, 0, false));
  const auto a = loadArtifact(dir_);
  EXPECT_EQ(a.meta.kind, "discrete");
  EXPECT_EQ(a.meta.z_dim, 0);
  EXPECT_EQ(a.meta.bounds.dim(), 0);
}

TEST_F(ArtifactTest, MissingDirectory) { EXPECT_CONTAINS(loadError(), "does not exist"); }

TEST_F(ArtifactTest, MissingSkillYaml) {
  saveSample();
  fs::remove(dir_ + "/skill.yaml");
  EXPECT_CONTAINS(loadError(), "skill.yaml' is missing");
}

TEST_F(ArtifactTest, MissingWeights) {
  saveSample();
  fs::remove(dir_ + "/weights.bin");
  EXPECT_CONTAINS(loadError(), "weights.bin' is missing");
}

TEST_F(ArtifactTest, TruncatedWeights) {
  saveSample();
  const auto w = readWeights();
  writeWeights(w.substr(0, w.size() - 100));
  const auto e = loadError();
  EXPECT_CONTAINS(e, "truncated");
  EXPECT_CONTAINS(e, dir_);
}

TEST_F(ArtifactTest, ChecksumMismatch) {
  saveSample();
  auto w = readWeights();
  w[w.size() / 2] ^= 0x40;
  writeWeights(w);
  EXPECT_CONTAINS(loadError(), "checksum mismatch");
}

// The weights digest (skill.yaml weights.sha256, artifacts/digest.h).

TEST(Sha256, MatchesTheFips180TestVectors) {
  EXPECT_EQ(sha256Hex(std::string()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex(std::string("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the padding spills into a second block.
  EXPECT_EQ(sha256Hex(std::string("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_TRUE(isSha256Hex(sha256Hex(std::string("x"))));
  EXPECT_FALSE(isSha256Hex(std::string(64, 'A')));
  EXPECT_FALSE(isSha256Hex(std::string(63, 'a')));
}

TEST_F(ArtifactTest, RecordsTheDigestOfItsWeightsFile) {
  saveSample();
  const YAML::Node n = YAML::LoadFile(dir_ + "/skill.yaml");
  EXPECT_EQ(n["format_version"].as<int>(), 2);
  EXPECT_EQ(n["weights"]["sha256"].as<std::string>(), sha256Hex(readWeights()));
}

TEST_F(ArtifactTest, BitFlipInWeightsIsRefusedNamingFileAndDigests) {
  saveSample();
  const std::string expected = sha256Hex(readWeights());
  // A bit flipped in a tensor and the file's own checksum redone (a tool that rewrote it, or an
  // edit made through WeightFile): only the digest can tell.
  WeightFile w = sampleWeights();
  std::vector<float> bias = w.get("actor.mean.bias").data;
  uint32_t bits;
  std::memcpy(&bits, &bias[0], sizeof bits);
  bits ^= 1u;
  std::memcpy(&bias[0], &bits, sizeof bits);
  w.set("actor.mean.bias", {2}, bias);
  w.save(dir_ + "/weights.bin");
  const std::string actual = sha256Hex(readWeights());
  ASSERT_NE(actual, expected);
  std::string e = loadError();
  EXPECT_CONTAINS(e, dir_ + "/weights.bin");
  EXPECT_CONTAINS(e, dir_ + "/skill.yaml");
  EXPECT_CONTAINS(e, "has SHA-256 " + actual);
  EXPECT_CONTAINS(e, "records " + expected);
  // A raw flip: the digest names it, and the file's own checksum is reported too.
  saveSample();
  std::string raw = readWeights();
  raw[raw.size() / 2] ^= 0x01;
  writeWeights(raw);
  e = loadError();
  EXPECT_CONTAINS(e, "has SHA-256 " + sha256Hex(raw));
  EXPECT_CONTAINS(e, "records " + expected);
  EXPECT_CONTAINS(e, "checksum mismatch");
}

TEST_F(ArtifactTest, WeightsSwappedBetweenSkillsOfTheSameShapesAreRefused) {
  saveSample();
  // Another skill, every tensor of the same name and shape, other values.
  const std::string other = (root_ / "other").string();
  WeightFile w = sampleWeights();
  w.set("actor.obs_std", {5}, std::vector<float>(5, 3.0f));
  saveArtifact(other, sampleMeta(), w);
  ASSERT_NO_THROW(loadArtifact(other));
  fs::copy_file(other + "/weights.bin", dir_ + "/weights.bin",
                fs::copy_options::overwrite_existing);
  const std::string e = loadError();
  EXPECT_CONTAINS(
      e, "weights file '" + dir_ + "/weights.bin' has SHA-256 " + sha256Hex(w.serialize()));
  EXPECT_CONTAINS(e, "belongs to another artifact");
}

TEST_F(ArtifactTest, DigestFieldIsRequiredAndChecked) {
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"].remove("sha256"); });
  EXPECT_CONTAINS(loadError(), "missing field 'weights.sha256'");
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"]["sha256"] = "abc"; });
  EXPECT_CONTAINS(loadError(), "field 'weights.sha256': value 'abc' is not a SHA-256 digest");
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"]["md5"] = "abc"; });
  EXPECT_CONTAINS(loadError(), "weights.md5");
  // A version-1 artifact (no digest) is refused, naming the version allowed and the stamp tool.
  saveSample();
  editYaml([](YAML::Node& n) {
    n["format_version"] = 1;
    n["weights"].remove("sha256");
  });
  const std::string e = loadError();
  EXPECT_CONTAINS(e, "format_version 1 is not supported (allowed: 2)");
  EXPECT_CONTAINS(e, "scripts/stamp_digest.py");
}

// scripts/stamp_digest.py (how the shipped artifacts got their digest) turns a version-1
// skill.yaml into exactly what saveArtifact writes today, and then leaves it alone.
TEST_F(ArtifactTest, StampScriptTurnsAVersion1ArtifactIntoALoadableOne) {
  saveSample();
  std::string text;
  {
    std::ifstream in(dir_ + "/skill.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string v1 = text;
  const auto ver = v1.find("format_version: 2\n");
  ASSERT_NE(ver, std::string::npos);
  v1.replace(ver, 17, "format_version: 1");
  const auto sha = v1.find("  sha256: ");
  ASSERT_NE(sha, std::string::npos);
  v1.erase(sha, v1.find('\n', sha) + 1 - sha);
  std::ofstream(dir_ + "/skill.yaml") << v1;
  EXPECT_CONTAINS(loadError(), "format_version 1 is not supported");
  const std::string script = (test::kRepoRoot / "scripts" / "stamp_digest.py").string();
  const std::string cmd = "python3 " + script + " " + dir_ + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_NO_THROW(loadArtifact(dir_));
  std::ifstream in(dir_ + "/skill.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), text);
  EXPECT_EQ(std::system(("python3 " + script + " --check " + dir_ + " > /dev/null").c_str()), 0);
  // Weights swapped after stamping: --check fails, and stamping again refuses without --restamp.
  auto raw = readWeights();
  raw[raw.size() / 2] ^= 0x01;
  writeWeights(raw);
  EXPECT_NE(std::system(("python3 " + script + " --check " + dir_ + " 2> /dev/null").c_str()), 0);
  EXPECT_NE(std::system(("python3 " + script + " " + dir_ + " 2> /dev/null").c_str()), 0);
}

TEST_F(ArtifactTest, WeightShapeDiffersFromTheListing) {
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"]["tensors"]["actor.trunk.0.bias"][0] = 9; });
  const auto e = loadError();
  EXPECT_CONTAINS(e, "'actor.trunk.0.bias' has shape [8]");
  EXPECT_CONTAINS(e, "skill.yaml says [9]");
}

TEST_F(ArtifactTest, WeightsDoNotFitTheMeta) {
  saveSample();
  // A consistent skill.yaml for z_dim 3, but the actor was trained with z_dim 2.
  editYaml([](YAML::Node& n) {
    n["z_dim"] = 3;
    n["bounds"]["lower"].push_back(0.0);
    n["bounds"]["upper"].push_back(1.0);
  });
  const auto e = loadError();
  EXPECT_CONTAINS(e, "z 2");
  EXPECT_CONTAINS(e, "+ z 3");
  // And weights saved for a different observation are refused at save time.
  try {
    saveArtifact((root_ / "other").string(), sampleMeta(), sampleWeights(6, 2));
    ADD_FAILURE() << "saved mismatched weights";
  } catch (const ArtifactError& err) {
    EXPECT_CONTAINS(err.what(), "actor takes obs 6");
  }
}

TEST_F(ArtifactTest, TensorsMissingFromOrExtraToTheListing) {
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"]["tensors"].remove("encoder.net.0.bias"); });
  EXPECT_CONTAINS(loadError(), "holds tensor 'encoder.net.0.bias' that skill.yaml does not list");
  saveSample();
  editYaml([](YAML::Node& n) { n["weights"]["tensors"]["critic.q1.weight"].push_back(3); });
  EXPECT_CONTAINS(loadError(), "'critic.q1.weight' listed in skill.yaml is missing");
}

TEST_F(ArtifactTest, MissingField) {
  for (const char* field : {"duration", "name", "bounds", "observation", "provenance", "weights"}) {
    saveSample();
    editYaml([&](YAML::Node& n) { n.remove(field); });
    EXPECT_CONTAINS(loadError(), std::string("missing field '") + field + "'");
  }
  saveSample();
  editYaml([](YAML::Node& n) { n["provenance"].remove("seed"); });
  EXPECT_CONTAINS(loadError(), "missing field 'provenance.seed'");
}

TEST_F(ArtifactTest, BadKind) {
  saveSample();
  editYaml([](YAML::Node& n) { n["kind"] = "continuous"; });
  const auto e = loadError();
  EXPECT_CONTAINS(e, "continuous");
  EXPECT_CONTAINS(e, "parameterized, discrete");
  saveSample();
  editYaml([](YAML::Node& n) { n["kind"] = "discrete"; });  // but z_dim 2
  EXPECT_CONTAINS(loadError(), "invalid for a discrete skill");
}

TEST_F(ArtifactTest, ZDimVersusBoundsLength) {
  saveSample();
  editYaml([](YAML::Node& n) { n["bounds"]["upper"].push_back(5.0); });
  EXPECT_CONTAINS(loadError(), "lower has 2 and upper 3 entries, but z_dim is 2");
  auto m = sampleMeta();
  m.bounds.lower.pop_back();
  m.bounds.upper.pop_back();
  EXPECT_THROW(saveArtifact((root_ / "other").string(), m, sampleWeights()), ArtifactError);
}

TEST_F(ArtifactTest, OtherBadFieldsAreNamed) {
  saveSample();
  editYaml([](YAML::Node& n) { n["policy_inputs"].push_back("lidar"); });
  EXPECT_CONTAINS(loadError(), "'lidar'");
  saveSample();
  editYaml([](YAML::Node& n) { n["bounds"]["lower"][0] = 5.0; });
  EXPECT_CONTAINS(loadError(), "need finite lower <= upper");
  saveSample();
  editYaml([](YAML::Node& n) { n["format_version"] = 3; });
  EXPECT_CONTAINS(loadError(), "format_version 3 is not supported (allowed: 2)");
  saveSample();
  editYaml([](YAML::Node& n) { n["colour"] = "red"; });
  EXPECT_CONTAINS(loadError(), "unknown field 'colour'");
  saveSample();
  editYaml([](YAML::Node& n) { n["z_dim"] = "two"; });
  EXPECT_CONTAINS(loadError(), "'z_dim'");
  saveSample();
  std::ofstream(dir_ + "/skill.yaml") << "name: [unclosed";
  EXPECT_CONTAINS(loadError(), "not valid YAML");
}

TEST_F(ArtifactTest, FailedSaveLeavesNoDirectoryUnderTheFinalName) {
  // Invalid meta: refused before anything is written.
  auto bad = sampleMeta();
  bad.kind = "sometimes";
  EXPECT_THROW(saveArtifact(dir_, bad, sampleWeights()), ArtifactError);
  EXPECT_TRUE(entries().empty());
  // A failure after both files were written, just before the rename.
  detail::artifactSaveHook() = [](const std::string& tmp) {
    EXPECT_TRUE(fs::exists(tmp + "/skill.yaml"));
    EXPECT_TRUE(fs::exists(tmp + "/weights.bin"));
    throw std::runtime_error("disk on fire");
  };
  try {
    saveSample();
    ADD_FAILURE() << "save did not fail";
  } catch (const ArtifactError& e) {
    EXPECT_CONTAINS(e.what(), "disk on fire");
  }
  EXPECT_TRUE(entries().empty()) << "left: " << (entries().empty() ? "" : entries()[0]);
  // The parent does not exist: nothing appears either.
  detail::artifactSaveHook() = nullptr;
  EXPECT_THROW(
      saveArtifact((root_ / "no" / "such" / "skill").string(), sampleMeta(), sampleWeights()),
      ArtifactError);
  EXPECT_TRUE(entries().empty());
}

TEST_F(ArtifactTest, FailedReplacementKeepsThePreviousArtifact) {
  saveSample();
  detail::artifactSaveHook() = [](const std::string&) { throw std::runtime_error("killed"); };
  auto m = sampleMeta();
  m.provenance.steps = 1;
  EXPECT_THROW(saveArtifact(dir_, m, sampleWeights()), ArtifactError);
  EXPECT_EQ(loadArtifact(dir_).meta.provenance.steps, 100000u);
  EXPECT_EQ(entries(), std::vector<std::string>{"skill"});
}

}  // namespace
}  // namespace mlps_skills
