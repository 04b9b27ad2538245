// What hps_node reports on /diagnostics, without ROS: counts of its solves (solved, not solved,
// preempted, error), the last one's reason, return, decisions and duration, and the level.
// The status type and levels are mlps_skills' (runtime/call_stats.h), as skill_server's.
#pragma once

#include <cstdint>
#include <string>

#include "mlps_skills/runtime/call_stats.h"

namespace mlps_hps {

class SolveStats {
 public:
  // One solve that ended: `reason` is SolveResult.reason (success, the episode's end reason,
  // max_decisions, preempted, error).
  void record(bool success, const std::string& reason, double total_return, int decisions,
              double duration_s);

  std::uint64_t solves() const { return solves_; }
  // ERROR when the last solve ended with reason "error" (no observation, a reset or a skill
  // call that gave nothing); otherwise OK (solved or not: the policy's result, not a fault).
  mlps_skills::HealthLevel level() const;
  // Level, message and key/values: solves, solved, not solved, preempted, errors, last
  // outcome (solved / not solved), last reason, last return, last decisions, last duration (s).
  mlps_skills::CallStatus status() const;

 private:
  std::uint64_t solves_ = 0, solved_ = 0, preempted_ = 0, errors_ = 0;
  bool last_success_ = false;
  std::string last_reason_;
  double last_return_ = 0.0, last_duration_s_ = 0.0;
  int last_decisions_ = 0;
};

}  // namespace mlps_hps
