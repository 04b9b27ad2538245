// doorway_controller: a scripted controller for the demo. Drives the point robot of a sim_node
// through the doorway of the goal family and on to the goal, using only what a ROS peer sees:
// the observation (by its layout: x, y relative to the wall) and the scene markers (where the
// door and the goal are). Prints its progress; exits 0 on success, 1 otherwise.
#include <mlps_msgs/Command.h>
#include <mlps_msgs/Observation.h>
#include <mlps_msgs/ResetEnv.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "mlps_sim/ros/conversions.h"

namespace {

struct Landmarks {
  double door_x = 0, door_y = 0, goal_x = 0, goal_y = 0;  // world frame
};

// The first door and the first goal marker of the scene (a goal task has one of each).
std::optional<Landmarks> findLandmarks(const visualization_msgs::MarkerArray& arr) {
  const visualization_msgs::Marker *door = nullptr, *goal = nullptr;
  for (const auto& m : arr.markers) {
    if (m.ns == "door" && !door) door = &m;
    if (m.ns == "goal" && !goal) goal = &m;
  }
  if (!door || !goal) return std::nullopt;
  return Landmarks{door->pose.position.x, door->pose.position.y, goal->pose.position.x,
                   goal->pose.position.y};
}

class DoorwayController {
 public:
  explicit DoorwayController(ros::NodeHandle& pnh) {
    pnh.param("sim", sim_, std::string("/sim"));
    pnh.param("gain", gain_, 1.0);
    pnh.param("print_every", print_every_, 25);
    ros::NodeHandle nh;
    cmd_pub_ = nh.advertise<mlps_msgs::Command>(sim_ + "/command", 10);
    marker_sub_ = nh.subscribe(sim_ + "/markers", 1, &DoorwayController::onMarkers, this);
  }

  // Waits for the scene and the command connection, then starts a fresh episode.
  bool start(double timeout) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && (!landmarks_ || cmd_pub_.getNumSubscribers() == 0)) {
      if (ros::WallTime::now() > deadline) {
        std::printf(
            "doorway_controller: no scene markers / command subscriber from %s within %g s\n",
            sim_.c_str(), timeout);
        return false;
      }
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
    ros::NodeHandle nh;
    obs_sub_ = nh.subscribe(sim_ + "/observation", 10, &DoorwayController::onObservation, this,
                            ros::TransportHints().tcpNoDelay());
    auto reset = nh.serviceClient<mlps_msgs::ResetEnv>(sim_ + "/reset");
    if (!reset.waitForExistence(ros::Duration(timeout))) return false;
    while (ros::ok() && obs_sub_.getNumPublishers() == 0 && ros::WallTime::now() < deadline) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
    mlps_msgs::ResetEnv srv;
    if (!reset.call(srv) || !srv.response.success) {
      std::printf("doorway_controller: reset failed: %s\n", srv.response.message.c_str());
      return false;
    }
    episode_ = srv.response.observation.episode;
    std::printf(
        "doorway_controller: episode %lu, door at x %.2f (wall y %.2f), goal at (%.2f, %.2f)\n",
        static_cast<unsigned long>(episode_), landmarks_->door_x, landmarks_->door_y,
        landmarks_->goal_x, landmarks_->goal_y);
    act(srv.response.observation);
    return true;
  }

  std::optional<bool> result() const { return result_; }

 private:
  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& msg) {
    if (auto l = findLandmarks(*msg)) landmarks_ = l;
  }

  void onObservation(const mlps_msgs::Observation::ConstPtr& msg) {
    // Latched or stale messages of an earlier episode, or repeats, are not ours to answer.
    if (result_ || msg->episode != episode_ || static_cast<int>(msg->step) <= last_step_) return;
    last_step_ = static_cast<int>(msg->step);
    ret_ += msg->reward;
    if (msg->done) {
      result_ = msg->success;
      std::printf("doorway_controller: RESULT %s after %u steps, return %.2f, reason %s\n",
                  msg->success ? "SUCCESS" : "FAILURE", msg->step, ret_, msg->reason.c_str());
      return;
    }
    act(*msg);
  }

  void act(const mlps_msgs::Observation& obs) {
    const auto layout = mlps_sim::ros_conv::layoutFromMsg(obs.layout);
    const double x = obs.data.at(layout.entry("x").start);
    const double y = obs.data.at(layout.entry("y").start);  // relative to the wall
    const Landmarks& l = *landmarks_;
    const double goal_y = l.goal_y - l.door_y;
    // Line up below the door, go through, then head for the goal.
    double tx = l.door_x, ty = -2.0;
    if (y > 0.5) {
      tx = l.goal_x;
      ty = goal_y;
    } else if (std::abs(x - l.door_x) < 0.4 || y > -1.0) {
      ty = 2.0;
    }
    mlps_msgs::Command cmd;
    cmd.header.stamp = obs.header.stamp;
    cmd.data = {std::clamp(gain_ * (tx - x), -1.0, 1.0), std::clamp(gain_ * (ty - y), -1.0, 1.0)};
    if (print_every_ > 0 && obs.step % print_every_ == 0) {
      std::printf(
          "doorway_controller: step %3u  x %6.2f  y %6.2f  reward %6.2f  return %7.2f  -> (%.2f, "
          "%.2f)\n",
          obs.step, x, y, obs.reward, ret_, tx, ty);
      std::fflush(stdout);
    }
    cmd_pub_.publish(cmd);
  }

  std::string sim_;
  double gain_ = 1.0;
  int print_every_ = 25;
  ros::Publisher cmd_pub_;
  ros::Subscriber marker_sub_, obs_sub_;
  std::optional<Landmarks> landmarks_;
  std::uint64_t episode_ = 0;
  int last_step_ = 0;
  double ret_ = 0.0;
  std::optional<bool> result_;
};

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up live under roslaunch
  ros::init(argc, argv, "doorway_controller");
  ros::NodeHandle pnh("~");
  double timeout = pnh.param("timeout", 60.0);
  DoorwayController c(pnh);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  bool ok = c.start(timeout);
  while (ok && ros::ok() && !c.result() && ros::WallTime::now() < deadline) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  if (ok && !c.result())
    std::printf("doorway_controller: RESULT FAILURE: no end of episode within %g s\n", timeout);
  std::fflush(stdout);
  return c.result().value_or(false) ? 0 : 1;
}
