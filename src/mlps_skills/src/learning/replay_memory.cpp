#include "mlps_skills/learning/replay_memory.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mlps_sim/config_reader.h"

namespace mlps_skills {

std::uint64_t replayTransitionBytes(int obs_dim, int action_dim) {
  return sizeof(float) * (2 * static_cast<std::uint64_t>(obs_dim) + action_dim + 1) + 1;
}

std::uint64_t replayBytes(int num_tasks, int obs_dim, int action_dim, std::int64_t rl_capacity,
                          std::int64_t encoder_capacity) {
  return static_cast<std::uint64_t>(num_tasks) *
         static_cast<std::uint64_t>(rl_capacity + encoder_capacity) *
         replayTransitionBytes(obs_dim, action_dim);
}

std::uint64_t availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kb * 1024;
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<std::uint64_t>(pages) * page;
  return 0;
}

std::function<std::uint64_t()>& detail::availableMemoryHook() {
  static std::function<std::uint64_t()> hook;
  return hook;
}

void checkReplayMemory(int num_tasks, int obs_dim, int action_dim, std::int64_t rl_capacity,
                       std::int64_t encoder_capacity) {
  const std::uint64_t available =
      detail::availableMemoryHook() ? detail::availableMemoryHook()() : availableMemoryBytes();
  if (available == 0) return;  // unknown: nothing to compare against
  const std::uint64_t needed =
      replayBytes(num_tasks, obs_dim, action_dim, rl_capacity, encoder_capacity);
  if (needed <= available) return;
  std::ostringstream s;
  s << "config key 'mlps.replay_capacity': value '" << rl_capacity << "' needs " << needed
    << " bytes of replay (" << num_tasks << " train_tasks x (" << rl_capacity << " + "
    << encoder_capacity << " encoder) transitions x " << replayTransitionBytes(obs_dim, action_dim)
    << " bytes, allocated up front) but only " << available
    << " bytes of memory are available (MemAvailable); lower replay_capacity (at most "
    << available /
           (static_cast<std::uint64_t>(num_tasks) * replayTransitionBytes(obs_dim, action_dim))
    << " here, less what the rest of the run needs) or train_tasks";
  throw mlps_sim::ConfigError(s.str());
}

}  // namespace mlps_skills
