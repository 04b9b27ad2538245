// sim_node: serves one mlps_sim Env to a ROS graph. Converts messages to core calls and back;
// all simulation logic lives in the core (Env), all message shaping in conversions.h.
#pragma once

#include <mlps_msgs/Command.h>
#include <mlps_msgs/GetObservation.h>
#include <mlps_msgs/Pause.h>
#include <mlps_msgs/ResetEnv.h>
#include <mlps_msgs/SetTask.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/colocated_sim.h"
#include "mlps_sim/env.h"
#include "mlps_sim/model_geoms.h"
#include "mlps_sim/sim_config.h"

namespace mlps_sim {

class SimNode {
 public:
  // The private namespace's parameters, converted to YAML and validated by readSimConfig
  // (except the node-only ones below). Throws ConfigError naming the key, the value and what is
  // allowed.
  static SimConfig loadConfig(const ros::NodeHandle& pnh);
  // Node-only parameters (not in the sim config files): ~clock_period, sim seconds between /clock
  // messages (default 0: every tick). In lockstep every message wakes every node on sim time;
  // with a period, their clocks lag the observations' stamps by less than it.
  static constexpr const char* kClockPeriod = "clock_period";
  // ~scene_rate: wall-clock Hz of ~scene updates of the moving geoms and of ~path (default 10;
  // 0: only at resets and to a new subscriber). ~path_width: the path's line width in m (default
  // 0: a fifth of the bounding radius of the model's first moving geom).
  static constexpr const char* kSceneRate = "scene_rate";
  static constexpr const char* kPathWidth = "path_width";
  // ~colocated_publish_rate: while a co-located peer steps the sim (colocated_sim.h), the wall-
  // clock Hz at which /clock, the observation and tf go out at most (default 20; 0: every
  // clock_period), besides every episode start and end and the end of each of the peer's calls.
  // In lockstep a peer steps far faster than real time: per sim second, every other node on sim
  // time would wake (actionlib's status timers publish at each /clock).
  static constexpr const char* kColocatedRate = "colocated_publish_rate";

  // Starts the first episode and publishes its observation. Throws on a bad config.
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh, SimConfig cfg);

  // A peer in this process that steps the sim by a call (mlps_sim/colocated_sim.h, through the
  // nodelet); the caller makes sure that no other callback of this node runs meanwhile. A peer's
  // steps publish the observation and tf only with /clock (every tick with ~clock_period 0) and
  // at episode ends; peerPublish() sends the latest state when the peer's call ends.
  bool peerLockstep() const { return cfg_.mode == SimMode::Lockstep; }
  void peerState(ColocatedState* out, ObsLayout* layout, std::string* frame_id) const;
  ColocatedSim::Step peerStep(const std::vector<double>& action, ColocatedState* out,
                              std::string* why);
  void peerPublish();

 private:
  void onCommand(const mlps_msgs::Command::ConstPtr& msg);
  void onStepTimer(const ros::WallTimerEvent&);
  void onMarkerTimer(const ros::WallTimerEvent&);
  bool onReset(mlps_msgs::ResetEnv::Request& req, mlps_msgs::ResetEnv::Response& res);
  bool onSetTask(mlps_msgs::SetTask::Request& req, mlps_msgs::SetTask::Response& res);
  bool onPause(mlps_msgs::Pause::Request& req, mlps_msgs::Pause::Response& res);
  bool onGetObservation(mlps_msgs::GetObservation::Request& req,
                        mlps_msgs::GetObservation::Response& res);

  // Validates the parameters, starts an episode and publishes it; false with `error` on failure
  // (the running episode is then left untouched).
  bool startEpisode(const TaskParams& params, std::uint64_t seed, std::string& error);
  // One step; `peer`: a co-located peer's step (filled with the resulting state).
  bool step(const std::vector<double>& action, ColocatedState* peer = nullptr);
  // Advances sim time by one control step and publishes /clock if due; returns whether it was
  // due (every tick with ~clock_period 0; a peer's step also at most at ~colocated_publish_rate).
  bool tick(bool peer = false);
  void publishClock();
  void fillState(ColocatedState* out) const;
  void publishState(const StepResult* result);
  void publishMarkers();
  // rviz: the model's geoms on ~scene (all after a reset or to a new subscriber, the moving ones
  // at ~scene_rate) and the base path on ~path, only while someone subscribes.
  void onSceneTimer(const ros::WallTimerEvent&);
  void publishScene(bool full);
  void publishPath();
  void recordPath(bool restart);
  // Rate-limited by wall time: sim time may stand still while commands are rejected.
  bool throttle(ros::WallTime& last) const;

  ros::NodeHandle nh_, pnh_;
  SimConfig cfg_;
  std::unique_ptr<Env> env_;
  TaskParams task_;  // the task of this and later resets
  std::uint32_t task_id_ = 0;
  std::uint8_t phase_ = 0;      // the collection phase of the current episode (Transition PHASE_*)
  std::uint32_t visit_ = 0;     // set_task calls so far: a task visit's transitions share it
  std::uint64_t episodes_ = 0;  // started so far; the current one is episodes_ - 1
  std::uint64_t ticks_ = 0;     // control steps + resets since start: sim time = ticks_ * dt
  double dt_ = 0.0;
  ros::Time stamp_;
  double clock_period_ = 0.0;
  ros::Time last_clock_;            // of the last /clock message (or due tick, without /clock)
  double colocated_period_ = 0.05;  // wall s, 1 / ~colocated_publish_rate (0: no limit)
  ros::WallTime last_colocated_;    // of the last publication of a peer's step
  bool paused_ = false;
  bool waiting_reset_ = false;  // the episode ended; commands are rejected until ~reset
  std::vector<double> held_;    // realtime: the last valid command
  std::string last_reason_;
  StepResult last_result_;    // of the last step of this episode ...
  bool stepped_ = false;      // ... if there was one
  bool unpublished_ = false;  // a peer's step whose observation is not published yet
  // One throttle per kind of complaint, so a NaN is reported even right after a wrong length.
  ros::WallTime last_length_error_, last_value_error_, last_warn_;

  double scene_rate_ = 10.0, path_width_ = 0.0, plane_half_ = 50.0;
  bool scene_sent_ = false;  // this episode's full scene went to the subscribers
  bool path_changed_ = false;
  std::vector<Eigen::Vector3d> path_;  // the base, one point per path_width_ / 2 moved

  ros::Publisher obs_pub_, transition_pub_, clock_pub_, marker_pub_, scene_pub_, path_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_, set_task_srv_, pause_srv_, get_observation_srv_;
  ros::WallTimer step_timer_, marker_timer_, scene_timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace mlps_sim
