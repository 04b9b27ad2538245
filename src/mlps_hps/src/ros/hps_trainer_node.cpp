#include "hps_trainer_node.h"
#include "mlps_sim/common/threads.h"

#include <chrono>

#include "hps_conversions.h"
#include "mlps_sim/ros/bag_reader.h"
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
  ROS_INFO("hps_trainer_node: %s from [%s] and %zu bags, artifact %s every %d transitions",
           cfg_.experiment.c_str(), mlps_sim::joinStrings(cfg_.topics).c_str(), cfg_.bags.size(),
           trainer_->artifactDir().c_str(), cfg_.artifact_every);
}

void HpsTrainerNode::onTransition(const mlps_msgs::HpsTransition::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(m);
  }
  cv_.notify_one();
}

bool HpsTrainerNode::readBags() {
  // HpsStreamTrainer updates from start_steps on, as each transition comes in: every bag is read
  // and checked whole before the first of its transitions goes in.
  for (const auto& file : cfg_.bags) {
    std::vector<mlps_msgs::HpsTransition> msgs;
    std::string refused;
    const auto r = mlps_sim::ros_conv::readBagMessages<mlps_msgs::HpsTransition>(
        file, cfg_.bag_topic, [&](const mlps_msgs::HpsTransition& m) {
          msgs.push_back(m);
          const std::string why = trainer_->mismatch(ros_conv::transitionFromMsg(m), m.algorithm);
          if (refused.empty() && !why.empty())
            refused = "transition " + std::to_string(msgs.size()) + ": " + why;
        });
    if (!refused.empty()) {
      ROS_ERROR("hps_trainer_node: bag %s refused before any update (%s): %s", file.c_str(),
                cfg_.experiment.c_str(), refused.c_str());
      return false;
    }
    if (r.truncated)
      ROS_WARN("hps_trainer_node: bag %s is truncated: %s; training on its %ld transitions",
               file.c_str(), r.note.c_str(), r.messages);
    ROS_INFO("hps_trainer_node: %s: read %ld transitions", file.c_str(), r.messages);
    for (const auto& m : msgs)
      if (add(m)) return true;
  }
  return true;
}

bool HpsTrainerNode::add(const mlps_msgs::HpsTransition& m) {
  if (trainer_->add(ros_conv::transitionFromMsg(m)))
    ROS_INFO("hps_trainer_node: %lld transitions, %lld updates: wrote %s",
             static_cast<long long>(trainer_->transitions()),
             static_cast<long long>(trainer_->updates()), trainer_->artifactDir().c_str());
  return cfg_.max_transitions > 0 && trainer_->transitions() >= cfg_.max_transitions;
}

int HpsTrainerNode::finish(const std::string& why) {
  trainer_->writeArtifact();
  ROS_INFO("hps_trainer_node: done after %lld transitions (%lld updates, %s): %s",
           static_cast<long long>(trainer_->transitions()),
           static_cast<long long>(trainer_->updates()), why.c_str(),
           trainer_->artifactDir().c_str());
  return 0;
}

int HpsTrainerNode::run() {
  if (!readBags()) return 1;
  if (cfg_.max_transitions > 0 && trainer_->transitions() >= cfg_.max_transitions)
    return finish("max_transitions");
  if (cfg_.topics.empty()) return finish("the end of the bags");
  while (ros::ok()) {
    mlps_msgs::HpsTransition::ConstPtr m;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return !queue_.empty(); });
      if (queue_.empty()) continue;
      m = queue_.front();
      queue_.pop_front();
    }
    const std::string why = trainer_->mismatch(ros_conv::transitionFromMsg(*m), m->algorithm);
    if (!why.empty()) {
      ++rejected_;
      ROS_WARN_THROTTLE(5.0, "hps_trainer_node: transition refused: %s (%ld refused so far)",
                        why.c_str(), rejected_);
      continue;
    }
    if (add(*m)) return finish("max_transitions");
  }
  return 0;
}

}  // namespace mlps_hps
