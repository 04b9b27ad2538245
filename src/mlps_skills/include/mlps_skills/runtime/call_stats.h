// What skill_server reports about each skill on /diagnostics, without ROS: counts of the calls
// per outcome, the last call's outcome, message and duration, and the rule that turns them into
// a level. The node only converts a CallStatus into a diagnostic_msgs/DiagnosticStatus.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mlps_skills/runtime/skill_runner.h"

namespace mlps_skills {

// The values of diagnostic_msgs/DiagnosticStatus's levels OK, WARN, ERROR.
enum class HealthLevel { Ok = 0, Warn = 1, Error = 2 };

struct CallStatus {
  HealthLevel level = HealthLevel::Ok;
  std::string message;                                      // one line for rqt's list
  std::vector<std::pair<std::string, std::string>> values;  // key, value
};

class SkillCallStats {
 public:
  // One call that ended (a REJECTED goal too, with duration 0 and no steps).
  void record(SkillOutcome outcome, double duration_s, int steps, const std::string& message);

  std::uint64_t calls() const { return calls_; }
  std::uint64_t count(SkillOutcome o) const;
  SkillOutcome last() const { return last_; }

  // The level rule: ERROR when the last call ended ABORTED (sim_node lost, absent or reset
  // mid-goal, an observation the skill cannot read, the server shutting down) or when
  // `sim_connected` is false (no sim_node: the next goal would end ABORTED); WARN when it ended
  // FAILED (the episode ended first) or REJECTED (a bad goal); otherwise OK (no call yet,
  // SUCCEEDED, TIMED_OUT: a skill run for its duration, PREEMPTED: the client's choice).
  HealthLevel level(bool sim_connected) const;
  // Level, message and the key/values: calls, succeeded, timed out, failed, preempted,
  // rejected, aborted, last outcome, last message, last duration (s), last steps, sim connected.
  CallStatus status(bool sim_connected) const;

 private:
  std::uint64_t calls_ = 0;
  std::uint64_t counts_[7] = {0, 0, 0, 0, 0, 0, 0};  // by SkillOutcome value
  SkillOutcome last_ = SkillOutcome::Unknown;
  std::string last_message_;
  double last_duration_s_ = 0.0;
  int last_steps_ = 0;
};

}  // namespace mlps_skills
