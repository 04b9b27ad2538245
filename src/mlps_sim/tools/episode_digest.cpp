// Prints one digest per registered robot x task family of 400 seeded random-action steps (with
// resets): observations and rewards, bit for bit. Two builds that print the same lines simulate
// every scene identically; used to show that a simulator change is physics-neutral.
//   episode_digest [steps]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "mlps_sim/env.h"

namespace {

std::uint64_t mix(std::uint64_t h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (h ^ bits) * 1099511628211ULL;  // FNV-1a over 64-bit words
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 400;
  for (const auto& robot : mlps_sim::robotRegistry().names()) {
    for (const auto& family : mlps_sim::taskFamilyRegistry().names()) {
      auto env = mlps_sim::makeEnv(robot, mlps_sim::ConfigReader::fromString("{}", "robot"), family,
                                   mlps_sim::ConfigReader::fromString("{}", "family"));
      std::mt19937_64 rng(5);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::uint64_t h = 1469598103934665603ULL;
      env->resetSampled(5);
      std::vector<double> a(env->actionDim());
      for (int t = 0; t < steps; ++t) {
        if (env->done()) env->resetSampled(100 + t);
        for (auto& x : a) x = u(rng);
        h = mix(h, env->step(a).reward);
        for (double o : env->observation()) h = mix(h, o);
      }
      std::printf("%s x %s %016llx\n", robot.c_str(), family.c_str(),
                  static_cast<unsigned long long>(h));
    }
  }
  return 0;
}
