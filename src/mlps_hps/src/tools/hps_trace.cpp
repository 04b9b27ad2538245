// hps_trace --config config/hps/<course>/<experiment>.yaml --artifact <dir> --out <trace.csv>
// [--seed S]
//           [--geometry <layout.csv>] [--explore] [--skill-duration NAME=T ...]
//           [--set KEY=VALUE ...]
// Runs a trained policy for one episode (deterministic unless --explore; seed S as the first
// episode of hps_eval --seed S) and writes one row per low-level step (mlps_hps/episode_trace.h);
// --geometry also writes the task's layout. Draw both with scripts/plot_course.py. Prints the
// episode's result and one line per call: the barrier it starts at (and its family, for a course),
// skill, z, steps, reward, barriers passed after it, the env's reason and the critic's Q of every
// skill at that state (HPS and P-DQN; for HPS also pi_d's probability). --skill-duration as in
// hps_eval: the same policy with skill NAME's calls of up to T low-level steps; --set as in
// hps_train.
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mlps_hps/episode_trace.h"
#include "mlps_hps/policy_run.h"
#include "mlps_hps/trainer.h"
#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"

namespace {

std::ofstream openOut(const std::string& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write '" + file + "'");
  return out;
}

// The family of each barrier of a corridor task, in order (empty for other tasks).
std::vector<std::string> barrierFamilies(const std::vector<mlps_hps::GeometryRow>& layout) {
  std::vector<std::string> families;
  for (const auto& g : layout) {
    if (g.kind != "segment" || g.barrier < 0) continue;
    if (g.barrier >= static_cast<int>(families.size())) families.resize(g.barrier + 1);
    families[g.barrier] = g.name;
  }
  return families;
}

// " pi_d goal 0.01 ... q goal 312.4 ...": the discrete policy's probabilities and the critic's
// values of every skill at the call's state (nothing for an agent that does not report them; no
// pi_d for one without a discrete distribution, P-DQN).
void printSkillValues(const std::vector<mlps_hps::SkillValue>& values,
                      const mlps_skills::SkillLibrary& skills) {
  if (values.empty()) return;
  if (!std::isnan(values.front().prob)) {
    std::cout << " pi_d";
    for (int k = 0; k < static_cast<int>(values.size()); ++k)
      std::cout << ' ' << skills.info(k).name << ' ' << values[k].prob;
  }
  std::cout << " q";
  for (int k = 0; k < static_cast<int>(values.size()); ++k)
    std::cout << ' ' << skills.info(k).name << ' ' << values[k].q;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config, artifact, out_file, geometry;
  unsigned long long seed = 12345;  // hps_eval's default
  bool explore = false;
  mlps_hps::RunOverrides overrides;
  mlps_sim::CommandLine cli("hps_trace",
                            "usage: hps_trace --config <experiment.yaml> --artifact <dir> "
                            "--out <trace.csv> [--seed S] [--geometry <layout.csv>] [--explore] "
                            "[--skill-duration NAME=T ...] [--set KEY=VALUE ...]");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--artifact", &artifact, /*required=*/true);
  cli.text("--out", &out_file, /*required=*/true);
  cli.text("--geometry", &geometry);
  cli.number("--seed", &seed);
  cli.flag("--explore", &explore);
  cli.each("--skill-duration", [&overrides](const std::string& v) {
    overrides.skill_durations.push_back(mlps_hps::parseSkillDuration(v));
  });
  cli.texts("--set", &overrides.set);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  try {
    mlps_hps::PolicyRun p = mlps_hps::openPolicyRun(config, artifact, overrides);
    auto& tp = p.run.tpamdp;
    mlps_hps::EpisodeTrace t = mlps_hps::traceEpisode(*tp, *p.agent, p.run.task, seed, explore);
    {
      std::ofstream out = openOut(out_file);
      mlps_hps::writeTraceCsv(out, t, tp->skills().maxZDim());
    }
    // The scene of this task (the episode's reset compiled it; it does not change in-episode).
    const std::vector<mlps_hps::GeometryRow> layout = mlps_hps::sceneGeometry(tp->env());
    if (!geometry.empty()) {
      std::ofstream out = openOut(geometry);
      mlps_hps::writeGeometryCsv(out, layout);
    }
    const std::vector<std::string> families = barrierFamilies(layout);
    std::cout << "steps " << t.rows.size() << "\ndecisions " << t.calls.size() << "\nreturn "
              << t.ret << "\nsuccess " << (t.success ? 1 : 0) << "\nreason " << t.reason << "\n";
    for (const auto& [name, steps] : overrides.skill_durations)
      std::cout << "skill_duration_" << name << " " << steps << "\n";
    if (!families.empty()) {
      std::cout << "barrier_families";
      for (const auto& f : families) std::cout << ' ' << f;
      std::cout << "\n";
    }
    int passed = 0;  // barriers passed before the call: the one it starts at
    for (std::size_t i = 0; i < t.calls.size(); ++i) {
      const auto& c = t.calls[i];
      std::cout << "call " << i << " at_barrier " << passed;
      if (passed < static_cast<int>(families.size())) std::cout << " (" << families[passed] << ")";
      std::cout << " skill " << tp->skills().info(c.k).name << " z";
      for (double v : c.step.z) std::cout << ' ' << v;
      std::cout << " low_steps " << c.step.low_steps << " reward " << c.step.reward << " barriers "
                << c.step.subtasks_completed << " reason "
                << (c.step.reason.empty() ? "-" : c.step.reason);
      printSkillValues(c.values, tp->skills());
      std::cout << "\n";
      passed = c.step.subtasks_completed;
    }
  } catch (const std::exception& ex) {
    std::cerr << "hps_trace: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
