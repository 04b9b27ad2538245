#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "mlps_hps/artifact.h"
#include "mlps_sim/common/threads.h"
#include "mlps_skills/artifacts/digest.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Artifact : public ::testing::Test {
 protected:
  void SetUp() override {
    e = test::experiment();
    e.agent["hidden"] = std::vector<int>{32, 32};
    tp = makeTpamdp(e);
    ctx = agentContext(e, *tp);
    agent = makeAgent(e, ctx);
    dir =
        (fs::temp_directory_path() / ("hps_artifact_test_" + std::to_string(::getpid()))).string();
    ArtifactMeta m;
    m.algorithm = "hps";
    m.state = e.tpamdp.state;
    m.state_dim = tp->stateDim();
    m.skills = tp->skills().infos();
    m.agent = e.agent;
    saveArtifact(dir, m, *agent);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string loadError(std::vector<std::string> state, AgentContext c) {
    try {
      loadArtifact(dir, state, c);
    } catch (const ArtifactError& ex) {
      return ex.what();
    }
    return "";
  }
  std::string loadError() { return loadError(e.tpamdp.state, ctx); }
  std::string weightsFile() const { return dir + "/weights.pt"; }
  std::string metaFile() const { return dir + "/hps.yaml"; }
  std::string readFile(const std::string& path) const {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void writeFile(const std::string& path, const std::string& bytes) const {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }
  // Edits hps.yaml in place.
  template <class F>
  void editYaml(F f) {
    YAML::Node n = YAML::LoadFile(metaFile());
    f(n);
    std::ofstream(metaFile()) << n;
  }

  Experiment e;
  std::unique_ptr<Tpamdp> tp;
  AgentContext ctx;
  std::unique_ptr<PamdpAgent> agent;
  std::string dir;
};

TEST_F(Artifact, RoundTripGivesTheSamePolicy) {
  auto loaded = loadArtifact(dir, e.tpamdp.state, ctx);
  for (std::vector<double> s : {std::vector<double>{0, 0, 0}, {1.5, 25, 1}, {-3, 12, 0}}) {
    Decision a = agent->act(s, false), b = loaded->act(s, false);
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.z, b.z);
    EXPECT_DOUBLE_EQ(a.q, b.q);
  }
}

TEST_F(Artifact, RefusesMismatchedSkillsStateAndDimsNamingTheMismatch) {
  AgentContext c = ctx;
  c.skills[1].name = "box";
  EXPECT_NE(loadError(e.tpamdp.state, c).find("name 'waypoint' in the artifact, 'box' configured"),
            std::string::npos)
      << loadError(e.tpamdp.state, c);

  c = ctx;
  c.skills.pop_back();
  EXPECT_NE(loadError(e.tpamdp.state, c).find("2 skills [doorway, waypoint] but 1"),
            std::string::npos)
      << loadError(e.tpamdp.state, c);

  c = ctx;
  c.skills[0].z_dim = 2;
  c.skills[0].z_lower = {-1, -1};
  c.skills[0].z_upper = {1, 1};
  EXPECT_NE(loadError(e.tpamdp.state, c).find("'doorway' z_dim 1 in the artifact, 2 configured"),
            std::string::npos)
      << loadError(e.tpamdp.state, c);

  c = ctx;
  c.skills[0].z_upper = {0.8};
  EXPECT_NE(loadError(e.tpamdp.state, c).find("'doorway' bounds"), std::string::npos);

  c = ctx;
  c.skills[1].duration = 61;
  EXPECT_NE(loadError(e.tpamdp.state, c).find("duration 60 in the artifact, 61"),
            std::string::npos);

  EXPECT_NE(loadError({"x", "y", "barriers"}, ctx).find("state layout is [x, y_course, barriers]"),
            std::string::npos);

  c = ctx;
  c.state_dim = 4;
  EXPECT_NE(loadError(e.tpamdp.state, c).find("state dim is 3 in the artifact but 4"),
            std::string::npos);
}

