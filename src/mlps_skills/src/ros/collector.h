// collector: drives one sim_node through exploration episodes per task, as PEARL's data
// collection does: ~set_task (task id i, task sampled from task_seed + i), then episodes with z
// drawn from the prior N(0, I) per episode, acting with the latest artifact (reloaded when it
// changes) or uniformly at random before one exists. sim_node publishes the Transitions that
// trainer_node (live) or rosbag (record.launch) consume; the collector only acts.
#pragma once

#include <mlps_msgs/Observation.h>
#include <ros/ros.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <random>
#include <string>

#include "mlps_skills/learned_skill.h"

namespace mlps_skills {

struct CollectorConfig {
  std::string sim = "sim";       // sim_node namespace (relative: inside the collector's ns)
  int tasks = 4;                 // task ids 0 .. tasks - 1
  int first_task = 0;            // this collector's first id (two collectors split the tasks)
  unsigned long task_seed = 1000;  // task i is sampled by sim_node from seed task_seed + i
  int episodes_per_task = 2;
  int rounds = 1;                // passes over the tasks (0: until shutdown)
  std::string artifact;          // "" or not yet written: uniform random actions
  unsigned long seed = 0;
  double step_timeout = 5.0;
};
CollectorConfig readCollectorConfig(const mlps_sim::ConfigReader& r);

class Collector {
 public:
  static CollectorConfig loadConfig(const ros::NodeHandle& pnh);
  Collector(ros::NodeHandle nh, CollectorConfig cfg);
  int run();  // exit code

 private:
  void onObservation(const mlps_msgs::Observation::ConstPtr& m);
  bool episode(int task, const mlps_msgs::Observation& first);
  void action(const mlps_msgs::Observation& o, std::vector<double>& a);
  void refreshPolicy();

  ros::NodeHandle nh_;
  CollectorConfig cfg_;
  ros::Publisher cmd_pub_;
  ros::Subscriber obs_sub_;
  ros::ServiceClient set_task_, reset_;
  std::mutex mutex_;
  std::condition_variable cv_;
  mlps_msgs::Observation::ConstPtr latest_;
  std::unique_ptr<LearnedSkill> policy_;
  bool bound_ = false;
  std::mt19937_64 rng_;
  long steps_ = 0, episodes_ = 0;
};

}  // namespace mlps_skills
