#include "mlps_skills/learning/train_run.h"

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mlps_sim/common/progress.h"
#include "mlps_sim/common/threads.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/learning/bounds.h"
#include "mlps_skills/learning/checkpoint_swap.h"
#include "mlps_skills/learning/meta_test.h"
#include "mlps_skills/learning/mlps_trainer.h"
#include "mlps_skills/learning/run_dir.h"

namespace mlps_skills {

namespace fs = std::filesystem;

namespace {

const char* kCsvHeader =
    "iteration,env_steps,train_steps,collect_return,collect_success,q_loss,v_loss,policy_loss,"
    "log_pi,q_mean,encoder_loss,kl,nce,smooth,dtw_active,z_norm,z_var,meta_return,meta_success,"
    "seconds,bc_loss,bc_kept";

// Keeps the header and the first `rows` data rows (a resumed run rewrites the rest).
void truncateCsv(const std::string& path, long rows) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l) && static_cast<long>(lines.size()) < rows + 1) lines.push_back(l);
  std::ofstream out(path, std::ios::trunc);
  if (lines.empty()) lines.push_back(kCsvHeader);
  for (const auto& s : lines) out << s << "\n";
}

// The run's training wall time so far: the `seconds` column of metrics.csv, which a resumed run
// keeps for the iterations before the resume, so the sum spans every session of the run.
double csvWallSeconds(const std::string& path) {
  std::ifstream in(path);
  std::string line, cell;
  if (!std::getline(in, line)) return 0.0;
  int column = -1;
  std::istringstream header(line);
  for (int i = 0; std::getline(header, cell, ','); ++i)
    if (cell == "seconds") column = i;
  double total = 0.0;
  while (column >= 0 && std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i) {
      if (i == column) {
        total += std::strtod(cell.c_str(), nullptr);
        break;
      }
    }
  }
  return total;
}

std::string progressText(const IterationMetrics& im, int total, double elapsed, int done_here,
                         double success) {
  const double eta = done_here > 0 ? elapsed / done_here * (total - im.iteration) : 0.0;
  char b[160];
  std::snprintf(b, sizeof b,
                "%d/%d  elapsed %s  eta %s  collect return %.1f  meta-test success %.2f",
                im.iteration, total, mlps_sim::formatDuration(elapsed).c_str(),
                mlps_sim::formatDuration(eta).c_str(), im.collect_return, success);
  return b;
}

// Bounds: repeated meta-tests over every training task (own generators: the training's random
// state is untouched, so writing an artifact mid-run keeps a resumed run identical).
BoundsResult trainerBounds(MlpsTrainer& trainer) {
  const MlpsConfig& m = trainer.config().mlps;
  return collectBounds(trainer.env(), trainer.policy(), trainer.encoder(), trainer.contextSpec(),
                       m.meta_test, m.bounds, trainer.zDim(), trainer.trainTasks(), m.seed + 31337,
                       trainer.policyIndices());
}

void saveTrainerArtifact(MlpsTrainer& trainer, const BoundsResult& b,
                         std::map<std::string, double> metrics, const std::string& dir) {
  SkillMeta meta = trainerArtifactMeta(trainer);
  meta.bounds = b.bounds;
  meta.provenance.steps = static_cast<uint64_t>(trainer.envSteps());
  metrics["bounds_success"] = b.success_rate;
  metrics["train_steps"] = static_cast<double>(trainer.trainSteps());
  meta.provenance.metrics = std::move(metrics);
  saveArtifact(dir, meta, trainer.exportWeights());
}

// The best periodic meta-test so far (success, then return). A resumed run reads it back from the
// best artifact's provenance.
struct BestMetaTest {
  bool valid = false;
  double success = 0, ret = 0;

