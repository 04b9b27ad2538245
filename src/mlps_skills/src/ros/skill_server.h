// skill_server: one ExecuteSkill action server per skill under <action_ns>/<name>, a ListSkills
// service and a reload service. Goals run one at a time against one sim_node (the robot): a new
// accepted goal on any of the servers preempts the active one. Validation, clipping and outcome
// decisions are the core's (skill_runner.h); this class waits for observations and converts.
//
// Threads: the action servers and services run on the global queue (AsyncSpinner); sim_node's
// observations and the command topic's connect/disconnect events go to a queue of their own that
// only the worker thread services. So the worker sees every observation in arrival order with
// no hand-over between threads (the lockstep round trip is latency-bound), and a sim_node that
// went away is forgotten before any later observation is looked at. Goals and cancels wake the
// worker by posting to that queue.
//
// Co-located sim: with sim_node as a nodelet in the same process (solve.launch,
// skills_inprocess.launch) a lockstep goal steps it by a function call (mlps_sim/colocated_sim.h,
// ~colocate: true), not by a command and an observation per step; sim_node publishes its topics
// as usual (observations with /clock) and the call ends ABORTED if the sim nodelet is unloaded
// under it. Otherwise (another process, realtime, ~colocate: false) the topics; with the sim in
// this process the worker then still runs the step its command causes right after publishing it
// (mlps_sim/ros/inprocess_sim.h): no thread hand-over.
#pragma once

#include <actionlib/server/action_server.h>
#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/GetObservation.h>
#include <mlps_msgs/ListSkills.h>
#include <mlps_msgs/Observation.h>
#include <mlps_msgs/ResetEnv.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mlps_sim/colocated_sim.h"
#include "mlps_sim/ros/inprocess_sim.h"
#include "mlps_skills/runtime/skill_runner.h"
#include "skill_conversions.h"
#include "skill_diagnostics.h"

namespace mlps_skills {

class SkillServer {
 public:
  using ActionServer = actionlib::ActionServer<mlps_msgs::ExecuteSkillAction>;
  using GoalHandle = ActionServer::GoalHandle;

  // Throws ConfigError for a bad parameter tree (names key, value, allowed values).
  static ros_conv::SkillServerConfig loadConfig(const ros::NodeHandle& pnh);

  SkillServer(ros::NodeHandle nh, ros::NodeHandle pnh, ros_conv::SkillServerConfig cfg);
  // Calls shutdown("skill_server shutting down") if nobody did.
  ~SkillServer();

  // Ends every goal while ROS is still up, so each client sees a terminal state: the active goal
  // (after its command in flight) and an accepted one not started yet end ABORTED with `why` in
  // the message; goals that arrive later are REJECTED. Returns once the results are published
  // plus a short grace for them to leave the process. Call it before ros::shutdown() (the
  // executable's SIGINT/SIGTERM handler does). Idempotent.
  void shutdown(const std::string& why);

 private:
  struct Pending {
    GoalHandle gh;
    CheckedGoal goal;
    std::string client;        // the sending node (from the goal id), "" if unknown
    std::string result_topic;  // the result topic of the server that took the goal
    std::string counted;       // the skill its outcome counts under (/diagnostics)
  };

  std::string actionName(const std::string& server) const;  // "" = <action_ns>/execute
  void onGoal(const std::string& server, GoalHandle gh);
  void onCancel(GoalHandle gh);
  // Worker thread (obs_queue_): an observation, and sim_node's command subscription coming/going.
  void onObservation(const ros::MessageEvent<mlps_msgs::Observation const>& ev);
  void onCommandPeer(const ros::SingleSubscriberPublisher& peer, bool connected);
  // A node's subscription to a server's result topic closed: if it sent the active goal, the
  // goal ends PREEMPTED (nobody is left to read its result, and the robot is free at once).
  void onClientGone(const std::string& result_topic, const std::string& node);
  void wakeWorker();
  bool onList(mlps_msgs::ListSkills::Request&, mlps_msgs::ListSkills::Response& res);
  bool onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void onReloadTimer(const ros::WallTimerEvent&);

