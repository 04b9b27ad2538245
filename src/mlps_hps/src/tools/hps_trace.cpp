// hps_trace --config config/hps/<experiment>.yaml --artifact <dir> --out <trace.csv> [--seed S]
//           [--geometry <layout.csv>] [--explore]
// Runs a trained policy for one episode (deterministic unless --explore; seed S as the first
// episode of hps_eval --seed S) and writes one row per low-level step (mlps_hps/episode_trace.h);
// --geometry also writes the task's layout. Draw both with scripts/plot_course.py.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "mlps_hps/artifact.h"
#include "mlps_hps/episode_trace.h"
#include "mlps_hps/experiment.h"
#include "mlps_hps/trainer.h"
#include "mlps_skills/threads.h"

namespace {

std::ofstream openOut(const std::string& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write '" + file + "'");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config, artifact, out_file, geometry;
  unsigned long long seed = 12345;  // hps_eval's default
  bool explore = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--config" && i + 1 < argc)
      config = argv[++i];
    else if (a == "--artifact" && i + 1 < argc)
      artifact = argv[++i];
    else if (a == "--out" && i + 1 < argc)
      out_file = argv[++i];
    else if (a == "--geometry" && i + 1 < argc)
      geometry = argv[++i];
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--explore")
      explore = true;
    else {
      config.clear();
      break;
    }
  }
  if (config.empty() || artifact.empty() || out_file.empty()) {
    std::cerr << "usage: hps_trace --config <experiment.yaml> --artifact <dir> --out <trace.csv> "
                 "[--seed S] [--geometry <layout.csv>] [--explore]\n";
    return 2;
  }
  mlps_skills::configureComputeProcess();  // one compute thread per process (DESIGN.md)
  try {
    mlps_hps::ExperimentRun run = mlps_hps::openExperiment(config);
    auto agent = mlps_hps::loadArtifact(artifact, run);
    auto& tp = run.tpamdp;
    mlps_hps::EpisodeTrace t = mlps_hps::traceEpisode(*tp, *agent, run.task, seed, explore);
    {
      std::ofstream out = openOut(out_file);
      mlps_hps::writeTraceCsv(out, t, tp->skills().maxZDim());
    }
    if (!geometry.empty()) {
      // The scene of this task (the episode's reset compiled it; it does not change in-episode).
      std::ofstream out = openOut(geometry);
      mlps_hps::writeGeometryCsv(out, mlps_hps::sceneGeometry(tp->env()));
    }
    std::cout << "steps " << t.rows.size() << "\ndecisions " << t.calls.size() << "\nreturn "
              << t.ret << "\nsuccess " << (t.success ? 1 : 0) << "\nreason " << t.reason << "\n";
    for (std::size_t i = 0; i < t.calls.size(); ++i) {
      const auto& c = t.calls[i];
      std::cout << "call " << i << " skill " << tp->skills().info(c.k).name << " z";
      for (double v : c.step.z) std::cout << ' ' << v;
      std::cout << " low_steps " << c.step.low_steps << " reward " << c.step.reward << " barriers "
                << c.step.subtasks_completed << "\n";
    }
  } catch (const std::exception& ex) {
    std::cerr << "hps_trace: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
