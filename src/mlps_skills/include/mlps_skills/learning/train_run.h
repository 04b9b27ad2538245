// The mlps_train run loop as a library function (the CLI and tests share it): progress bar with
// ETA on stderr, metrics.csv, periodic meta-test, checkpoints, the artifact skill_best at each
// new best periodic meta-test, and at the end the parameter bounds, z_collected.csv and the skill
// artifact.
#pragma once

#include <string>

#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/mlps_config.h"

namespace mlps_skills {

struct TrainRunOptions {
  std::string out_dir;
  // resume: continue from out_dir's checkpoint (refused if there is none). Otherwise a fresh
  // run, refused if out_dir holds one (metrics, checkpoint, skill, ...) unless overwrite, which
  // deletes it first. Either way temporaries of killed saves are removed first (logged).
  bool resume = false;
  bool overwrite = false;
  // restart_point: a directory the run also writes at every checkpoint: the checkpoint without
  // the replay, plus metrics.csv and skill_best (MlpsTrainer::writeRestartFiles), small enough to
  // commit. resume_from: start a new out_dir from such a restart point (a fresh machine going on
  // with a run whose checkpoint is lost); excludes resume.
  std::string restart_point;
  std::string resume_from;
  bool progress = true;        // progress bar on stderr
  int stop_after = -1;         // stop (as if killed) after this many iterations of this process
  bool write_artifact = true;  // skill and skill_best
};

struct TrainRunResult {
  int iterations = 0;
  double meta_test_success = 0, meta_test_return = 0;  // final meta-test
  bool completed = false;
};

TrainRunResult runTraining(const SkillTrainConfig& cfg, const TrainRunOptions& opt);

class MlpsTrainer;
// The metadata a trainer's policy ships with: names, kind, dims, duration, inputs, the effective
// hyperparameters with the env sections, commit and seed. Bounds, steps and metrics are the
// caller's.
SkillMeta trainerArtifactMeta(const MlpsTrainer& trainer);

// `git rev-parse HEAD` of the source tree, or "unknown".
std::string gitCommit();

}  // namespace mlps_skills