  void workerLoop();
  void execute(Pending p);  // through sim_node's topics
  // Through function calls of a sim_node nodelet in this process (held weakly: it may go).
  void executeColocated(Pending p, const std::weak_ptr<mlps_sim::ColocatedSim>& sim);
  // Calls <sim>/reset; "" on success, else the goal's abort message.
  std::string resetSim(mlps_msgs::ResetEnv* srv);
  // The sim's current state by <sim>/get_observation (lockstep). Null with `why` empty if the
  // sim has no such service (the goal then starts from the newest observation message), with
  // `why` set if it did not answer within step_timeout.
  mlps_msgs::Observation::ConstPtr askObservation(std::string* why);
  // One step of the co-located sim; a refused one is retried for step_timeout.
  mlps_sim::ColocatedSim::Step stepColocated(const std::weak_ptr<mlps_sim::ColocatedSim>& sim,
                                             const std::vector<double>& action,
                                             mlps_sim::ColocatedState* s, std::string* why);
  // The co-located lockstep sim_node, if any (and ~colocate).
  std::shared_ptr<mlps_sim::ColocatedSim> findColocated() const;
  // Ends the goal with `st`: the result (final observation `last`, may be null), /diagnostics.
  void finishGoal(Pending& p, const SkillRun& run, const RunStatus& st,
                  const mlps_msgs::Observation* last,
                  std::chrono::steady_clock::time_point started);
  // Applies staged artifacts; true if any. Caller holds run_mutex_.
  bool applyStaged(std::string* report);
  // Checks (force: stages unconditionally) the learned skills' artifacts; returns messages.
  std::string checkArtifacts(bool force, bool* ok);
  // Worker thread only. Services obs_queue_ until `deadline` or one batch of callbacks ran.
  void pump(std::chrono::steady_clock::time_point deadline);
  bool preempted();  // a cancel, a newer goal or shutdown() asks the active goal to end
  // Ends the run if preempted: ABORTED by shutdown(), else PREEMPTED. Caller holds mutex_.
  bool interrupt(SkillRun& run, RunStatus* st);
  // Waits until sim_node is connected and has sent an observation; null after `timeout` or on
  // preemption.
  mlps_msgs::Observation::ConstPtr waitForSim(double timeout);
  // The next observation not looked at yet (in arrival order; realtime: the newest, older ones
  // are dropped) that `accept` takes; null on timeout.
  mlps_msgs::Observation::ConstPtr waitForObservation(
      double timeout, const std::function<bool(const mlps_msgs::Observation&)>& accept);
  bool simConnected() const;
  // The skill a goal on `server` is counted under in /diagnostics: the server's skill, else the
  // skill the goal names (by name or k), else "execute". Caller holds lib_mutex_.
  std::string countedSkill(const std::string& server, const mlps_msgs::ExecuteSkillGoal& goal,
                           int k) const;
  void sendCommand(const std::vector<double>& action);

  ros::NodeHandle nh_, pnh_;
  ros_conv::SkillServerConfig cfg_;
  SkillLibrary lib_;
  LayoutBinding binding_;
  int action_dim_ = -1;  // from the last observation's layout-consistent command size

  // Declared before the subscriber and publisher that post to it, so it outlives them.
  ros::CallbackQueue obs_queue_;
  // Observation state (worker thread only).
  mlps_msgs::Observation::ConstPtr latest_;
  std::string latest_publisher_;                        // caller id of sim_node
  std::deque<mlps_msgs::Observation::ConstPtr> inbox_;  // not looked at yet, oldest first
  std::string active_client_, active_result_topic_;     // of the goal that runs
  // Goal state (guarded by mutex_).
  std::mutex mutex_;
  std::optional<Pending> pending_;
  std::optional<GoalHandle> active_;
  bool preempt_ = false;
  std::string preempt_why_;
  bool stop_ = false;  // shutdown(): end the active goal ABORTED, take no new ones
  std::string stop_why_;

  std::mutex run_mutex_;  // held by the worker while a goal runs (reloads apply outside it)
  std::mutex lib_mutex_;  // skill infos vs. swapping in reloaded artifacts

  ros::Publisher cmd_pub_;
  // One per action server: a second advertiser of its result topic, for the disconnect events
  // of the clients (roscpp shares the publication with actionlib's and tells every advertiser).
  std::vector<ros::Publisher> client_watch_;
  // sim_node as a nodelet in this process, if it is one (looked up per goal): each command's
  // step then runs on the worker thread, without a thread hand-over (inprocess_sim.h).
  std::shared_ptr<mlps_sim::InProcessSim> inprocess_sim_;
  ros::Subscriber obs_sub_;
  std::unique_ptr<SkillDiagnostics> diag_;  // /diagnostics: one status per skill
  std::string sim_ns_;                      // cfg_.sim resolved: the co-located sim's key
  int last_colocated_ = -1;                 // worker: the last goal's path (logged on change)
  ros::ServiceClient reset_client_;
  ros::ServiceClient get_observation_client_;  // persistent: one round trip per goal
  ros::ServiceServer list_srv_, reload_srv_;
  ros::WallTimer reload_timer_;
  std::vector<std::unique_ptr<ActionServer>> servers_;
  std::thread worker_;
};

}  // namespace mlps_skills
