#include "mlps_skills/runtime/call_stats.h"

#include <cstdio>

namespace mlps_skills {

namespace {
int index(SkillOutcome o) {
  const int i = static_cast<int>(o);
  return i >= 0 && i < 7 ? i : 0;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}
}  // namespace

void SkillCallStats::record(SkillOutcome outcome, double duration_s, int steps,
                            const std::string& message) {
  ++calls_;
  ++counts_[index(outcome)];
  last_ = static_cast<SkillOutcome>(index(outcome));
  last_message_ = message;
  last_duration_s_ = duration_s;
  last_steps_ = steps;
}

std::uint64_t SkillCallStats::count(SkillOutcome o) const { return counts_[index(o)]; }

HealthLevel SkillCallStats::level(bool sim_connected) const {
  if (!sim_connected || last_ == SkillOutcome::Aborted) return HealthLevel::Error;
  if (last_ == SkillOutcome::Failed || last_ == SkillOutcome::Rejected) return HealthLevel::Warn;
  return HealthLevel::Ok;
}

CallStatus SkillCallStats::status(bool sim_connected) const {
  CallStatus s;
  s.level = level(sim_connected);
  if (calls_ == 0)
    s.message = "no calls yet";
  else
    s.message = "last call " + std::string(toString(last_)) + " after " +
                seconds(last_duration_s_) + " s (" + std::to_string(calls_) + " calls)";
  if (!sim_connected) s.message = "no sim_node connected; " + s.message;
  const auto n = [this](SkillOutcome o) { return std::to_string(count(o)); };
  s.values = {{"calls", std::to_string(calls_)},
              {"succeeded", n(SkillOutcome::Succeeded)},
              {"timed out", n(SkillOutcome::TimedOut)},
              {"failed", n(SkillOutcome::Failed)},
              {"preempted", n(SkillOutcome::Preempted)},
              {"rejected", n(SkillOutcome::Rejected)},
              {"aborted", n(SkillOutcome::Aborted)},
              {"last outcome", calls_ ? toString(last_) : "none"},
              {"last message", last_message_},
              {"last duration (s)", seconds(last_duration_s_)},
              {"last steps", std::to_string(last_steps_)},
              {"sim connected", sim_connected ? "true" : "false"}};
  return s;
}

}  // namespace mlps_skills
