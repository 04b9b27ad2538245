#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "mlps_hps/artifact.h"
#include "mlps_sim/common/threads.h"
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
    ArtifactMeta m{algorithm, e.tpamdp.state, tp->stateDim(), tp->skills().infos(), e.agent, {}};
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