TEST_F(Artifact, RecordsTheBlasKernelsOfTheProcessThatSavedIt) {
  const std::string core = readArtifactMeta(dir).blas_core;
  EXPECT_EQ(core, mlps_sim::blasCoreName());
  EXPECT_FALSE(core.empty());
  // make test pins the kernels (OPENBLAS_CORETYPE, Makefile); they must be the ones recorded.
  const char* pinned = std::getenv("OPENBLAS_CORETYPE");
  if (pinned && core != "unknown") {
    EXPECT_EQ(lower(core), lower(pinned)) << "pinned " << pinned;
  }
  // Artifacts from before the record have none, and still load.
  EXPECT_EQ(readArtifactMeta(MLPS_HPS_FIXTURES "/point_course_2b_small").blas_core, "");
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

// The weights digest (hps.yaml weights.sha256) and the strict hps.yaml reader.

TEST_F(Artifact, RecordsTheDigestOfItsWeightsFile) {
  const YAML::Node n = YAML::LoadFile(metaFile());
  EXPECT_EQ(n["format"].as<std::string>(), "mlps_hps/2");
  EXPECT_EQ(n["weights"]["file"].as<std::string>(), "weights.pt");
  EXPECT_EQ(n["weights"]["sha256"].as<std::string>(),
            mlps_skills::sha256Hex(readFile(weightsFile())));
  EXPECT_EQ(readArtifactMeta(dir).weights_sha256, n["weights"]["sha256"].as<std::string>());
}

TEST_F(Artifact, BitFlipInWeightsIsRefusedNamingFileAndDigests) {
  const std::string good = readFile(weightsFile());
  const std::string expected = mlps_skills::sha256Hex(good);
  // One bit, in the middle of the tensor data (libtorch does not check the zip's CRCs).
  std::string bad = good;
  bad[bad.size() / 2] ^= 0x01;
  writeFile(weightsFile(), bad);
  const std::string err = loadError();
  EXPECT_CONTAINS(err, weightsFile());
  EXPECT_CONTAINS(err, metaFile());
  EXPECT_CONTAINS(err, "has SHA-256 " + mlps_skills::sha256Hex(bad));
  EXPECT_CONTAINS(err, "records " + expected);
  writeFile(weightsFile(), good);
  EXPECT_EQ(loadError(), "");
}

TEST_F(Artifact, WeightsSwappedBetweenTwoPoliciesAreRefused) {
  // A second policy of the same shapes (another initialisation seed).
  AgentContext c = ctx;
  c.seed = ctx.seed + 99;
  auto other_agent = makeAgent(e, c);
  const std::string other = dir + "_other";
  ArtifactMeta m = readArtifactMeta(dir);
  saveArtifact(other, m, *other_agent);
  EXPECT_NO_THROW(loadArtifact(other, e.tpamdp.state, ctx));
  const std::string theirs = readFile(other + "/weights.pt");
  fs::remove_all(other);
  ASSERT_NE(theirs, readFile(weightsFile()));
  writeFile(weightsFile(), theirs);
  const std::string err = loadError();
  EXPECT_CONTAINS(
      err, "weights file '" + weightsFile() + "' has SHA-256 " + mlps_skills::sha256Hex(theirs));
  EXPECT_CONTAINS(err, "belongs to another artifact");
}

TEST_F(Artifact, UnknownFormatIsRefusedNamingTheAllowedOne) {
  editYaml([](YAML::Node& n) { n["format"] = "mlps_hps/3"; });
  EXPECT_CONTAINS(loadError(), "format 'mlps_hps/3' is not supported (allowed: mlps_hps/2)");
  // A version-1 artifact (no digest) names the stamp tool.
  editYaml([](YAML::Node& n) {
    n["format"] = "mlps_hps/1";
    n.remove("weights");
  });
  const std::string err = loadError();
  EXPECT_CONTAINS(err, "format 'mlps_hps/1' is not supported (allowed: mlps_hps/2)");
  EXPECT_CONTAINS(err, "scripts/stamp_digest.py");
}

TEST_F(Artifact, UnknownFieldIsRefusedNamingIt) {
  const std::string good = readFile(metaFile());
  editYaml([](YAML::Node& n) { n["colour"] = "red"; });
  EXPECT_CONTAINS(loadError(), "unknown field 'colour'");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["skills"][1]["colour"] = "red"; });
  EXPECT_CONTAINS(loadError(), "skills[1].colour");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["weights"]["md5"] = "abc"; });
  EXPECT_CONTAINS(loadError(), "weights.md5");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["provenance"]["host"] = "x"; });
  EXPECT_CONTAINS(loadError(), "provenance.host");
  writeFile(metaFile(), good);
  EXPECT_EQ(loadError(), "");
}

