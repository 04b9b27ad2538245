// hps_trainer_node: trains an HPS (or baseline) agent from the high-level transitions hps_node
// records (mlps_msgs/HpsTransition on ~transition with record: true), with hps_train's agent,
// replay and update schedule (HpsStreamTrainer), and writes <out_dir>/artifact atomically every
// artifact_every transitions, in the format hps_node loads.
#pragma once

#include <mlps_msgs/HpsTransition.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "mlps_hps/stream_trainer.h"

namespace mlps_hps {

class HpsTrainerNode {
 public:
  // Throws ConfigError naming key and value.
  static HpsTrainerNodeConfig loadConfig(const ros::NodeHandle& pnh);
  HpsTrainerNode(ros::NodeHandle nh, HpsTrainerNodeConfig cfg);
  // Trains on arriving transitions while ros::ok() (or up to max_transitions); exit code.
  int run();

 private:
  void onTransition(const mlps_msgs::HpsTransition::ConstPtr& m);

  HpsTrainerNodeConfig cfg_;
  std::unique_ptr<HpsStreamTrainer> trainer_;
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<mlps_msgs::HpsTransition::ConstPtr> queue_;
  long rejected_ = 0;
};

}  // namespace mlps_hps
