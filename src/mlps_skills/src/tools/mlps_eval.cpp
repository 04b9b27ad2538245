// mlps_eval --artifact DIR [--tasks N] [--seed S] [--episodes K] [--bounds] [--repeats R]
//           [--percent T] [--z-csv FILE] [--write-bounds] [--sweep G]
//           [--trace FILE] [--trace-tasks N] [--smoothness] [--family-set KEY=VALUE ...]
// Meta-test of a skill artifact on tasks from its training distribution (per task and overall
// return and success), and optionally the parameter bounds: R meta-tests over the run's training
// tasks (re-drawn from the artifact's seed exactly as mlps_train drew them), the T% central range
// of the collected z, written into the artifact with --write-bounds. --sweep G also runs every z
// of a G-per-dim grid over the artifact's bounds on each meta-test task (z-sweep coverage: the
// tasks some z solves, what a high-level policy choosing z can reach; mlps_skills/z_sweep.h).
// --trace FILE writes every step of one deterministic episode on each of the first N meta-test
// tasks (--trace-tasks, default 5) with the z meta-test inferred for it (mlps_skills/trace.h).
// --smoothness: one deterministic episode per meta-test task with its inferred z, and how well
// the latent distances match the DTW distances of those episodes over the artifact's DTW dims
// (the paper's Eq. dtw; normalised and raw: mlps_skills/embedding_smoothness.h).
// --family-set KEY=VALUE changes one key of the artifact's stored family config for every
// episode of this call (e.g. near_mug_fraction=1: another start); the observation layout must
// stay the artifact's. Validated by the family, so an unknown key fails naming it.
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"
#include "mlps_sim/config_layers.h"
#include "mlps_skills/analysis/embedding_smoothness.h"
#include "mlps_skills/analysis/trace.h"
#include "mlps_skills/analysis/z_sweep.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/artifacts/artifact_tools.h"
#include "mlps_skills/learning/meta_test.h"
#include "mlps_skills/learning/rollout.h"

using namespace mlps_skills;  // NOLINT: a tool's main file

namespace {

void printSmoothness(mlps_sim::Env& env, EigenTanhGaussianPolicy& policy, const SkillMeta& meta,
                     const MlpsConfig& m, const MetaTestResult& r, std::uint64_t seed) {
  const std::vector<int> obs_select = meta.policyIndices();
  const std::vector<int> dims = meta.policyLayout().indices(m.dtw_dims);  // of the policy inputs
  std::mt19937_64 rng(seed);                                              // unused by mean actions
  std::vector<std::vector<double>> zs;
  std::vector<Eigen::MatrixXd> trajs;
  int solved = 0;
  for (size_t i = 0; i < r.tasks.size(); ++i) {
    const std::vector<float> z(r.tasks[i].z.begin(), r.tasks[i].z.end());
    const Episode e = rollout(env, r.tasks[i].params, seed + i, policy, z, /*deterministic=*/true,
                              rng, env.horizon(), obs_select);
    solved += e.success ? 1 : 0;
    zs.push_back(r.tasks[i].z);
    trajs.push_back(e.states(dims));
  }
  DistanceSettings ds;
  ds.length = m.dtw_length;
  ds.norm = m.dtw_normalization == "sum" ? DtwNormalization::Sum : DtwNormalization::Mean;
  const EmbeddingSmoothness s = embeddingSmoothness(zs, trajs, ds, m.kappa);
  std::printf(
      "smoothness: %zu tasks (%d solved), %d pairs, normalized loss %.4f, loss %.4f (kappa %g), "
      "mean |dz| %.4f, mean DTW %.4f\n",
      r.tasks.size(), solved, s.pairs, s.normalized_loss, s.loss, m.kappa, s.mean_z_distance,
      s.mean_dtw);
}

}  // namespace

