// The high-level loop of hps_node without ROS: a trained policy over skills that live elsewhere
// (skill_server), fed with raw observations. HighLevelPolicy checks the artifact against the
// skills the server lists and the observation layout, projects observations onto the
// high-level state and turns the agent's decision into a call (k, unit z, z mapped into skill
// k's bounds by the TPAMDP's mapZ). SolveEpisode does the TPAMDP's bookkeeping over the calls'
// outcomes (reward, episode end, decision horizon, the transition to record).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mlps_hps/artifact.h"
#include "mlps_sim/config_reader.h"
#include "mlps_sim/observation.h"

namespace mlps_hps {

struct HpsNodeConfig {
  std::string artifact;               // HPS artifact directory (hps_train's <out>/artifact)
  std::vector<std::string> state;     // expected high-level state layout; [] = the artifact's
  std::string sim = "/sim";           // sim_node's namespace (observation, reset)
  std::string action_ns = "/skills";  // skill action servers: <action_ns>/<name>
  std::string list_skills = "/skill_server/list_skills";  // mlps_msgs/ListSkills service
  int max_decisions = 10;           // high-level horizon of one solve (a goal may lower it)
  bool explore = false;             // default of a solve: greedy (false) or sampled
  std::uint64_t seed = 0;           // the agent's sampling generator (explore only)
  double startup_timeout = 60.0;    // s to wait for the first observation and ListSkills
  double server_timeout = 10.0;     // s to wait for a skill action server to connect
  double skill_timeout = 60.0;      // s per call before it counts as NO_RESULT (canceled)
  double cancel_timeout = 5.0;      // s to wait for the result of a canceled call
  double diagnostics_period = 1.0;  // s between /diagnostics messages (0: only at solve ends)
  // Observation entries whose change ends a call, as the TPAMDP ends a skill at its subtask's
  // end (those absent from the layout are ignored).
  std::vector<std::string> subtask_entries{"barriers", "subtask"};
  bool record = false;             // publish ~transition (mlps_msgs/HpsTransition)
  bool solve_on_start = false;     // solve once at start-up, then exit (launch without client)
  std::string frame_id = "world";  // of the rviz markers
  double marker_scale = 1.0;       // their size: 1 for the courses (m), 0.05 for the coffee table
};
// Keys: the fields above. Throws ConfigError naming key, value and what is allowed.
HpsNodeConfig readHpsNodeConfig(const mlps_sim::ConfigReader& r);

// What the node sends to the skill server for one decision.
struct PlannedCall {
  int k = 0;
  std::string skill;
  std::vector<double> z_unit;  // the policy's output, [-1, 1]^z_dim
  std::vector<double> z;       // mapped into skill k's bounds
  std::vector<double> stored;  // the agent's replay vector
  double q = std::numeric_limits<double>::quiet_NaN();
};

class HighLevelPolicy {
 public:
  // Throws ArtifactError naming the mismatch: artifact skills (count, order, names, kinds, z dims,
  // bounds, durations) vs `served`, its state layout vs `expected_state` (when not empty), or a
  // state entry the observation layout lacks / a state dim that differs.
  HighLevelPolicy(const std::string& artifact_dir, const std::vector<std::string>& expected_state,
                  const std::vector<mlps_skills::SkillInfo>& served,
                  const mlps_sim::ObsLayout& layout, std::uint64_t seed = 0);

  // The high-level state of an observation of the checked layout, `decisions` calls into the
  // episode (the value of the state entry `decisions`, as the TPAMDP counts it).
  std::vector<double> state(const std::vector<double>& obs, int decisions = 0) const;
  // Values of the watched subtask entries (see HpsNodeConfig::subtask_entries).
  std::vector<double> subtaskSignature(const std::vector<double>& obs) const;
  void watchSubtasks(const std::vector<std::string>& entries);
  PlannedCall decide(const std::vector<double>& state, bool explore);

  const ArtifactMeta& meta() const { return meta_; }
  const mlps_sim::ObsLayout& layout() const { return layout_; }
  int stateDim() const { return static_cast<int>(state_idx_.size()); }
  std::string algorithm() const { return agent_->algorithm(); }

 private:
  ArtifactMeta meta_;
  mlps_sim::ObsLayout layout_;
  std::vector<int> state_idx_, subtask_idx_;  // state_idx_ -1: the `decisions` entry
  std::unique_ptr<PamdpAgent> agent_;
};

// How one skill call ended, as far as the node knows.
struct CallResult {
  static constexpr int kNoResult = 255;  // the server did not answer (mlps_msgs NO_RESULT)
  int outcome = kNoResult;               // mlps_msgs/ExecuteSkillResult outcome values
  std::string message;
  double reward = 0.0;
  int low_steps = 0;
  bool subtask_done = false;
  bool have_obs = false;  // obs is the last observation of the call
  std::vector<double> obs;
  bool done = false;
  bool success = false;
  std::string reason;
};
// The outcome's name: ExecuteSkill.action's constants (0 = UNKNOWN), NO_RESULT, else UNKNOWN.
const char* outcomeName(int outcome);

struct HighLevelTransition {
  std::vector<double> state;
  int k = 0;
  std::vector<double> stored;
  double reward = 0.0;
  std::vector<double> next_state;
  bool terminal =
      false;  // true end (no bootstrap): done, but not by the env's timeout or the horizon
  bool done = false;
  bool success = false;
  std::string reason;  // env reason, or "decisions"
};

class SolveEpisode {
 public:
  explicit SolveEpisode(int max_decisions) : max_decisions_(max_decisions) {}
  // Accounts one call taken in `state`; next_state is the state after it (the call's last
  // observation, or the state before when there was none). Throws std::logic_error when the
  // episode has already finished.
  HighLevelTransition record(const PlannedCall& call, const std::vector<double>& state,
                             const CallResult& result, const std::vector<double>& next_state);
  // Ends the episode without a call (preempted, error); keeps the first reason.
  void abort(const std::string& reason);

  bool finished() const { return finished_; }
  bool success() const { return success_; }
  const std::string& reason() const { return reason_; }
  double totalReturn() const { return return_; }
  int decisions() const { return decisions_; }
  int lowLevelSteps() const { return low_steps_; }

 private:
  int max_decisions_;
  int decisions_ = 0, low_steps_ = 0;
  double return_ = 0.0;
  bool finished_ = false, success_ = false;
  std::string reason_;
};

}  // namespace mlps_hps
