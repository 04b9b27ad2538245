// The logic of one skill call, without ROS: goal validation (skill by name or k, z length,
// NaN/Inf, bounds: clip or reject), then a closed loop that turns each observation into the next
// action and decides the outcome. skill_server only converts messages and waits for sim_node;
// the in-process path (tests, benchmarks) drives the same SkillRun against an Env.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/env.h"
#include "mlps_skills/runtime/skill_library.h"

namespace mlps_skills {

// The values of mlps_msgs/ExecuteSkillResult's outcome constants. 0 is Unknown (no outcome set
// yet), so a default-constructed status or result message never reads as success.
enum class SkillOutcome {
  Unknown = 0,
  Succeeded = 1,
  TimedOut = 2,
  Failed = 3,
  Preempted = 4,
  Rejected = 5,
  Aborted = 6
};
const char* toString(SkillOutcome o);

struct SkillRunnerConfig {
  int feedback_every = 10;        // steps between feedback messages (>= 1)
  bool clip_z = true;             // z outside the bounds: clipped (true) or rejected (false)
  int max_steps_limit = 100000;   // a goal's max_steps above this is rejected
  double sim_wait = 5.0;          // s to wait for sim_node before a goal ends ABORTED
  double step_timeout = 2.0;      // s to wait for the observation of a command (lockstep)
  bool reset_if_done = false;     // goal on an ended episode: call ~reset first (else FAILED)
  double done_grace = 0.2;        // s to wait for a newer observation (a ~reset just before the
                                  // goal, still in flight) before a goal on an ended episode FAILS
  std::string mode = "lockstep";  // lockstep | realtime (how sim_node steps)
};
// Keys: feedback_every, clip_z, max_steps_limit, sim_wait, step_timeout, reset_if_done,
// done_grace, mode.
SkillRunnerConfig readSkillRunnerConfig(const mlps_sim::ConfigReader& r);

struct GoalRequest {
  std::string skill;  // by name; empty: by k
  int k = 0;
  std::vector<double> z;
  std::uint32_t max_steps = 0;  // 0: the skill's duration
};

struct CheckedGoal {
  bool ok = false;
  int k = -1;
  std::vector<double> z;  // clipped into the bounds when allowed
  int max_steps = 0;
  bool clipped = false;
  std::string message;  // why rejected, or a note (which z entries were clipped)
};

// `expected_name`: the skill an action server is for ("" accepts any: name or k). A goal sent
// to /skills/<name> may leave skill empty and k anything; if it names a skill, it must match.
CheckedGoal checkGoal(const SkillLibrary& lib, const GoalRequest& goal,
                      const SkillRunnerConfig& cfg, const std::string& expected_name = "");

// One observation as the server sees it (what mlps_msgs/Observation carries).
struct ObservedStep {
  std::vector<double> obs;
  double reward = 0.0;
  bool done = false;
  bool success = false;
  std::string reason;
  bool subtask_done = false;  // the step ended the current subtask (Observation.subtask_done)
};

struct RunStatus {
  bool finished = false;
  SkillOutcome outcome = SkillOutcome::Unknown;  // set when finished
  std::string message;
};

// A started call of one skill. Drive it as: start(first observation) -> if not finished,
// send action(); then for each following observation observe() -> ... until finished.
class SkillRun {
 public:
  SkillRun(Skill& skill, const CheckedGoal& goal, int feedback_every);

  // Begins the call on the first observation (the skill must be bound to its layout: see
  // LayoutBinding). An observation of an ended episode finishes the run as FAILED.
  RunStatus start(const std::vector<double>& obs, bool episode_done,
                  const std::string& reason = "");
  // The action for the last observation (valid after start / observe returned not finished).
  const std::vector<double>& action() const { return action_; }
  // The observation that resulted from the last action. Outcome precedence: the skill's own end
  // (subtask success) -> SUCCEEDED; else the episode ended -> FAILED with its reason; else the
  // step limit -> TIMED_OUT; else the next action is computed.
  RunStatus observe(const ObservedStep& s);
  // Cancel or a newer goal: PREEMPTED with `why`; the caller sends no further command.
  RunStatus preempt(const std::string& why);
  // sim_node gone or misbehaving.
  RunStatus abort(const std::string& why);

  bool feedbackDue() const { return steps_ > 0 && steps_ % feedback_every_ == 0; }
  int steps() const { return steps_; }
  double totalReturn() const { return return_; }
  int k() const { return goal_.k; }
  const RunStatus& status() const { return status_; }

 private:
  RunStatus finish(SkillOutcome o, const std::string& msg);
  Skill& skill_;
  CheckedGoal goal_;
  int feedback_every_;
  int steps_ = 0;
  double return_ = 0.0;
  std::vector<double> action_;
  RunStatus status_;
};

// Remembers the layout a library was last bound to, so a server rebinds only when it changes.
class LayoutBinding {
 public:
  // Binds every skill if `layout` differs from the last one; throws what bind() throws.
  void ensure(SkillLibrary& lib, const mlps_sim::ObsLayout& layout);
  void invalidate() { bound_ = false; }

 private:
  mlps_sim::ObsLayout layout_;
  bool bound_ = false;
};

// The same call in-process (no ROS): from the env's current state, until the run finishes.
// For tests and the benchmark baseline.
struct InProcessResult {
  RunStatus status;
  int steps = 0;
  double total_return = 0.0;
};
InProcessResult runInProcess(mlps_sim::Env& env, Skill& skill, const CheckedGoal& goal);

}  // namespace mlps_skills