int main(int argc, char** argv) {
  mlps_sim::configureComputeProcess();
  std::string dir, zcsv, trace;
  std::vector<std::string> family_set;
  int tasks = -1, episodes = -1, repeats = -1, sweep = 0, trace_tasks = 5;
  double percent = -1;
  long seed = 12345;
  bool bounds = false, write_bounds = false, smoothness = false;
  // Every range is the training config's for the same setting (mlps_config.cpp: meta_test.tasks,
  // meta_test.context_episodes, bounds.repeats, bounds.percent), so a value the run would refuse is
  // refused here, before any rollout.
  mlps_sim::CommandLine cli(
      "mlps_eval",
      "usage: mlps_eval --artifact DIR [--tasks N in [0, 100000]] [--seed S >= 0] "
      "[--episodes K in [1, 1000]] [--bounds] [--repeats R in [1, 1000]] "
      "[--percent T in [90, 99.999]] [--z-csv FILE] [--write-bounds] [--sweep G in [0, 1000]]\n"
      "  [--trace FILE] [--trace-tasks N in [1, 1000]] [--smoothness] [--family-set KEY=VALUE "
      "...]\n"
      "  --tasks 0: as many as the run's training tasks; --z-csv needs --bounds or "
      "--write-bounds; --sweep and --smoothness need a parameterized skill");
  cli.text("--artifact", &dir, /*required=*/true);
  cli.number("--tasks", &tasks, 0, 100000);
  cli.number("--seed", &seed, 0L);
  cli.number("--episodes", &episodes, 1, 1000);
  cli.flag("--bounds", &bounds);
  cli.number("--repeats", &repeats, 1, 1000);
  cli.number("--percent", &percent, 90.0, 99.999);
  cli.text("--z-csv", &zcsv);
  cli.flag("--write-bounds", &write_bounds);
  cli.number("--sweep", &sweep, 0, 1000);
  cli.text("--trace", &trace);
  cli.number("--trace-tasks", &trace_tasks, 1, 1000);
  cli.flag("--smoothness", &smoothness);
  cli.texts("--family-set", &family_set);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  if (!zcsv.empty() && !bounds && !write_bounds) {
    std::fprintf(stderr, "mlps_eval: --z-csv '%s' needs --bounds or --write-bounds\n",
                 zcsv.c_str());
    return 2;
  }
  bounds = bounds || write_bounds;
  try {
    Artifact art = loadArtifact(dir);
    const SkillMeta& meta = art.meta;
    // What needs the artifact is checked once it is loaded, still before any rollout.
    if (sweep > 0 && (meta.z_dim == 0 || meta.bounds.dim() != meta.z_dim))
      throw std::runtime_error("--sweep needs a parameterized skill with bounds (z dim " +
                               std::to_string(meta.z_dim) + ", bounds dim " +
                               std::to_string(meta.bounds.dim()) + ")");
    if (smoothness && meta.z_dim == 0)
      throw std::runtime_error("--smoothness needs a parameterized skill: '" + dir +
                               "' is discrete");
    MlpsConfig m = artifactMlpsConfig(meta);
    if (tasks >= 0) m.meta_test.tasks = tasks;
    if (episodes >= 1) m.meta_test.context_episodes = episodes;
    if (repeats >= 1) m.bounds.repeats = repeats;
    if (percent > 0) m.bounds.percent = percent;
    YAML::Node family = artifactEnvSection(meta, "family_config");
    try {
      mlps_sim::applyOverrides(family, family_set);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("--family-set: ") + e.what());
    }
    // Throws if its layout differs from the artifact's; an unknown key names itself.
    std::unique_ptr<mlps_sim::Env> env;
    try {
      env = makeArtifactEnv(meta, artifactEnvSection(meta, "robot_config"), family);
    } catch (const std::exception& e) {
      if (family_set.empty()) throw;
      throw std::runtime_error(std::string("the family config with --family-set: ") + e.what());
    }
    EigenTanhGaussianPolicy policy(art.weights);
    const ArtifactEncoder enc = loadArtifactEncoder(art);
    const ContextSpec& spec = enc.spec;
    ContextEncoderImpl* encoder = enc.net.get();
    const std::vector<int> obs_select = meta.policyIndices();
    auto sample = [&](int n, std::uint64_t s) {
      mlps_sim::Rng r(s);
      std::vector<mlps_sim::TaskParams> out;
      for (int i = 0; i < n; ++i) out.push_back(env->family().sample(r));
      return out;
    };
    const int n = m.meta_test.tasks > 0 ? m.meta_test.tasks : m.train_tasks;
    const auto test_tasks = sample(n, static_cast<std::uint64_t>(seed));
    MetaTestResult r = metaTest(*env, policy, encoder, spec, m.meta_test, test_tasks,
                                static_cast<std::uint64_t>(seed), obs_select);
    const auto& names = env->family().paramSpec().names;
    for (size_t i = 0; i < r.tasks.size(); ++i) {
      const auto& t = r.tasks[i];
      std::printf("task %zu", i);
      for (size_t k = 0; k < t.params.size(); ++k)
        std::printf(" %s=%.3f", names[k].c_str(), t.params[k]);
      std::printf(" z=[");
      for (size_t k = 0; k < t.z.size(); ++k) std::printf("%s%.3f", k ? ", " : "", t.z[k]);
      std::printf("] return %.2f success %d steps %d success_at_end %d\n", t.ret, t.success ? 1 : 0,
                  t.steps, t.success_at_end ? 1 : 0);
    }
    std::printf(
        "meta-test: %zu tasks, success rate %.3f (at the last step %.3f), mean return %.2f\n",
        r.tasks.size(), r.success_rate, r.success_at_end_rate, r.mean_return);
    if (!trace.empty()) {
      std::ofstream out(trace);
      if (!out) throw std::runtime_error("--trace: cannot write '" + trace + "'");
      std::vector<TraceTask> traced;
      for (size_t i = 0; i < r.tasks.size() && static_cast<int>(i) < trace_tasks; ++i)
        traced.push_back({r.tasks[i].params, r.tasks[i].z});
      const int rows =
          writeTrace(out, *env, policy, traced, static_cast<std::uint64_t>(seed), obs_select);
      std::printf("trace: %d steps of %zu tasks written to %s\n", rows, traced.size(),
                  trace.c_str());
    }
    if (smoothness) printSmoothness(*env, policy, meta, m, r, static_cast<std::uint64_t>(seed));
    if (sweep > 0) {
      ZSweepResult zs = sweepZ(*env, policy, meta.bounds, sweep, test_tasks,
                               static_cast<std::uint64_t>(seed), obs_select);
      for (size_t i = 0; i < zs.tasks.size(); ++i) {
        const auto& t = zs.tasks[i];
        std::printf("sweep task %zu", i);
        for (size_t k = 0; k < t.params.size(); ++k)
          std::printf(" %s=%.3f", names[k].c_str(), t.params[k]);
        std::printf(" best z=[");
        for (size_t k = 0; k < t.best_z.size(); ++k)
          std::printf("%s%.3f", k ? ", " : "", t.best_z[k]);
        std::printf("] return %.2f solved %d by %d of %d z\n", t.best_return, t.solved ? 1 : 0,
                    t.solving_points, zs.grid_points);
      }
      std::printf("z-sweep: %zu tasks, %d z each, coverage %.3f, mean best return %.2f\n",
                  zs.tasks.size(), zs.grid_points, zs.coverage, zs.mean_best_return);
    }
    if (bounds) {
      // The training tasks exactly as the trainer drew them: first draw of mt19937_64(seed).
      std::mt19937_64 rng(meta.provenance.seed);
      auto train = sample(m.train_tasks, rng());
      BoundsResult b = collectBounds(*env, policy, encoder, spec, m.meta_test, m.bounds, meta.z_dim,
                                     train, static_cast<std::uint64_t>(seed) + 31337, obs_select);
      std::printf("bounds (%.1f%% central range over %zu z, success %.3f):", m.bounds.percent,
                  b.samples.size(), b.success_rate);
      for (int k = 0; k < b.bounds.dim(); ++k)
        std::printf(" z%d in [%.4f, %.4f]", k, b.bounds.lower[k], b.bounds.upper[k]);
      std::printf("\n");
      if (!zcsv.empty()) writeZCsv(zcsv, b, names);
      if (write_bounds) {
        SkillMeta updated = meta;
        updated.bounds = b.bounds;
        saveArtifact(dir, updated, art.weights);
        std::printf("bounds written to %s\n", dir.c_str());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mlps_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
