// dtw_cv --artifact DIR [--config config/skills/<skill>.yaml] [--tasks N] [--episodes M]
//        [--seed S] [--out pairs.csv] [--all-episodes]
// DTW vs the pointwise Euclidean distance as a trajectory distance (the paper's App., "DTW vs
// pointwise Euclidean"): N tasks of the skill's family (a 1-D hidden parameter: evenly spaced
// over the central 90% of its range, the paper's {-9, -4.5, 0, 4.5, 9} for ant-goal with N = 5;
// else sampled and sorted), the posterior z of a meta-test on each, then M successful rollouts
// per task with stochastic actions (up to 20 M tries; --all-episodes: M rollouts, successful or
// not); the distance of every same-task pair and every neighbour-task pair over the DTW dims, under
// DTW (the smoothness loss's dtw_length / dtw_normalization) and under the pointwise distance (both
// resampled to one length, mean per-step distance). Prints `CV <same|neighbour> <dtw|euclidean>
// <value>` (std / mean over those pairs). --config: the env and the DTW settings from the
// training config (the encoder and meta-test always from the artifact, which its weights match);
// without it, both from the artifact's hyperparameters.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"
#include "mlps_skills/analysis/distance_cv.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/artifacts/artifact_tools.h"
#include "mlps_skills/learning/meta_test.h"
#include "mlps_skills/mlps_config.h"

using namespace mlps_skills;  // NOLINT: a tool's main file

