#include "sim_node.h"

#include <mlps_msgs/Observation.h>
#include <mlps_msgs/Transition.h>
#include <rosgraph_msgs/Clock.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/ros/log_throttle.h"
#include "mlps_sim/ros/node_params.h"
#include "mlps_sim/ros/scene_markers.h"

namespace mlps_sim {

SimConfig SimNode::loadConfig(const ros::NodeHandle& pnh) {
  // kClockPeriod is the node's own (constructor), not part of the simulator's config.
  return ros_conv::loadNodeConfig(pnh, "sim_node",
                                  [](const ConfigReader& r) { return readSimConfig(r); },
                                  {kClockPeriod, kSceneRate, kPathWidth, kColocatedRate});
}

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh, SimConfig cfg)
    : nh_(nh), pnh_(pnh), cfg_(std::move(cfg)), env_(makeSimEnv(cfg_)), task_id_(cfg_.task_id) {
  task_ = initialTaskParams(cfg_, env_->family());
  pnh_.param(kClockPeriod, clock_period_, 0.0);
  if (!std::isfinite(clock_period_) || clock_period_ < 0)
    throw ConfigError("sim_node parameter " + pnh_.resolveName(kClockPeriod) + " = " +
                      std::to_string(clock_period_) +
                      ": must be >= 0 (sim seconds between /clock messages; 0 = every tick)");
  pnh_.param(kSceneRate, scene_rate_, 10.0);
  pnh_.param(kPathWidth, path_width_, 0.0);
  double colocated_rate = 20.0;
  pnh_.param(kColocatedRate, colocated_rate, colocated_rate);
  for (const auto& [key, value] : {std::pair{kSceneRate, scene_rate_},
                                   {kPathWidth, path_width_},
                                   {kColocatedRate, colocated_rate}}) {
    if (!std::isfinite(value) || value < 0 || value > 1000)
      throw ConfigError("sim_node parameter " + pnh_.resolveName(key) + " = " +
                        std::to_string(value) + ": must be in [0, 1000] (0 = " +
                        (key == kSceneRate   ? "only at resets"
                         : key == kPathWidth ? "automatic"
                                             : "every clock_period") +
                        ")");
  }
  colocated_period_ = colocated_rate > 0 ? 1.0 / colocated_rate : 0.0;
  held_.assign(env_->actionDim(), 0.0);
  // The observation, markers and /clock are latched so that a late peer gets the current state
  // (and, in lockstep, a valid sim time while the simulator waits for a command) at once.
  obs_pub_ = pnh_.advertise<mlps_msgs::Observation>("observation", 10, true);
  if (cfg_.publish_transitions)
    transition_pub_ = pnh_.advertise<mlps_msgs::Transition>("transition", 100);
  if (cfg_.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  if (cfg_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  // Not latched: a new subscriber gets the whole scene and the path from its connect callback
  // (a latched ~scene would hand it the last update of the moving geoms only).
  scene_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>(
      "scene", 10, [this](const ros::SingleSubscriberPublisher& peer) {
        peer.publish(ros_conv::geomMarkers(listGeoms(env_->model(), env_->data()), true,
                                           plane_half_, stamp_, cfg_.world_frame));
      });
  path_pub_ = pnh_.advertise<visualization_msgs::Marker>(
      "path", 10, [this](const ros::SingleSubscriberPublisher& peer) {
        peer.publish(ros_conv::pathMarker(path_, path_width_, stamp_, cfg_.world_frame));
      });

  std::string error;
  if (!startEpisode(task_, cfg_.seed, error)) throw ConfigError(error);
  dt_ = env_->controlDt();

  cmd_sub_ =
      pnh_.subscribe("command", 10, &SimNode::onCommand, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = pnh_.advertiseService("reset", &SimNode::onReset, this);
  set_task_srv_ = pnh_.advertiseService("set_task", &SimNode::onSetTask, this);
  pause_srv_ = pnh_.advertiseService("pause", &SimNode::onPause, this);
  get_observation_srv_ = pnh_.advertiseService("get_observation", &SimNode::onGetObservation, this);
  if (cfg_.mode == SimMode::Realtime) {
    step_timer_ = nh_.createWallTimer(ros::WallDuration(dt_ / cfg_.realtime_factor),
                                      &SimNode::onStepTimer, this);
  }
  if (cfg_.marker_rate > 0) {
    marker_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / cfg_.marker_rate),
                                        &SimNode::onMarkerTimer, this);
  }
  if (scene_rate_ > 0) {
    scene_timer_ =
        pnh_.createWallTimer(ros::WallDuration(1.0 / scene_rate_), &SimNode::onSceneTimer, this);
  }
  ROS_INFO("sim_node: robot %s, family %s, task [%s], mode %s (control dt %.4f s)",
           cfg_.robot.c_str(), cfg_.family.c_str(),
           joinStrings([&] {
             std::vector<std::string> s;
             for (double v : task_) s.push_back(std::to_string(v));
             return s;
           }())
               .c_str(),
           toString(cfg_.mode), dt_);
}

bool SimNode::throttle(ros::WallTime& last) const {
  const ros::WallTime now = ros::WallTime::now();
  if (!last.isZero() && (now - last).toSec() < 1.0) return false;
  last = now;
  return true;
}

bool SimNode::tick(bool peer) {
  ++ticks_;
  // Before the first reset the control dt is not known yet; the model is compiled by then.
  stamp_ = ros_conv::simTime(ticks_, env_->controlDt());
  // Every reset is published, so other nodes' clocks never lag by a whole episode.
  const bool reset = env_->episodeStep() == 0;
  bool due = clock_period_ <= 0 || last_clock_.isZero() || reset ||
             (stamp_ - last_clock_).toSec() >= clock_period_ - 1e-9;
  if (due && peer && colocated_period_ > 0 && !reset) {
    const ros::WallTime now = ros::WallTime::now();
    due = last_colocated_.isZero() || (now - last_colocated_).toSec() >= colocated_period_;
    if (due) last_colocated_ = now;
  }
  if (due) publishClock();
  return due;
}

void SimNode::publishClock() {
  last_clock_ = stamp_;
  if (!cfg_.publish_clock) return;
  auto c = boost::make_shared<rosgraph_msgs::Clock>();
  c->clock = stamp_;
  clock_pub_.publish(c);
}

bool SimNode::startEpisode(const TaskParams& params, std::uint64_t seed, std::string& error) {
  try {
    env_->family().validate(params);
    env_->reset(params, seed);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  task_ = params;
  ++episodes_;
  waiting_reset_ = false;
  last_reason_.clear();
  stepped_ = false;
  // A reset is a tick too: sim time moves forward (never back), and tf never sees two poses
  // with one stamp.
  tick();
  publishState(nullptr);
  publishMarkers();
  recordPath(true);
  scene_sent_ = false;
  publishScene(true);
  publishPath();
  return true;
}

void SimNode::publishState(const StepResult* result) {
  unpublished_ = false;
  ros_conv::ObsInfo info{episodes_ - 1, static_cast<std::uint32_t>(env_->episodeStep()), result};
  // Published by shared pointer (here and below): a peer in the same process (the nodelets)
  // gets this very message, no serialization.
  obs_pub_.publish(boost::make_shared<mlps_msgs::Observation>(ros_conv::toObservationMsg(
      env_->observation(), env_->layout(), info, stamp_, cfg_.world_frame)));
  // After an unstable step MuJoCo's state is garbage; the observation is the last finite one.
  const bool unstable = result && result->reason == "unstable";
  if (tf_ && !unstable) {
    tf_->sendTransform(ros_conv::baseTransform(env_->robot(), env_->data(), stamp_,
                                               cfg_.world_frame, cfg_.base_frame));
  }
}

void SimNode::publishMarkers() {
  auto arr =
      ros_conv::sceneMarkers(env_->scene(), env_->model(), env_->data(), stamp_, cfg_.world_frame);
  visualization_msgs::Marker robot;
  robot.header = arr.markers.front().header;
  robot.ns = "robot";
  robot.id = static_cast<int>(arr.markers.size());
  robot.type = visualization_msgs::Marker::SPHERE;
  const Eigen::Vector3d p = env_->robot().basePosition(env_->data());
  if (p.allFinite()) {
    robot.pose.position.x = p.x();
    robot.pose.position.y = p.y();
    robot.pose.position.z = p.z();
    robot.pose.orientation.w = 1.0;
    robot.scale.x = robot.scale.y = robot.scale.z = 0.6;
    robot.color.r = 0.9f;
    robot.color.g = 0.3f;
    robot.color.b = 0.1f;
    robot.color.a = 1.0f;
    arr.markers.push_back(robot);
  }
  marker_pub_.publish(arr);
}

void SimNode::recordPath(bool restart) {
  if (restart) {
    path_.clear();
    if (path_width_ <= 0) {  // automatic: a fifth of the robot's size
      const mjModel* m = env_->model();
      for (int g = 0; g < m->ngeom && path_width_ <= 0; ++g)
        if (m->body_weldid[m->geom_bodyid[g]] != 0) path_width_ = 0.2 * m->geom_rbound[g];
      if (path_width_ <= 0) path_width_ = 0.05;
    }
    plane_half_ = std::max(10.0, 2.0 * env_->model()->stat.extent);  // infinite planes
  }
  const Eigen::Vector3d p = env_->robot().basePosition(env_->data());
  if (!p.allFinite()) return;
  if (!path_.empty() && (p - path_.back()).norm() < 0.5 * path_width_) return;
  // Bounded: past 20000 points every other one goes (the shape stays, the detail halves).
  if (path_.size() >= 20000) {
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < path_.size(); i += 2) kept.push_back(path_[i]);
    path_.swap(kept);
  }
  path_.push_back(p);
  path_changed_ = true;
}

void SimNode::publishScene(bool full) {
  if (scene_pub_.getNumSubscribers() == 0) return;
  scene_pub_.publish(ros_conv::geomMarkers(listGeoms(env_->model(), env_->data(), !full), full,
                                           plane_half_, stamp_, cfg_.world_frame));
  if (full) scene_sent_ = true;
}

void SimNode::publishPath() {
  if (path_pub_.getNumSubscribers() == 0) return;
  path_pub_.publish(ros_conv::pathMarker(path_, path_width_, stamp_, cfg_.world_frame));
  path_changed_ = false;
}

void SimNode::onSceneTimer(const ros::WallTimerEvent&) {
  // A scene missed at a reset (no subscriber then) goes out whole once someone listens.
  publishScene(!scene_sent_);
  if (path_changed_) publishPath();
}

void SimNode::fillState(ColocatedState* out) const {
  out->episode = episodes_ - 1;
  out->step = static_cast<std::uint32_t>(env_->episodeStep());
  out->obs = env_->observation();
  out->after_reset = !stepped_;
  out->result = stepped_ ? last_result_ : StepResult{};
  out->stamp_ns = static_cast<std::int64_t>(stamp_.toNSec());
}

void SimNode::peerState(ColocatedState* out, ObsLayout* layout, std::string* frame_id) const {
  fillState(out);
  *layout = env_->layout();
  *frame_id = cfg_.world_frame;
}

ColocatedSim::Step SimNode::peerStep(const std::vector<double>& action, ColocatedState* out,
                                     std::string* why) {
  *why = ros_conv::actionError(action, env_->actionDim());
  if (why->empty() && !peerLockstep()) *why = "realtime mode: it steps on its own timer";
  if (why->empty() && paused_) *why = "paused (call ~pause with pause: false)";
  if (why->empty() && waiting_reset_)
    *why = "the episode ended (" + last_reason_ + "); call ~reset";
  if (why->empty() && !step(action, out)) *why = "the step failed (see sim_node's log)";
  return why->empty() ? ColocatedSim::Step::Stepped : ColocatedSim::Step::Refused;
}

void SimNode::peerPublish() {
  if (!unpublished_ || !stepped_) return;
  if (last_clock_ != stamp_) publishClock();
  publishState(&last_result_);
}

bool SimNode::step(const std::vector<double>& action, ColocatedState* peer) {
  // No subscriber (a bag recorder counts as one): nothing to build, it would go nowhere.
  const bool transition = cfg_.publish_transitions && transition_pub_.getNumSubscribers() > 0;
  std::vector<double> obs;
  if (transition) obs = env_->observation();
  StepResult r;
  try {
    r = env_->step(action);
  } catch (const std::exception& e) {
    // Validated before; anything here is a core bug, reported but not fatal for the graph.
    MLPS_ERROR_THROTTLE_WALL(1.0, "sim_node: step failed: %s", e.what());
    return false;
  }
  const bool due = tick(peer != nullptr);
  last_result_ = r;
  stepped_ = true;
  // A peer's steps go out with /clock (kColocatedRate): in lockstep one message per step to
  // every other node would cost more than the step. Every episode end goes out.
  if (peer && r.done && !due) publishClock();
  if (!peer || due || r.done)
    publishState(&r);
  else
    unpublished_ = true;
  recordPath(false);
  if (peer) fillState(peer);
  if (transition) {
    mlps_msgs::Transition t;
    t.header.stamp = stamp_;
    t.header.frame_id = cfg_.world_frame;
    t.robot = cfg_.robot;
    t.family = cfg_.family;
    t.episode = episodes_ - 1;
    t.task_id = task_id_;
    t.phase = phase_;
    t.visit = visit_;
    t.step = static_cast<std::uint32_t>(env_->episodeStep());
    t.obs = std::move(obs);
    t.action = action;
    t.reward = r.reward;
    t.next_obs = env_->observation();
    t.done = r.done;
    t.success = r.success;
    t.reason = r.reason;
    transition_pub_.publish(boost::make_shared<mlps_msgs::Transition>(std::move(t)));
  }
  if (!r.done) return true;
  // At most one line a second: a collector in lockstep ends several episodes a second.
  MLPS_INFO_THROTTLE_WALL(1.0, "sim_node: episode %lu ended after %d steps: %s",
                          static_cast<unsigned long>(episodes_ - 1), env_->episodeStep(),
                          r.reason.c_str());
  if (r.reason == "unstable")
    MLPS_WARN_THROTTLE_WALL(1.0, "sim_node: unstable simulation step; the episode ended");
  last_reason_ = r.reason;
  waiting_reset_ = true;
  if (cfg_.auto_reset) {
    std::string error;
    if (!startEpisode(task_, cfg_.seed + episodes_, error))
      MLPS_ERROR_THROTTLE_WALL(1.0, "sim_node: auto reset failed: %s", error.c_str());
  }
  return true;
}

void SimNode::onCommand(const mlps_msgs::Command::ConstPtr& msg) {
  std::string error;
  auto action = ros_conv::commandToAction(*msg, env_->actionDim(), error);
  if (!action) {
    const bool length = msg->data.size() != held_.size();
    if (throttle(length ? last_length_error_ : last_value_error_)) {
      ROS_ERROR("sim_node: rejected %s: %s", pnh_.resolveName("command").c_str(), error.c_str());
    }
    return;
  }
  if (cfg_.mode == SimMode::Realtime) {
    held_ = *action;
    return;
  }
  if (paused_ || waiting_reset_) {
    if (throttle(last_warn_)) {
      ROS_WARN("sim_node: command ignored: %s",
               paused_ ? "paused (call ~pause with pause: false)"
                       : ("the episode ended (" + last_reason_ + "); call ~reset").c_str());
    }
    return;
  }
  step(*action);
}

void SimNode::onStepTimer(const ros::WallTimerEvent&) {
  // After an episode end the timer idles until ~reset (the end itself was logged once).
  if (paused_ || waiting_reset_) return;
  step(held_);
}

void SimNode::onMarkerTimer(const ros::WallTimerEvent&) { publishMarkers(); }

bool SimNode::onReset(mlps_msgs::ResetEnv::Request& req, mlps_msgs::ResetEnv::Response& res) {
  TaskParams params = task_;
  if (!req.hidden_params.empty()) {
    params = req.hidden_params;
  } else if (req.use_seed) {
    Rng rng(req.seed);
    params = env_->family().sample(rng);
  }
  const std::uint64_t seed = req.use_seed ? req.seed : cfg_.seed + episodes_;
  std::string error;
  res.success = startEpisode(params, seed, error);
  if (res.success) phase_ = req.phase;
  res.message = res.success ? "episode " + std::to_string(episodes_ - 1) + " started" : error;
  ros_conv::ObsInfo info{episodes_ - 1, static_cast<std::uint32_t>(env_->episodeStep()), nullptr};
  res.observation = ros_conv::toObservationMsg(env_->observation(), env_->layout(), info, stamp_,
                                               cfg_.world_frame);
  if (!res.success) ROS_ERROR("sim_node: reset rejected: %s", error.c_str());
  return true;
}

bool SimNode::onSetTask(mlps_msgs::SetTask::Request& req, mlps_msgs::SetTask::Response& res) {
  TaskParams params = req.hidden_params;
  if (params.empty()) {
    Rng rng(req.seed);
    params = env_->family().sample(rng);
  }
  std::string error;
  res.success = startEpisode(params, cfg_.seed + episodes_, error);
  if (res.success) {
    task_id_ = req.task_id;
    phase_ = req.phase;
    ++visit_;
  }
  res.message = res.success ? "task " + std::to_string(task_id_) + " set" : error;
  res.hidden_params = task_;
  ros_conv::ObsInfo info{episodes_ - 1, static_cast<std::uint32_t>(env_->episodeStep()), nullptr};
  res.observation = ros_conv::toObservationMsg(env_->observation(), env_->layout(), info, stamp_,
                                               cfg_.world_frame);
  if (!res.success) ROS_ERROR("sim_node: set_task rejected: %s", error.c_str());
  return true;
}

bool SimNode::onGetObservation(mlps_msgs::GetObservation::Request&,
                               mlps_msgs::GetObservation::Response& res) {
  // As the observation message of the current state would carry it (with the outcome of the
  // step that led here, none right after a reset).
  ros_conv::ObsInfo info{episodes_ - 1, static_cast<std::uint32_t>(env_->episodeStep()),
                         stepped_ ? &last_result_ : nullptr};
  res.observation = ros_conv::toObservationMsg(env_->observation(), env_->layout(), info, stamp_,
                                               cfg_.world_frame);
  return true;
}

bool SimNode::onPause(mlps_msgs::Pause::Request& req, mlps_msgs::Pause::Response& res) {
  paused_ = req.pause;
  res.paused = paused_;
  ROS_INFO("sim_node: %s", paused_ ? "paused" : "running");
  return true;
}

}  // namespace mlps_sim
