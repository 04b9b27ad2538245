// The collector's PEARL schedule (prior, posterior, extra posterior), its posterior z from an
// artifact's encoder and its pacing; the trainer node's meta-test bounds of an artifact.
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mlps_skills/artifacts/artifact_tools.h"
#include "mlps_skills/learning/collection.h"
#include "mlps_skills/learning/stream_trainer.h"

namespace mlps_skills {
namespace {

namespace fs = std::filesystem;

// A fake episode of `steps` steps with reward r everywhere (obs dims as the artifact's env).
Episode fakeEpisode(int obs_dim, int act_dim, int steps, float r) {
  Episode e;
  e.obs_dim = obs_dim;
  e.act_dim = act_dim;
  e.steps = steps;
  e.obs.assign(static_cast<size_t>(steps) * obs_dim, 0.5f);
  e.next_obs = e.obs;
  e.action.assign(static_cast<size_t>(steps) * act_dim, 0.1f);
  e.reward.assign(steps, r);
  e.terminal.assign(steps, 0.0f);
  return e;
}

std::string tinySkillConfig() {
  return "{robot: point, family: goal, name: tiny, family_config: {horizon: 40},"
         " mlps: {train_tasks: 2, meta_batch: 2, embedding_batch: 8, encoder_hidden: [8, 8],"
         " hidden: [8, 8], batch_size: 8, latent_dim: 2, steps_prior: 40, tasks_per_iteration: 1,"
         " replay_capacity: 500,"
         " meta_test: {context_episodes: 2}, bounds: {repeats: 2, percent: 95}, seed: 3}}";
}

// A real artifact of StreamTrainer (actor + encoder + hyperparameters), written to `dir`.
void writeTinyArtifact(const std::string& dir) {
  StreamTrainerConfig s;
  s.updates_per_round = 1;
  StreamTrainer t(readSkillTrainConfigString(tinySkillConfig()), s);
  t.writeArtifact(dir);
}

struct TmpDir {
  fs::path p = fs::temp_directory_path() / ("mlps_collection_test_" + std::to_string(::getpid()));
  TmpDir() { fs::create_directories(p); }
  ~TmpDir() { fs::remove_all(p); }
};

TEST(TaskVisit, RunsPriorThenPosteriorThenExtraPhasesOfWholeEpisodes) {
  TaskVisit v({100, 50, 100});
  std::vector<CollectionPhase> phases;
  while (!v.done()) {
    phases.push_back(v.phase());
    v.add(fakeEpisode(3, 2, 60, 0.0f));
  }
  // 2 x 60 >= 100 prior, 60 >= 50 posterior, 2 x 60 >= 100 extra.
  const std::vector<CollectionPhase> want = {
      CollectionPhase::Prior, CollectionPhase::Prior, CollectionPhase::Posterior,
      CollectionPhase::ExtraPosterior, CollectionPhase::ExtraPosterior};
  EXPECT_EQ(phases, want);
  EXPECT_EQ(v.context().size(), 3u);  // the extra-posterior episodes are not context
  EXPECT_EQ(v.steps(CollectionPhase::Prior), 120);
  EXPECT_EQ(v.steps(CollectionPhase::ExtraPosterior), 120);
  EXPECT_THROW(v.add(fakeEpisode(3, 2, 1, 0.0f)), std::logic_error);

  TaskVisit only_extra({0, 0, 30});  // empty phases are skipped
  EXPECT_EQ(only_extra.phase(), CollectionPhase::ExtraPosterior);
  EXPECT_THROW(TaskVisit({0, 0, 0}), std::invalid_argument);
}

TEST(TaskVisit, PosteriorZComesFromTheArtifactEncoderOnThisVisitsContext) {
  torch::set_num_threads(1);
  TmpDir tmp;
  const std::string dir = (tmp.p / "tiny").string();
  writeTinyArtifact(dir);
  Artifact a = loadArtifact(dir);
  // Make the encoder's output known: last layer weights 0, bias = (mu, pre-softplus var), so
  // every context row has factor N(mu, softplus(b)) and n rows give N(mu, softplus(b) / n).
  std::string last;
  for (const auto& n : a.weights.names("encoder.net.layers."))
    if (n.size() > 7 && n.compare(n.size() - 7, 7, ".weight") == 0 && n > last) last = n;
  ASSERT_FALSE(last.empty());
  const std::string stem = last.substr(0, last.size() - 7);
  const WeightTensor last_w = a.weights.get(stem + ".weight");
  a.weights.set(stem + ".weight", last_w.shape, std::vector<float>(last_w.data.size(), 0.0f));
  const float pre = 2.0f, softplus = std::log1p(std::exp(pre));
  a.weights.set(stem + ".bias", {4}, std::vector<float>{0.7f, -1.2f, pre, pre});
  saveArtifact(dir, a.meta, a.weights);

  const ArtifactEncoder enc = loadArtifactEncoder(loadArtifact(dir));
  ASSERT_TRUE(enc.net);
  const int od = enc.spec.obs_dim, ad = enc.spec.act_dim;
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(5);

  TaskVisit v({40, 40, 40});
  // Prior phase: N(0, I) whatever the encoder says.
  double prior_mean = 0;
  for (int i = 0; i < 400; ++i) prior_mean += v.nextZ(&enc, 2, gen)[0] / 400.0;
  EXPECT_NEAR(prior_mean, 0.0, 0.2);
  v.add(fakeEpisode(od, ad, 40, 1.0f));
  ASSERT_EQ(v.phase(), CollectionPhase::Posterior);
  Posterior p = v.posterior(enc);
  EXPECT_NEAR(p.mu[0][0].item<double>(), 0.7, 1e-5);
  EXPECT_NEAR(p.mu[0][1].item<double>(), -1.2, 1e-5);
  EXPECT_NEAR(p.var[0][0].item<double>(), softplus / 40, 1e-5);
  // Posterior draws: mean mu, spread sqrt(var) (0.35), not the prior's.
  std::vector<double> z0;
  for (int i = 0; i < 400; ++i) z0.push_back(v.nextZ(&enc, 2, gen)[0]);
  double m = 0, s2 = 0;
  for (double z : z0) m += z / z0.size();
  for (double z : z0) s2 += (z - m) * (z - m) / z0.size();
  EXPECT_NEAR(m, 0.7, 0.06);
  EXPECT_NEAR(std::sqrt(s2), std::sqrt(softplus / 40), 0.05);
  // The posterior phase's episode joins the context (80 rows); extra-posterior ones do not.
  v.add(fakeEpisode(od, ad, 40, 1.0f));
  ASSERT_EQ(v.phase(), CollectionPhase::ExtraPosterior);
  EXPECT_NEAR(v.posterior(enc).var[0][0].item<double>(), softplus / 80, 1e-5);
  v.add(fakeEpisode(od, ad, 40, 1.0f));
  EXPECT_TRUE(v.done());
  EXPECT_EQ(v.context().size(), 2u);
  // Without an encoder (no artifact yet, or a discrete skill) every phase draws from the prior.
  TaskVisit plain({1, 0, 40});
  plain.add(fakeEpisode(od, ad, 40, 1.0f));
  ASSERT_EQ(plain.phase(), CollectionPhase::ExtraPosterior);
  double no_enc = 0;
  for (int i = 0; i < 400; ++i) no_enc += plain.nextZ(nullptr, 2, gen)[0] / 400.0;
  EXPECT_NEAR(no_enc, 0.0, 0.2);
}

TEST(ArtifactBounds, AreTheCentralRangeOfMetaTestZOverTheCollectorsTasks) {
  torch::set_num_threads(1);
  TmpDir tmp;
  const std::string dir = (tmp.p / "tiny").string();
  writeTinyArtifact(dir);
  const Artifact a = loadArtifact(dir);
  auto env = makeArtifactEnv(a.meta);
  EXPECT_EQ(env->horizon(), 40);  // the artifact's stored family config, not the default
  const auto tasks = setTaskTasks(env->family(), 1000, 0, 2);
  ASSERT_EQ(tasks.size(), 2u);
  // Task i as sim_node's ~set_task draws it from seed task_seed + i.
  mlps_sim::Rng r1(1001);
  EXPECT_EQ(tasks[1], env->family().sample(r1));
  const BoundsResult b = artifactBounds(a, *env, tasks, 11);
  ASSERT_EQ(b.samples.size(), 4u);  // repeats 2 x 2 tasks
  ASSERT_EQ(b.bounds.dim(), 2);
  for (int k = 0; k < 2; ++k) {
    std::vector<double> col;
    for (const auto& s : b.samples) col.push_back(s.z[k]);
    EXPECT_NEAR(b.bounds.lower[k], percentile(col, 2.5), 1e-12);
    EXPECT_NEAR(b.bounds.upper[k], percentile(col, 97.5), 1e-12);
    EXPECT_GE(b.bounds.lower[k], *std::min_element(col.begin(), col.end()));
    EXPECT_LE(b.bounds.upper[k], *std::max_element(col.begin(), col.end()));
  }
  // Not the prior placeholder the trainer wrote.
  EXPECT_NE(b.bounds.lower, a.meta.bounds.lower);
  // Same seed, same bounds (the artifact alone determines them).
  EXPECT_EQ(artifactBounds(a, *env, tasks, 11).bounds.upper, b.bounds.upper);
}

ArtifactStamp stamp(std::uint64_t inode) {
  ArtifactStamp a;
  a.inode = inode;
  a.size = 100;
  a.mtime_ns = 7;
  a.exists = true;
  return a;
}

TEST(ArtifactPacer, UnpacedNeverWaits) {
  ArtifactPacer p(PacingConfig{3, 0, 600.0, 30.0});
  for (int i = 0; i < 10; ++i, p.visited()) EXPECT_FALSE(p.mustWait());
}

TEST(ArtifactPacer, AnInitialPassThenVisitsPerArtifactEachNeedingANewOne) {
  ArtifactPacer p(PacingConfig{3, 2, 600.0, 30.0});
  for (int i = 0; i < 3; ++i, p.visited()) EXPECT_FALSE(p.mustWait()) << "initial visit " << i;
  ASSERT_TRUE(p.mustWait());
  EXPECT_EQ(p.poll(ArtifactStamp{}, 1.0), PaceDecision::Wait);  // not written yet
  EXPECT_EQ(p.poll(stamp(1), 2.0), PaceDecision::Collect);
  EXPECT_FALSE(p.initial());
  for (int i = 0; i < 2; ++i, p.visited()) EXPECT_FALSE(p.mustWait()) << "visit " << i;
  ASSERT_TRUE(p.mustWait());
  EXPECT_EQ(p.poll(stamp(1), 100.0), PaceDecision::Wait);  // the same artifact again
  EXPECT_EQ(p.poll(stamp(2), 101.0), PaceDecision::Collect);
  EXPECT_FALSE(p.mustWait());
}

TEST(ArtifactPacer, NoFirstArtifactMeansAnotherInitialPassNotADeadlock) {
  ArtifactPacer p(PacingConfig{2, 1, 600.0, 30.0});
  p.visited();
  p.visited();
  ASSERT_TRUE(p.mustWait());
  EXPECT_EQ(p.poll(ArtifactStamp{}, 29.0), PaceDecision::Wait);
  EXPECT_EQ(p.poll(ArtifactStamp{}, 31.0), PaceDecision::AnotherInitialPass);
  EXPECT_TRUE(p.initial());
  EXPECT_FALSE(p.mustWait());  // the pass is collected again
  p.visited();
  p.visited();
  EXPECT_TRUE(p.mustWait());
}

TEST(ArtifactPacer, ATrainerThatStopsWritingTimesOutAndBadSettingsAreRefused) {
  ArtifactPacer p(PacingConfig{1, 1, 60.0, 30.0});
  p.visited();
  ASSERT_EQ(p.poll(stamp(1), 0.0), PaceDecision::Collect);
  p.visited();
  EXPECT_EQ(p.poll(stamp(1), 59.0), PaceDecision::Wait);
  EXPECT_EQ(p.poll(stamp(1), 61.0), PaceDecision::TimedOut);
  EXPECT_THROW(ArtifactPacer(PacingConfig{0, 1, 60.0, 30.0}), std::invalid_argument);
  EXPECT_THROW(ArtifactPacer(PacingConfig{1, -1, 60.0, 30.0}), std::invalid_argument);
  EXPECT_THROW(ArtifactPacer(PacingConfig{1, 1, 0.0, 30.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_skills