  bool improvedBy(const MetaTestResult& r) const {
    return !valid || r.success_rate > success || (r.success_rate == success && r.mean_return > ret);
  }
  static BestMetaTest read(const std::string& dir) {
    BestMetaTest best;
    if (!fs::exists(dir + "/skill.yaml")) return best;
    const Artifact best_artifact = loadArtifact(dir);
    const auto& metrics = best_artifact.meta.provenance.metrics;
    const auto s = metrics.find("meta_test_success"), r = metrics.find("meta_test_return");
    if (s == metrics.end() || r == metrics.end()) return best;
    best.valid = true;
    best.success = s->second;
    best.ret = r->second;
    return best;
  }
};

// What a run writes into --out: a fresh start refuses a directory holding any of them.
const std::vector<std::string> kRunOutputs = {
    "metrics.csv",     "config_effective.yaml", "z_collected.csv", "checkpoint",
    "checkpoint.prev", "checkpoint.old",        "skill",           "skill_best"};

// Cleans what killed saves left, then checks the start the options ask for: a resume needs a
// complete checkpoint (returned), a fresh start an --out without a run unless overwrite.
FoundCheckpoint prepareRunDir(const TrainRunOptions& opt, const std::string& ckpt) {
  if (opt.resume && opt.overwrite)
    throw std::invalid_argument("--resume and --overwrite exclude each other");
  if (opt.resume && !opt.resume_from.empty())
    throw std::invalid_argument("--resume and --resume-from exclude each other");
  if (!opt.resume_from.empty() &&
      !isCompleteCheckpoint(opt.resume_from, MlpsTrainer::restartFiles()))
    throw std::runtime_error("--resume-from: '" + opt.resume_from +
                             "' is not a restart point (needs nets.pt and state.yaml)");
  std::vector<std::string> log = cleanStaleTemporaries(opt.out_dir, {"skill", "skill_best"});
  FoundCheckpoint found;
  if (opt.resume) {
    found = findCheckpoint(ckpt, MlpsTrainer::checkpointFiles());
    if (found.dir.empty())
      throw std::runtime_error("--resume: no checkpoint to resume in '" + opt.out_dir +
                               "' (no complete checkpoint/ or checkpoint.prev/); check --out, or "
                               "start a new run without --resume");
    if (!found.note.empty()) log.push_back(found.note);
  } else {
    for (auto& l : claimRunDir(opt.out_dir, kRunOutputs, opt.overwrite, "mlps_train"))
      log.push_back(std::move(l));
  }
  fs::create_directories(opt.out_dir);  // only now: a refused --out is left as it was
  for (const auto& l : log) std::fprintf(stderr, "mlps_train: %s\n", l.c_str());
  return found;
}

// The restart point: the trainer's restart files with the metrics so far and the best skill,
// replaced crash-safely as a checkpoint is.
void saveRestartPoint(const MlpsTrainer& trainer, const std::string& dir, const std::string& csv,
                      const std::string& best_dir, long rows) {
  const std::string tmp = stageCheckpoint(dir);
  trainer.writeRestartFiles(tmp, rows);
  fs::copy_file(csv, fs::path(tmp) / "metrics.csv");
  if (fs::exists(fs::path(best_dir) / "skill.yaml"))
    fs::copy(best_dir, fs::path(tmp) / "skill_best", fs::copy_options::recursive);
  commitCheckpoint(tmp, dir, MlpsTrainer::restartFiles());
}

// A run started from a restart point: the trainer's state, the metrics rows and the best skill.
long startFromRestartPoint(MlpsTrainer& trainer, const std::string& from, const std::string& csv,
                           const std::string& best_dir) {
  const long rows = trainer.loadRestartPoint(from);
  const fs::path from_csv = fs::path(from) / "metrics.csv";
  if (fs::exists(from_csv)) {
    fs::copy_file(from_csv, csv, fs::copy_options::overwrite_existing);
    truncateCsv(csv, rows);
  } else {
    std::ofstream(csv, std::ios::trunc) << kCsvHeader << "\n";
  }
  const fs::path from_best = fs::path(from) / "skill_best";
  if (fs::exists(from_best / "skill.yaml"))
    fs::copy(from_best, best_dir, fs::copy_options::recursive);
  std::fprintf(
      stderr,
      "mlps_train: started at iteration %d from the restart point '%s' (replay refilled "
      "with %ld env steps of the restored policy; not bit-identical to the original run)\n",
      trainer.iteration(), from.c_str(), trainer.refillSteps());
  return rows;
}

}  // namespace

