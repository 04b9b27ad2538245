// trainer_node: MLPS training from recorded transitions (the learner of the actor-learner path).
// Consumes mlps_msgs/Transition from topics (live, any number of sim_node + collector pairs)
// and/or bag files (rosbag C++ API), fills per-task replay buffers (task = Transition.task_id)
// and runs StreamTrainer rounds, i.e. mlps_train's updates; every `artifact_every` rounds it
// writes the skill artifact and a checkpoint atomically, which skill_server hot-reloads.
// The artifact's z bounds are computed as mlps_train computes them (bounds: meta_test): repeated
// meta-tests of the new actor and encoder in an in-process copy of the env, over the collectors'
// tasks (re-drawn as sim_node's ~set_task draws them from task_seed + id).
#pragma once

#include <mlps_msgs/Transition.h>
#include <ros/ros.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mlps_skills/learning/stream_trainer.h"

namespace mlps_skills {

struct TrainerNodeConfig {
  std::string skill_config;  // config/skills/<name>.yaml (mlps_train's format)
  std::string profile;       // a profile of that file ("" = the file's)
  std::vector<std::string> topics{"/sim/transition"};  // [] = bags only
  std::vector<std::string> bags;                       // read first, in order
  std::string bag_topic = "";  // only this topic of the bags ("" = every Transition topic)
  std::string out_dir = "/tmp/mlps_trainer";  // <out_dir>/<name> (artifact), checkpoint/
  int artifact_every = 1;                     // rounds between artifact + checkpoint writes
  int max_rounds = 0;                         // stop after this many rounds (0: run until shutdown)
  std::string bounds =
      "meta_test";  // meta_test (Sec. 3.2, in-process rollouts) | prior (+-bounds_sigma)
  unsigned long task_seed =
      1000;  // the collectors' task_seed: task id i = sample(Rng(task_seed + i))
  StreamTrainerConfig stream;
};
// Keys: the above and StreamTrainerConfig's. Throws ConfigError.
TrainerNodeConfig readTrainerNodeConfig(const mlps_sim::ConfigReader& r);

class TrainerNode {
 public:
  static TrainerNodeConfig loadConfig(const ros::NodeHandle& pnh);
  TrainerNode(ros::NodeHandle nh, TrainerNodeConfig cfg);
  // Reads the bags (exit code 1 when one does not fit the skill), then trains while ros::ok();
  // returns the process exit code.
  int run();
  std::string artifactDir() const;

 private:
  void onTransition(const mlps_msgs::Transition::ConstPtr& m);
  void add(const mlps_msgs::Transition& m);
  // Reads every bag; false (logged) when one is refused.
  bool readBags();
  // The artifact with its bounds (see `bounds`), written atomically; returns a log line.
  std::string writeArtifact();

  ros::NodeHandle nh_;
  TrainerNodeConfig cfg_;
  SkillTrainConfig train_cfg_;
  std::unique_ptr<StreamTrainer> trainer_;
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;
  std::deque<mlps_msgs::Transition::ConstPtr> queue_;
  long rejected_ = 0;
};

}  // namespace mlps_skills
