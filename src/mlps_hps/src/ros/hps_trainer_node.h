// hps_trainer_node: trains an HPS (or baseline) agent from the high-level transitions hps_node
// records (mlps_msgs/HpsTransition on ~transition with record: true), from topics (live) and/or
// bag files (rosbag record of that topic; read first, each checked whole before any update), with
// hps_train's agent, replay and update schedule (HpsStreamTrainer), and writes <out_dir>/artifact
// atomically every artifact_every transitions, in the format hps_node loads.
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
  // Trains on the bags (exit code 1 when one does not fit the experiment), then on arriving
  // transitions while ros::ok() (or up to max_transitions; bags only: to the bags' end); exit code.
  int run();

 private:
  void onTransition(const mlps_msgs::HpsTransition::ConstPtr& m);
  // Every bag's transitions, each bag checked whole first; false (logged) when one is refused.
  bool readBags();
  // Adds one transition (logs artifact writes); true once max_transitions are in.
  bool add(const mlps_msgs::HpsTransition& m);
  // The final artifact, logged with `why`; exit code 0.
  int finish(const std::string& why);

  HpsTrainerNodeConfig cfg_;
  std::unique_ptr<HpsStreamTrainer> trainer_;
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<mlps_msgs::HpsTransition::ConstPtr> queue_;
  long rejected_ = 0;
};

}  // namespace mlps_hps
