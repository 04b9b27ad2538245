// The memory check of the replay: MultiTaskReplay allocates every task's ring up front
// (capacity x transition size, zero-filled), so `replay_capacity` near its allowed maximum
// (10^8) asks for ~7 GB per task. The trainers call checkReplayMemory before allocating and
// refuse, naming replay_capacity, the bytes needed and the bytes available, instead of dying in
// bad_alloc or the OOM killer partway.
#pragma once

#include <cstdint>
#include <functional>

namespace mlps_skills {

// Bytes one stored transition takes: obs and next_obs (obs_dim floats each), action, reward
// (floats) and done (a byte).
std::uint64_t replayTransitionBytes(int obs_dim, int action_dim);
// Bytes of the rings of a MultiTaskReplay(num_tasks, obs_dim, action_dim, rl_capacity,
// encoder_capacity): num_tasks x (rl_capacity + encoder_capacity) x replayTransitionBytes.
std::uint64_t replayBytes(int num_tasks, int obs_dim, int action_dim, std::int64_t rl_capacity,
                          std::int64_t encoder_capacity);

// Memory that can still be allocated: /proc/meminfo's MemAvailable, else
// sysconf(_SC_AVPHYS_PAGES) x page size; 0 when neither is known (the check is then skipped).
std::uint64_t availableMemoryBytes();

// Throws mlps_sim::ConfigError naming mlps.replay_capacity (its value), the bytes the replay
// needs (and how they add up) and the bytes available, when needed > available.
void checkReplayMemory(int num_tasks, int obs_dim, int action_dim, std::int64_t rl_capacity,
                       std::int64_t encoder_capacity);

namespace detail {
// Test hook: when set, replaces availableMemoryBytes() in checkReplayMemory.
std::function<std::uint64_t()>& availableMemoryHook();
}  // namespace detail

}  // namespace mlps_skills
