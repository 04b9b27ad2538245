// hps_node: solves a task on the running graph with a trained HPS (or baseline) artifact. For
// each high-level step it projects sim_node's observation onto the high-level state, lets the
// agent choose (k, z) (greedy unless asked to explore), sends z mapped into skill k's bounds to
// the skill server's <action_ns>/<name> and waits for the result (ending the call early when a
// subtask entry of the observation changes, as the TPAMDP does, or when skill_timeout passes).
// Publishes ~decision (mlps_msgs/HpsDecision), ~markers and, when recording, ~transition
// (mlps_msgs/HpsTransition); solves on the ~solve action (mlps_msgs/Solve). At start-up the
// artifact is checked against the skills the server lists (ListSkills) and the observation
// layout, and refused with a message naming the mismatch.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/Observation.h>
#include <mlps_msgs/SolveAction.h>
#include <ros/ros.h>

#include <std_srvs/Trigger.h>
#include <condition_variable>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "mlps_hps/solve_stats.h"
#include "mlps_hps/solver.h"

namespace mlps_hps {

class HpsNode {
 public:
  using SkillClient = actionlib::SimpleActionClient<mlps_msgs::ExecuteSkillAction>;
  using SolveServer = actionlib::SimpleActionServer<mlps_msgs::SolveAction>;

  // The private parameters (HpsNodeConfig's keys); throws ConfigError naming key and value.
  static HpsNodeConfig loadConfig(const ros::NodeHandle& pnh);

  HpsNode(ros::NodeHandle nh, ros::NodeHandle pnh, HpsNodeConfig cfg);
  // Waits for sim_node's observation and the skill server's ListSkills, loads and checks the
  // artifact (throws ArtifactError naming the mismatch, std::runtime_error when a peer is
  // missing) and starts the ~solve action server. Needs a spinner running.
  void start();
  // After SIGINT/SIGTERM/the master's shutdown request (mlps_sim/ros/graceful_shutdown.h), before
  // ros::shutdown(): waits (at most cancel_timeout + 2 s) until the running solve has canceled
  // its skill call and ended its Solve goal ABORTED ("hps_node shutting down (SIGINT) ..."), so
  // that both clients see a terminal state while ROS is still up.
  void shutdown();
  // One episode; `preempted` is polled between and during calls. Also the action's body.
  mlps_msgs::SolveResult solve(const mlps_msgs::SolveGoal& goal,
                               const std::function<bool()>& preempted);

 private:
  struct Pending;  // one skill call's result slot (shared with actionlib's callback)

  void onObservation(const mlps_msgs::Observation::ConstPtr& m);
  void onSolve(const mlps_msgs::SolveGoalConstPtr& goal);
  // ~reload: loads and checks ~artifact (read anew) now; it replaces the running policy at once
  // when no solve is active, else from the next solve. A refused artifact keeps the running one.
  bool onReload(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  // A policy from `artifact`, checked against the served skills and the observation layout.
  std::unique_ptr<HighLevelPolicy> makePolicy(const std::string& artifact) const;
  void applyStagedPolicy();  // caller holds solve_mutex_
  // The first observation newer than `after` (by count) that `accept` takes; null on timeout.
  mlps_msgs::Observation::ConstPtr waitForObservation(
      std::uint64_t after, double timeout,
      const std::function<bool(const mlps_msgs::Observation&)>& accept);
  CallResult runCall(const PlannedCall& call, const mlps_msgs::Observation& start,
                     const std::function<bool()>& preempted, mlps_msgs::Observation* last);

  ros::NodeHandle nh_, pnh_;
  HpsNodeConfig cfg_;
  std::unique_ptr<HighLevelPolicy> policy_;
  std::vector<mlps_skills::SkillInfo> served_;  // skill_server's ListSkills at start
  mlps_sim::ObsLayout layout_;                  // sim_node's observation layout at start
  std::mutex solve_mutex_;                      // held by solve(): policy_ changes only outside it
  std::mutex staged_mutex_;
  std::unique_ptr<HighLevelPolicy> staged_;  // reloaded while a solve ran; applied at the next
  std::string staged_artifact_;
  std::map<std::string, std::unique_ptr<SkillClient>> clients_;

  std::mutex mutex_;
  std::condition_variable cv_;
  mlps_msgs::Observation::ConstPtr latest_;
  std::uint64_t obs_count_ = 0;

  ros::Subscriber obs_sub_;
  ros::ServiceClient reset_client_;
  ros::Publisher decision_pub_, marker_pub_, transition_pub_;
  std::unique_ptr<SolveServer> solve_server_;
  ros::ServiceServer reload_srv_;
  // /diagnostics: one status "<node>: solve" (solve_stats.h), on a wall timer and per solve.
  void recordSolve(const mlps_msgs::SolveResult& r, double duration_s);
  void publishDiagnostics();
  std::mutex stats_mutex_;
  SolveStats solve_stats_;
  ros::Publisher diag_pub_;
  ros::WallTimer diag_timer_;
};

}  // namespace mlps_hps