namespace {

double mean(const std::vector<TrajectoryPair>& pairs, bool same, bool use_dtw) {
  double s = 0;
  int n = 0;
  for (const auto& p : pairs) {
    if (p.same_task != same) continue;
    s += use_dtw ? p.dtw : p.euclidean;
    ++n;
  }
  return n ? s / n : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  mlps_sim::configureComputeProcess();
  std::string dir, config, out;
  int n_tasks = 5, episodes = 5;
  bool all_episodes = false;
  long seed = 12345;
  mlps_sim::CommandLine cli(
      "dtw_cv",
      "usage: dtw_cv --artifact DIR [--config skill.yaml] [--tasks N >= 2] "
      "[--episodes M >= 2] [--seed S >= 0] [--out pairs.csv] [--all-episodes]");
  cli.text("--artifact", &dir, /*required=*/true);
  cli.text("--config", &config);
  cli.number("--tasks", &n_tasks, 2);
  cli.number("--episodes", &episodes, 2);
  cli.number("--seed", &seed, 0L);
  cli.text("--out", &out);
  cli.flag("--all-episodes", &all_episodes);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  try {
    Artifact art = loadArtifact(dir);
    const SkillMeta& meta = art.meta;
    if (meta.z_dim == 0)
      throw std::runtime_error("'" + dir + "' is a discrete skill: no z to infer");
    const MlpsConfig m = artifactMlpsConfig(meta);
    MlpsConfig dtw_cfg = m;
    std::unique_ptr<mlps_sim::Env> env;
    if (config.empty()) {
      env = makeArtifactEnv(meta);
    } else {
      SkillTrainConfig c = readSkillTrainConfig(config);
      if (c.robot != meta.robot || c.family != meta.family)
        throw std::runtime_error(config + " is " + c.robot + " x " + c.family +
                                 "; the artifact is " + meta.robot + " x " + meta.family);
      env = makeArtifactEnv(meta, c.robot_config, c.family_config);
      dtw_cfg = c.mlps;
    }
    EigenTanhGaussianPolicy policy(art.weights);
    const ArtifactEncoder enc = loadArtifactEncoder(art);
    const std::vector<int> obs_select = meta.policyIndices();

    // Tasks ordered along the hidden parameter, so that t and t + 1 are neighbours.
    const auto& ps = env->family().paramSpec();
    std::vector<mlps_sim::TaskParams> tasks;
    if (ps.dim() == 1) {
      const double w = ps.upper[0] - ps.lower[0];
      for (int i = 0; i < n_tasks; ++i)
        tasks.push_back({ps.lower[0] + 0.05 * w + 0.9 * w * i / (n_tasks - 1)});
    } else {
      mlps_sim::Rng r(static_cast<std::uint64_t>(seed));
      for (int i = 0; i < n_tasks; ++i) tasks.push_back(env->family().sample(r));
      std::sort(tasks.begin(), tasks.end());
    }
    const MetaTestResult mt = metaTest(*env, policy, enc.net.get(), enc.spec, m.meta_test, tasks,
                                       static_cast<std::uint64_t>(seed), obs_select);
    const std::vector<int> dims =
        meta.policyLayout().indices(dtw_cfg.dtw_dims);  // episodes hold the policy's inputs
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) + 1);
    std::vector<std::vector<Eigen::MatrixXd>> trajs(tasks.size());
    int successes = 0, rollouts = 0;
    for (size_t t = 0; t < tasks.size(); ++t) {
      const std::vector<float> z(mt.tasks[t].z.begin(), mt.tasks[t].z.end());
      int tries = 0, ok = 0;
      // The paper compares success trajectories: a failed one (stuck at the wall) is another shape.
      while (static_cast<int>(trajs[t].size()) < episodes &&
             tries < (all_episodes ? episodes : 20 * episodes)) {
        Episode ep = rollout(*env, tasks[t], rng(), policy, z, /*deterministic=*/false, rng,
                             env->horizon(), obs_select);
        ++tries;
        ok += ep.success ? 1 : 0;
        if (ep.success || all_episodes) trajs[t].push_back(ep.states(dims));
      }
      successes += ok;
      rollouts += tries;
      std::printf("task %zu %s=%.3f z=[", t, ps.names[0].c_str(), tasks[t][0]);
      for (size_t k = 0; k < mt.tasks[t].z.size(); ++k)
        std::printf("%s%.3f", k ? ", " : "", mt.tasks[t].z[k]);
      std::printf("] rollouts %d success %d kept %zu\n", tries, ok, trajs[t].size());
    }
    DistanceSettings ds;
    ds.length = dtw_cfg.dtw_length;
    ds.norm = dtw_cfg.dtw_normalization == "sum" ? DtwNormalization::Sum : DtwNormalization::Mean;
    const DistanceCvResult r = distanceCv(trajs, ds);
    int n_same = 0;
    for (const auto& p : r.pairs) n_same += p.same_task ? 1 : 0;
    std::printf(
        "rollouts %d (success %.3f), pairs same %d neighbour %d, dtw_length %d, "
        "dtw_normalization %s\n",
        rollouts, static_cast<double>(successes) / rollouts, n_same,
        static_cast<int>(r.pairs.size()) - n_same, ds.length, dtw_cfg.dtw_normalization.c_str());
    for (bool same : {true, false}) {
      const char* g = same ? "same" : "neighbour";
      std::printf("MEAN %s dtw %.6g\nMEAN %s euclidean %.6g\n", g, mean(r.pairs, same, true), g,
                  mean(r.pairs, same, false));
    }
    std::printf(
        "CV same dtw %.6g\nCV same euclidean %.6g\nCV neighbour dtw %.6g\n"
        "CV neighbour euclidean %.6g\n",
        r.same_dtw, r.same_euclidean, r.neighbour_dtw, r.neighbour_euclidean);
    if (!out.empty()) {
      std::ofstream f(out);
      if (!f) throw std::runtime_error("cannot write '" + out + "'");
      f << "task_a,episode_a,task_b,episode_b," << ps.names[0] << "_a," << ps.names[0]
        << "_b,pair,dtw,euclidean\n";
      for (const auto& p : r.pairs) {
        f << p.task_a << ',' << p.episode_a << ',' << p.task_b << ',' << p.episode_b << ','
          << tasks[p.task_a][0] << ',' << tasks[p.task_b][0] << ','
          << (p.same_task ? "same" : "neighbour") << ',' << p.dtw << ',' << p.euclidean << '\n';
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtw_cv: %s\n", e.what());
    return 1;
  }
  return 0;
}
