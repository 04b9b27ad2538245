#include "hps_trainer_node.h"
#include "mlps_sim/common/threads.h"

#include <chrono>

#include "hps_conversions.h"
#include "mlps_sim/ros/node_params.h"

namespace mlps_hps {

HpsTrainerNodeConfig HpsTrainerNode::loadConfig(const ros::NodeHandle& pnh) {
  return mlps_sim::ros_conv::loadNodeConfig(pnh, "hps_trainer_node", &readHpsTrainerNodeConfig);
}

HpsTrainerNode::HpsTrainerNode(ros::NodeHandle nh, HpsTrainerNodeConfig cfg)
    : cfg_(std::move(cfg)) {
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  trainer_ = std::make_unique<HpsStreamTrainer>(loadExperiment(cfg_.experiment), cfg_.out_dir,
                                                cfg_.artifact_every);
  for (const auto& t : cfg_.topics)
    subs_.push_back(nh.subscribe(t, 1000, &HpsTrainerNode::onTransition, this));
  ROS_INFO("hps_trainer_node: %s from [%s], artifact %s every %d transitions",
           cfg_.experiment.c_str(), mlps_sim::joinStrings(cfg_.topics).c_str(),
           trainer_->artifactDir().c_str(), cfg_.artifact_every);
}

void HpsTrainerNode::onTransition(const mlps_msgs::HpsTransition::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(m);
  }
  cv_.notify_one();
}

int HpsTrainerNode::run() {
  while (ros::ok()) {
    mlps_msgs::HpsTransition::ConstPtr m;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return !queue_.empty(); });
      if (queue_.empty()) continue;
      m = queue_.front();
      queue_.pop_front();
    }
    try {
      if (trainer_->add(ros_conv::transitionFromMsg(*m)))
        ROS_INFO("hps_trainer_node: %lld transitions, %lld updates: wrote %s",
                 static_cast<long long>(trainer_->transitions()),
                 static_cast<long long>(trainer_->updates()), trainer_->artifactDir().c_str());
    } catch (const std::invalid_argument& e) {
      ROS_WARN_THROTTLE(5.0, "hps_trainer_node: %s (%ld refused so far)", e.what(), ++rejected_);
    }
    if (cfg_.max_transitions > 0 && trainer_->transitions() >= cfg_.max_transitions) {
      trainer_->writeArtifact();
      ROS_INFO("hps_trainer_node: done after %lld transitions (%lld updates): %s",
               static_cast<long long>(trainer_->transitions()),
               static_cast<long long>(trainer_->updates()), trainer_->artifactDir().c_str());
      return 0;
    }
  }
  return 0;
}

}  // namespace mlps_hps