TEST_F(Artifact, MissingFieldIsNamed) {
  const std::string good = readFile(metaFile());
  for (const char* field :
       {"format", "algorithm", "state", "state_dim", "skills", "agent", "weights"}) {
    SCOPED_TRACE(field);
    writeFile(metaFile(), good);
    editYaml([&](YAML::Node& n) { n.remove(field); });
    const std::string err = loadError();
    EXPECT_CONTAINS(err, std::string("missing field '") + field + "'");
    EXPECT_CONTAINS(err, metaFile());
  }
  for (const char* field : {"name", "kind", "z_dim", "z_lower", "z_upper", "duration"}) {
    SCOPED_TRACE(field);
    writeFile(metaFile(), good);
    editYaml([&](YAML::Node& n) { n["skills"][1].remove(field); });
    EXPECT_CONTAINS(loadError(), std::string("missing field 'skills[1].") + field + "'");
  }
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["weights"].remove("sha256"); });
  EXPECT_CONTAINS(loadError(), "missing field 'weights.sha256'");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["weights"]["sha256"] = "00ff"; });
  EXPECT_CONTAINS(loadError(), "'weights.sha256': value '00ff' is not a SHA-256 digest");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["state_dim"] = "three"; });
  EXPECT_CONTAINS(loadError(), "'state_dim'");
  writeFile(metaFile(), good);
  editYaml([](YAML::Node& n) { n["skills"][0]["kind"] = "sometimes"; });
  EXPECT_CONTAINS(loadError(), "sometimes");
  writeFile(metaFile(), good);
  EXPECT_EQ(loadError(), "");
}

TEST_F(Artifact, MissingDirectoryIsAnError) {
  EXPECT_THROW(loadArtifact(dir + "_nope", e.tpamdp.state, ctx), ArtifactError);
}

TEST(ArtifactSweep, EveryAlgorithmRoundTripsThroughItsArtifact) {
  for (const std::string& algorithm : agentRegistry().names()) {
    SCOPED_TRACE(algorithm);
    Experiment e = test::experiment();
    e.algorithm = algorithm;
    e.agent = YAML::Node(YAML::NodeType::Map);
    e.agent["algorithm"] = algorithm;
    e.agent["hidden"] = std::vector<int>{16, 16};
    auto tp = makeTpamdp(e);
    AgentContext ctx = agentContext(e, *tp);
    auto agent = makeAgent(e, ctx);
    const std::string dir =
        (fs::temp_directory_path() / ("hps_sweep_" + algorithm + std::to_string(::getpid())))
            .string();
    ArtifactMeta m{algorithm, e.tpamdp.state, tp->stateDim(), tp->skills().infos(), e.agent, {},
                   {}};
    saveArtifact(dir, m, *agent);
    auto loaded = loadArtifact(dir, e.tpamdp.state, ctx);
    EXPECT_EQ(loaded->algorithm(), algorithm);
    Decision a = agent->act({0.5, 3.0, 0.0}, false), b = loaded->act({0.5, 3.0, 0.0}, false);
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(static_cast<int>(a.z.size()), tp->skills().info(a.k).z_dim);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace mlps_hps
