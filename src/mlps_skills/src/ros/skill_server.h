// skill_server: one ExecuteSkill action server per skill under <action_ns>/<name>, a ListSkills
// service and a reload service. Goals run one at a time against one sim_node (the robot): a new
// accepted goal on any of the servers preempts the active one. Validation, clipping and outcome
// decisions are the core's (skill_runner.h); this class waits for observations and converts.
#pragma once

#include <actionlib/server/action_server.h>
#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/ListSkills.h>
#include <mlps_msgs/Observation.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mlps_skills/skill_runner.h"
#include "skill_conversions.h"

namespace mlps_skills {

class SkillServer {
 public:
  using ActionServer = actionlib::ActionServer<mlps_msgs::ExecuteSkillAction>;
  using GoalHandle = ActionServer::GoalHandle;

  // Throws ConfigError for a bad parameter tree (names key, value, allowed values).
  static ros_conv::SkillServerConfig loadConfig(const ros::NodeHandle& pnh);

  SkillServer(ros::NodeHandle nh, ros::NodeHandle pnh, ros_conv::SkillServerConfig cfg);
  ~SkillServer();

 private:
  struct Pending {
    GoalHandle gh;
    CheckedGoal goal;
  };

  void onGoal(const std::string& server, GoalHandle gh);
  void onCancel(GoalHandle gh);
  void onObservation(const ros::MessageEvent<mlps_msgs::Observation const>& ev);
  bool onList(mlps_msgs::ListSkills::Request&, mlps_msgs::ListSkills::Response& res);
  bool onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void onReloadTimer(const ros::WallTimerEvent&);

  void workerLoop();
  void execute(Pending p);
  // Applies staged artifacts; true if any. Caller holds run_mutex_.
  bool applyStaged(std::string* report);
  // Checks (force: stages unconditionally) the learned skills' artifacts; returns messages.
  std::string checkArtifacts(bool force, bool* ok);
  // Waits until sim_node is connected and has sent an observation; null after `timeout`.
  mlps_msgs::Observation::ConstPtr waitForSim(double timeout);
  // Waits for an observation newer than `last` that `accept` takes; null on timeout.
  mlps_msgs::Observation::ConstPtr waitForObservation(
      std::uint64_t after_count, double timeout,
      const std::function<bool(const mlps_msgs::Observation&)>& accept);
  bool simConnected() const;
  void sendCommand(const std::vector<double>& action);

  ros::NodeHandle nh_, pnh_;
  ros_conv::SkillServerConfig cfg_;
  SkillLibrary lib_;
  LayoutBinding binding_;
  int action_dim_ = -1;  // from the last observation's layout-consistent command size

  // Observation state (guarded by mutex_).
  std::mutex mutex_;
  std::condition_variable cv_;
  mlps_msgs::Observation::ConstPtr latest_;
  std::string latest_publisher_;
  std::uint64_t obs_count_ = 0;
  // Goal state (guarded by mutex_).
  std::optional<Pending> pending_;
  std::optional<GoalHandle> active_;
  bool preempt_ = false;
  std::string preempt_why_;
  bool stop_ = false;

  std::mutex run_mutex_;  // held by the worker while a goal runs (reloads apply outside it)
  std::mutex lib_mutex_;  // skill infos vs. swapping in reloaded artifacts

  ros::Publisher cmd_pub_;
  ros::Subscriber obs_sub_;
  ros::ServiceClient reset_client_;
  ros::ServiceServer list_srv_, reload_srv_;
  ros::WallTimer reload_timer_;
  std::vector<std::unique_ptr<ActionServer>> servers_;
  std::thread worker_;
};

}  // namespace mlps_skills
