// mlps_make_artifact: writes a synthetic skill artifact (synthetic_artifact.h) for the observation
// layout of a sim config, so the serving path can be tested without a training run:
//   mlps_make_artifact --sim-config config/sim/point_goal.yaml --out DIR [--name N] [--z-dim 2]
//     [--bias 0.5,0] [--gain 1] [--duration 100] [--hidden 0] [--layers 1]
// action[i] = tanh(bias[i] + gain * z[i % z_dim]) whatever the observation.
#include <cstdio>
#include <sstream>
#include <string>

#include "mlps_sim/sim_config.h"
#include "mlps_skills/artifacts/synthetic_artifact.h"

namespace {

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string sim_config, out;
  mlps_skills::SyntheticArtifactSpec spec;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--sim-config")
        sim_config = value();
      else if (a == "--out")
        out = value();
      else if (a == "--name")
        spec.name = value();
      else if (a == "--z-dim")
        spec.z_dim = std::stoi(value());
      else if (a == "--bias")
        spec.action_bias = numbers(value());
      else if (a == "--gain")
        spec.z_gain = std::stod(value());
      else if (a == "--duration")
        spec.duration = std::stoi(value());
      else if (a == "--hidden")
        spec.padding_hidden = std::stoi(value());
      else if (a == "--layers")
        spec.hidden_layers = std::stoi(value());
      else
        throw std::invalid_argument("unknown option '" + a + "'");
    }
    if (sim_config.empty() || out.empty())
      throw std::invalid_argument("--sim-config and --out are required");
    const auto cfg = mlps_sim::loadSimConfigFile(sim_config);
    auto env = mlps_sim::makeSimEnv(cfg);
    env->reset(mlps_sim::initialTaskParams(cfg, env->family()), 0);
    spec.robot = cfg.robot;
    spec.family = cfg.family;
    spec.layout = env->layout();
    spec.action_dim = env->actionDim();
    mlps_skills::writeSyntheticArtifact(out, spec);
    std::printf("wrote %s (%s x %s, z_dim %d, action_dim %d)\n", out.c_str(), cfg.robot.c_str(),
                cfg.family.c_str(), spec.z_dim, spec.action_dim);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mlps_make_artifact: %s\n", e.what());
    return 1;
  }
  return 0;
}