std::string gitCommit() {
  std::string out;
  if (FILE* p = popen("git rev-parse HEAD 2>/dev/null", "r")) {
    char buf[128];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

SkillMeta trainerArtifactMeta(const MlpsTrainer& trainer) {
  const SkillTrainConfig& cfg = trainer.config();
  const MlpsConfig& m = cfg.mlps;
  SkillMeta meta;
  meta.name = cfg.name;
  meta.robot = cfg.robot;
  meta.family = cfg.family;
  meta.kind = m.latent_dim > 0 ? "parameterized" : "discrete";
  meta.z_dim = m.latent_dim;
  meta.action_dim = trainer.actDim();
  meta.duration = cfg.duration > 0 ? cfg.duration : trainer.horizon();
  trainer.describeInputs(meta);
  meta.hyperparameters = YAML::Clone(cfg.mlps_node);
  // The env sections too, so mlps_eval rebuilds the same environment from the artifact alone.
  meta.hyperparameters["env"]["robot_config"] = YAML::Clone(cfg.robot_config);
  meta.hyperparameters["env"]["family_config"] = YAML::Clone(cfg.family_config);
  meta.provenance.git_commit = gitCommit();
  meta.provenance.seed = m.seed;
  meta.provenance.blas_core = mlps_sim::blasCoreName();
  return meta;
}

TrainRunResult runTraining(const SkillTrainConfig& cfg, const TrainRunOptions& opt) {
  mlps_sim::configureComputeProcess();
  const std::string csv = opt.out_dir + "/metrics.csv";
  const std::string ckpt = opt.out_dir + "/checkpoint";
  const FoundCheckpoint found = prepareRunDir(opt, ckpt);
  const MlpsConfig& m = cfg.mlps;
  MlpsTrainer trainer(cfg);
  const std::string best_dir = opt.out_dir + "/skill_best";
  long rows = 0;
  if (!opt.resume_from.empty()) {
    rows = startFromRestartPoint(trainer, opt.resume_from, csv, best_dir);
  } else if (opt.resume) {
    rows = trainer.loadCheckpoint(found.dir);
    truncateCsv(csv, rows);
    std::fprintf(stderr, "mlps_train: resumed at iteration %d from '%s'\n", trainer.iteration(),
                 found.dir.c_str());
  } else {
    trainer.initialize();
    std::ofstream(csv, std::ios::trunc) << kCsvHeader << "\n";
    const DemonstrationSummary& d = trainer.demonstrations();
    if (d.episodes > 0) {
      // Kept in the run dir: a resumed run does not replay them, and the budget counts them.
      std::ofstream(opt.out_dir + "/demonstrations.txt")
          << "episodes " << d.episodes << "\nenv_steps " << d.env_steps << "\nsuccess " << d.success
          << "\nmean_return " << d.mean_return << "\n";
      std::fprintf(stderr,
                   "mlps_train: %d scripted demonstrations in the RL replay (%ld env steps, "
                   "success %.2f, mean return %.1f)\n",
                   d.episodes, d.env_steps, d.success, d.mean_return);
    }
  }
  {
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "robot" << YAML::Value << cfg.robot << YAML::Key << "family"
      << YAML::Value << cfg.family << YAML::Key << "robot_config" << YAML::Value << cfg.robot_config
      << YAML::Key << "family_config" << YAML::Value << cfg.family_config << YAML::Key << "mlps"
      << YAML::Value << cfg.mlps_node << YAML::EndMap;
    std::ofstream(opt.out_dir + "/config_effective.yaml") << e.c_str() << "\n";
  }
  const auto test_tasks = m.meta_test.tasks > 0
                              ? trainer.sampleTasks(m.meta_test.tasks, m.seed + 1000003)
                              : trainer.trainTasks();
  // Meta-test success swings by 0.3-0.6 between evaluations late in a run (gather_one_coin), so
  // the best evaluated skill is kept beside the last one, as hps_train keeps artifact_best.
  BestMetaTest best = rows > 0 ? BestMetaTest::read(best_dir) : BestMetaTest{};
  if (rows == 0) fs::remove_all(best_dir);
  TrainRunResult res;
  const auto t0 = std::chrono::steady_clock::now();
  int done_here = 0;
  double last_success = 0;
  mlps_sim::ProgressReporter bar(opt.progress ? stderr : nullptr);
  while (!trainer.finished()) {
    if (opt.stop_after >= 0 && done_here >= opt.stop_after) break;
    IterationMetrics im = trainer.iterate();
    ++done_here;
    double meta_ret = NAN, meta_succ = NAN;
    const bool last = trainer.finished();
    if (m.meta_test.every > 0 && (im.iteration % m.meta_test.every == 0 || last)) {
      MetaTestResult r = trainer.metaTest(test_tasks, m.seed + 77 * im.iteration);
      meta_ret = r.mean_return;
      meta_succ = last_success = r.success_rate;
      if (opt.write_artifact && best.improvedBy(r)) {
        saveTrainerArtifact(trainer, trainerBounds(trainer),
                            {{"meta_test_success", r.success_rate},
                             {"meta_test_return", r.mean_return},
                             {"meta_test_tasks", static_cast<double>(test_tasks.size())},
                             {"iteration", static_cast<double>(im.iteration)},
                             {"wall_seconds", csvWallSeconds(csv) + im.seconds}},
                            best_dir);
        best = {true, r.success_rate, r.mean_return};
      }
    }
    std::ofstream f(csv, std::ios::app);
    f.precision(7);
    f << im.iteration << "," << im.env_steps << "," << im.train_steps << "," << im.collect_return
      << "," << im.collect_success << "," << im.sac.q_loss << "," << im.sac.v_loss << ","
      << im.sac.policy_loss << "," << im.sac.log_pi << "," << im.sac.q_mean << ","
      << im.sac.encoder_loss << "," << im.kl << "," << im.nce << "," << im.smooth << ","
      << (im.dtw_active ? 1 : 0) << "," << im.z_norm << "," << im.z_var << "," << meta_ret << ","
      << meta_succ << "," << im.seconds << "," << im.sac.bc_loss << "," << im.sac.bc_kept << "\n";
    f.close();
    ++rows;
    if ((m.checkpoint_every > 0 && im.iteration % m.checkpoint_every == 0) || last) {
      trainer.saveCheckpoint(ckpt, rows);
      if (!opt.restart_point.empty())
        saveRestartPoint(trainer, opt.restart_point, csv, best_dir, rows);
    }
    if (opt.progress) {
      double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      bar.update(m.iterations ? static_cast<double>(im.iteration) / m.iterations : 1.0,
                 progressText(im, m.iterations, el, done_here, last_success));
    }
  }
  bar.finish();
  res.iterations = trainer.iteration();
  res.completed = trainer.finished();
  if (!res.completed) return res;

  MetaTestResult final_mt = trainer.metaTest(test_tasks, m.seed + 4242);
  res.meta_test_success = final_mt.success_rate;
  res.meta_test_return = final_mt.mean_return;
  BoundsResult b = trainerBounds(trainer);
  writeZCsv(opt.out_dir + "/z_collected.csv", b, trainer.env().family().paramSpec().names);
  if (opt.progress)
    std::fprintf(stderr, "final meta-test: success %.3f, return %.2f; bounds over %zu z\n",
                 res.meta_test_success, res.meta_test_return, b.samples.size());
  if (!opt.write_artifact) return res;
  saveTrainerArtifact(trainer, b,
                      {{"meta_test_success", res.meta_test_success},
                       {"meta_test_return", res.meta_test_return},
                       {"iteration", static_cast<double>(trainer.iteration())},
                       {"wall_seconds", csvWallSeconds(csv)}},
                      opt.out_dir + "/skill");
  return res;
}

}  // namespace mlps_skills
