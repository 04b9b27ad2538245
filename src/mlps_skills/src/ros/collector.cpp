#include "collector.h"

#include <mlps_msgs/Command.h>
#include <mlps_msgs/ResetEnv.h>
#include <mlps_msgs/SetTask.h>

#include <chrono>
#include <filesystem>

#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/ros/xmlrpc_yaml.h"

namespace mlps_skills {

CollectorConfig readCollectorConfig(const mlps_sim::ConfigReader& r) {
  CollectorConfig c;
  r.get("sim", c.sim);
  r.get("tasks", c.tasks, 1, 1000000);
  r.get("first_task", c.first_task, 0, 1000000);
  r.get("task_seed", c.task_seed);
  r.get("episodes_per_task", c.episodes_per_task, 1, 1000000);
  r.get("rounds", c.rounds, 0, 100000000);
  r.get("artifact", c.artifact);
  r.get("seed", c.seed);
  r.get("step_timeout", c.step_timeout, 0.01, 3600.0);
  r.rejectUnknownKeys();
  return c;
}

CollectorConfig Collector::loadConfig(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue params;
  YAML::Node root(YAML::NodeType::Map);
  if (ros::param::get(pnh.getNamespace(), params)) root = mlps_sim::ros_conv::xmlRpcToYaml(params);
  try {
    return readCollectorConfig(mlps_sim::ConfigReader(root, ""));
  } catch (const mlps_sim::ConfigError& e) {
    throw mlps_sim::ConfigError("collector parameters under " + pnh.getNamespace() + ": " + e.what());
  }
}

Collector::Collector(ros::NodeHandle nh, CollectorConfig cfg) : nh_(nh), cfg_(std::move(cfg)), rng_(cfg_.seed) {
  cmd_pub_ = nh_.advertise<mlps_msgs::Command>(cfg_.sim + "/command", 10);
  obs_sub_ = nh_.subscribe(cfg_.sim + "/observation", 10, &Collector::onObservation, this,
                           ros::TransportHints().tcpNoDelay());
  set_task_ = nh_.serviceClient<mlps_msgs::SetTask>(cfg_.sim + "/set_task");
  reset_ = nh_.serviceClient<mlps_msgs::ResetEnv>(cfg_.sim + "/reset");
}

void Collector::onObservation(const mlps_msgs::Observation::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = m;
  }
  cv_.notify_all();
}

void Collector::refreshPolicy() {
  if (cfg_.artifact.empty() || !std::filesystem::exists(cfg_.artifact + "/skill.yaml")) return;
  try {
    if (!policy_) {
      LearnedSkillConfig c;
      c.artifact = cfg_.artifact;
      c.deterministic = false;  // exploration: sample the tanh-Gaussian
      c.seed = cfg_.seed;
      policy_ = std::make_unique<LearnedSkill>(c);
      bound_ = false;
      ROS_INFO("collector: acting with %s", cfg_.artifact.c_str());
    } else if (policy_->reloadIfChanged() && policy_->applyStaged()) {
      ROS_INFO("collector: reloaded %s (generation %d)", cfg_.artifact.c_str(), policy_->generation());
    }
  } catch (const std::exception& e) {
    ROS_WARN("collector: keeping the current policy: %s", e.what());
  }
}

void Collector::action(const mlps_msgs::Observation& o, std::vector<double>& a) {
  if (policy_) {
    if (!bound_) {
      policy_->bind(mlps_sim::ros_conv::layoutFromMsg(o.layout));
      bound_ = true;
    }
    policy_->act(o.data, a);
    return;
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : a) v = u(rng_);
}

bool Collector::episode(int task, const mlps_msgs::Observation& first) {
  refreshPolicy();
  if (policy_) {  // z from the prior, one per episode
    std::normal_distribution<double> n;
    std::vector<double> z(policy_->info().z_dim);
    for (auto& v : z) v = n(rng_);
    policy_->begin(z);
  }
  // The robot's action dim is not in the observation: the policy's, else the first command's
  // length that sim_node accepts is the point robot's 2 (set `artifact` for other robots).
  std::vector<double> a(policy_ ? policy_->meta().action_dim : 2, 0.0);
  mlps_msgs::Observation::ConstPtr obs = boost::make_shared<mlps_msgs::Observation>(first);
  while (ros::ok() && !obs->done) {
    action(*obs, a);
    mlps_msgs::Command c;
    c.data = a;
    cmd_pub_.publish(c);
    std::unique_lock<std::mutex> lock(mutex_);
    const auto ep = obs->episode;
    const auto st = obs->step;
    if (!cv_.wait_for(lock, std::chrono::duration<double>(cfg_.step_timeout), [&] {
          return latest_ && latest_->episode == ep && latest_->step == st + 1;
        })) {
      ROS_ERROR("collector: no observation from %s within %.1f s (task %d)", cfg_.sim.c_str(),
                cfg_.step_timeout, task);
      return false;
    }
    obs = latest_;
    ++steps_;
  }
  ++episodes_;
  return true;
}

int Collector::run() {
  if (!set_task_.waitForExistence(ros::Duration(30))) {
    ROS_ERROR("collector: no %s/set_task", nh_.resolveName(cfg_.sim).c_str());
    return 1;
  }
  const auto deadline = ros::WallTime::now() + ros::WallDuration(30);
  while (ros::ok() && cmd_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.02).sleep();
  for (int round = 0; ros::ok() && (cfg_.rounds == 0 || round < cfg_.rounds); ++round) {
    for (int i = 0; i < cfg_.tasks && ros::ok(); ++i) {
      const int task = cfg_.first_task + i;
      mlps_msgs::SetTask st;
      st.request.task_id = static_cast<std::uint32_t>(task);
      st.request.seed = cfg_.task_seed + static_cast<unsigned long>(task);
      if (!set_task_.call(st) || !st.response.success) {
        ROS_ERROR("collector: set_task %d failed: %s", task, st.response.message.c_str());
        return 1;
      }
      mlps_msgs::Observation first = st.response.observation;
      for (int e = 0; e < cfg_.episodes_per_task && ros::ok(); ++e) {
        if (e > 0) {
          mlps_msgs::ResetEnv r;  // same task, next reset-noise seed
          if (!reset_.call(r) || !r.response.success) {
            ROS_ERROR("collector: reset failed: %s", r.response.message.c_str());
            return 1;
          }
          first = r.response.observation;
        }
        if (!episode(task, first)) return 1;
      }
    }
    ROS_INFO("collector: round %d done: %ld episodes, %ld steps", round + 1, episodes_, steps_);
  }
  return 0;
}

}  // namespace mlps_skills
