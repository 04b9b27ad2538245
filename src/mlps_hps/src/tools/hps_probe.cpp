// hps_probe --config config/hps/<course>/<experiment>.yaml --skill K [--grid N] [--seed S]
//           [--call k:u0,u1 ...] [--skill-duration NAME=T ...]
// Replays the --call prefix (skill k with unit z u in [-1, 1]^d, in order) from the episode's
// reset, then runs skill K with every z of an N-per-dimension grid over [-1, 1]^d from the state
// the prefix reached, and prints each outcome and how many grid z passed a barrier
// (mlps_hps/skill_probe.h). Example: can the bridge skill pass barrier 1 of the 2-barrier course
// after the goal skill passed barrier 0 with z_unit (-0.5, 0)?
//   hps_probe --config config/hps/point_2b/learned.yaml --call 0:-0.5,0 --skill 1
// --skill-duration as in hps_eval: skill NAME's calls (prefix and grid) run up to T low-level
// steps, e.g. would a longer box call pass the barrier?
#include <iostream>
#include <sstream>
#include <string>

#include "mlps_hps/experiment.h"
#include "mlps_hps/policy_run.h"
#include "mlps_hps/skill_probe.h"
#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"

namespace {

mlps_hps::ProbeCall parseCall(const std::string& s) {
  const auto colon = s.find(':');
  mlps_hps::ProbeCall c;
  try {
    c.k = mlps_sim::parseNumber("--call", s.substr(0, colon), 0, 1000);
    if (colon != std::string::npos) {
      std::stringstream ss(s.substr(colon + 1));
      std::string v;
      while (std::getline(ss, v, ','))
        c.z_unit.push_back(mlps_sim::parseNumber("--call", v, -1.0, 1.0));
    }
  } catch (const mlps_sim::UsageError&) {
    throw mlps_sim::UsageError("--call '" + s +
                               "': expected k or k:u0,u1,... (skill index, unit z in [-1, 1])");
  }
  return c;
}

void printVec(const char* label, const std::vector<double>& v) {
  std::cout << ' ' << label;
  for (double x : v) std::cout << ' ' << x;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config;
  int skill = -1, grid = 5;
  unsigned long long seed = 12345;  // hps_eval's default
  std::vector<std::string> calls;
  std::vector<std::pair<std::string, int>> durations;
  mlps_sim::CommandLine cli("hps_probe",
                            "usage: hps_probe --config <experiment.yaml> --skill K >= 0 "
                            "[--grid N >= 1] [--seed S] [--call k:u0,u1 ...] "
                            "[--skill-duration NAME=T ...] [--set KEY=VALUE ...]");
  cli.text("--config", &config, /*required=*/true);
  cli.number("--skill", &skill, 0, 1000, /*required=*/true);
  cli.number("--grid", &grid, 1, 1000);
  cli.number("--seed", &seed);
  cli.texts("--call", &calls);
  cli.each("--skill-duration", [&durations](const std::string& v) {
    durations.push_back(mlps_hps::parseSkillDuration(v));
  });
  std::vector<std::string> overrides;  // --set as in hps_train
  cli.texts("--set", &overrides);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  std::vector<mlps_hps::ProbeCall> prefix;
  try {
    for (const auto& c : calls) prefix.push_back(parseCall(c));
  } catch (const mlps_sim::UsageError& e) {
    std::cerr << "hps_probe: " << e.what() << "\n" << cli.usage() << "\n";
    return 2;
  }
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  try {
    mlps_hps::ExperimentRun run = mlps_hps::openExperiment(
        mlps_hps::withSkillDurations(mlps_hps::loadExperiment(config, overrides), durations));
    auto& tp = run.tpamdp;
    const mlps_hps::ProbeResult r = mlps_hps::probeSkill(*tp, run.task, seed, prefix, skill, grid);
    for (const auto& [name, steps] : durations)
      std::cout << "skill_duration_" << name << " " << steps << "\n";
    std::cout << "prefix " << prefix.size() << " calls, barriers " << r.barriers_before;
    printVec("state", r.after_prefix.state);
    std::cout << "\n";
    for (const auto& p : r.points) {
      std::cout << "skill " << tp->skills().info(skill).name;
      printVec("z_unit", p.z_unit);
      printVec("z", p.step.z);
      std::cout << " barriers " << p.step.subtasks_completed << " low_steps " << p.step.low_steps
                << " reason " << (p.step.reason.empty() ? "-" : p.step.reason);
      printVec("state", p.step.state);
      std::cout << "\n";
    }
    std::cout << "passed " << r.advanced << " of " << r.points.size() << "\n";
  } catch (const std::exception& ex) {
    std::cerr << "hps_probe: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
