// hps_probe --config config/hps/<experiment>.yaml --skill K [--grid N] [--seed S]
//           [--call k:u0,u1 ...]
// Replays the --call prefix (skill k with unit z u in [-1, 1]^d, in order) from the episode's
// reset, then runs skill K with every z of an N-per-dimension grid over [-1, 1]^d from the state
// the prefix reached, and prints each outcome and how many grid z passed a barrier
// (mlps_hps/skill_probe.h). Example: can the bridge skill pass barrier 1 of the 2-barrier course
// after the goal skill passed barrier 0 with z_unit (-0.5, 0)?
//   hps_probe --config config/hps/point_course_2b_learned.yaml --call 0:-0.5,0 --skill 1
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "mlps_hps/experiment.h"
#include "mlps_hps/skill_probe.h"
#include "mlps_skills/threads.h"

namespace {

mlps_hps::ProbeCall parseCall(const std::string& s) {
  const auto colon = s.find(':');
  mlps_hps::ProbeCall c;
  try {
    c.k = std::stoi(s.substr(0, colon));
    if (colon != std::string::npos) {
      std::stringstream ss(s.substr(colon + 1));
      std::string v;
      while (std::getline(ss, v, ','))
        if (!v.empty()) c.z_unit.push_back(std::stod(v));
    }
  } catch (const std::exception&) {
    throw std::invalid_argument("--call '" + s + "': expected k or k:u0,u1,... (numbers)");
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
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--config" && i + 1 < argc)
      config = argv[++i];
    else if (a == "--skill" && i + 1 < argc)
      skill = std::atoi(argv[++i]);
    else if (a == "--grid" && i + 1 < argc)
      grid = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--call" && i + 1 < argc)
      calls.push_back(argv[++i]);
    else {
      config.clear();
      break;
    }
  }
  if (config.empty() || skill < 0) {
    std::cerr << "usage: hps_probe --config <experiment.yaml> --skill K [--grid N] [--seed S] "
                 "[--call k:u0,u1 ...]\n";
    return 2;
  }
  mlps_skills::configureComputeProcess();  // one compute thread per process (DESIGN.md)
  try {
    mlps_hps::ExperimentRun run = mlps_hps::openExperiment(config);
    auto& tp = run.tpamdp;
    std::vector<mlps_hps::ProbeCall> prefix;
    for (const auto& c : calls) prefix.push_back(parseCall(c));
    const mlps_hps::ProbeResult r = mlps_hps::probeSkill(*tp, run.task, seed, prefix, skill, grid);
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
