// Rate-limited logging on the wall clock. roscpp's ROS_*_THROTTLE measure ros::Time: under
// /use_sim_time a lockstep sim_node moves that clock many times faster than the wall (so they
// hardly throttle) or not at all between goals (so they swallow everything after the first
// line). MLPS_WARN_THROTTLE_WALL(1.0, "fmt", ...) prints at most one line per second of wall
// time per call site, whatever the sim clock does; thread-safe.
#pragma once

#include <ros/console.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace mlps_sim {
namespace ros_conv {

// True (and `last_ns` moved to now) if `period` s of steady time passed since `last_ns`.
inline bool wallThrottle(std::atomic<std::int64_t>& last_ns, double period) {
  const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
  std::int64_t last = last_ns.load();
  const auto gap = static_cast<std::int64_t>(period * 1e9);
  if (last != std::numeric_limits<std::int64_t>::min() && now - last < gap) return false;
  return last_ns.compare_exchange_strong(last, now);
}

}  // namespace ros_conv
}  // namespace mlps_sim

#define MLPS_LOG_THROTTLE_WALL(period, level, ...)                       \
  do {                                                                   \
    static std::atomic<std::int64_t> mlps_throttle_last_{                \
        std::numeric_limits<std::int64_t>::min()};                       \
    if (::mlps_sim::ros_conv::wallThrottle(mlps_throttle_last_, period)) \
      ROS_LOG(level, ROSCONSOLE_DEFAULT_NAME, __VA_ARGS__);              \
  } while (false)
#define MLPS_INFO_THROTTLE_WALL(period, ...) \
  MLPS_LOG_THROTTLE_WALL(period, ::ros::console::levels::Info, __VA_ARGS__)
#define MLPS_WARN_THROTTLE_WALL(period, ...) \
  MLPS_LOG_THROTTLE_WALL(period, ::ros::console::levels::Warn, __VA_ARGS__)
#define MLPS_ERROR_THROTTLE_WALL(period, ...) \
  MLPS_LOG_THROTTLE_WALL(period, ::ros::console::levels::Error, __VA_ARGS__)
