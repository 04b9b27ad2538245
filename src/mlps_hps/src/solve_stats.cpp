#include "mlps_hps/solve_stats.h"

#include <cstdio>

namespace mlps_hps {

namespace {
std::string fixed(double v, const char* fmt) {
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
}  // namespace

void SolveStats::record(bool success, const std::string& reason, double total_return, int decisions,
                        double duration_s) {
  ++solves_;
  if (success) ++solved_;
  if (reason == "preempted") ++preempted_;
  if (reason == "error") ++errors_;
  last_success_ = success;
  last_reason_ = reason;
  last_return_ = total_return;
  last_decisions_ = decisions;
  last_duration_s_ = duration_s;
}

mlps_skills::HealthLevel SolveStats::level() const {
  return solves_ > 0 && last_reason_ == "error" ? mlps_skills::HealthLevel::Error
                                                : mlps_skills::HealthLevel::Ok;
}

mlps_skills::CallStatus SolveStats::status() const {
  mlps_skills::CallStatus s;
  s.level = level();
  const std::string outcome = solves_ == 0 ? "none" : last_success_ ? "solved" : "not solved";
  s.message = solves_ == 0
                  ? "no solves yet"
                  : "last solve " + outcome + " (" + last_reason_ + ", return " +
                        fixed(last_return_, "%.1f") + ", " + std::to_string(last_decisions_) +
                        " decisions; " + std::to_string(solves_) + " solves)";
  s.values = {{"solves", std::to_string(solves_)},
              {"solved", std::to_string(solved_)},
              {"not solved", std::to_string(solves_ - solved_)},
              {"preempted", std::to_string(preempted_)},
              {"errors", std::to_string(errors_)},
              {"last outcome", outcome},
              {"last reason", last_reason_},
              {"last return", fixed(last_return_, "%.3f")},
              {"last decisions", std::to_string(last_decisions_)},
              {"last duration (s)", fixed(last_duration_s_, "%.3f")}};
  return s;
}

}  // namespace mlps_hps
