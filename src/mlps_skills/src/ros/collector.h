// collector: drives one sim_node through exploration episodes per task, as PEARL's data
// collection does: ~set_task (task id i, task sampled from task_seed + i), then a TaskVisit
// (collection.h): episodes with z from the prior N(0, I), then from the posterior of the
// context collected so far in this visit, inferred by the artifact's encoder. It acts with the
// latest artifact's actor and encoder (both reloaded when the trainer rewrites it) or uniformly
// at random before one exists. sim_node publishes the Transitions that trainer_node (live) or
// rosbag (record.launch) consume; the collector only acts.
#pragma once

#include <mlps_msgs/Observation.h>
#include <ros/ros.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <random>
#include <string>

#include "mlps_skills/learning/collection.h"
#include "mlps_skills/runtime/learned_skill.h"

namespace mlps_skills {

struct CollectorConfig {
  std::string sim = "sim";         // sim_node namespace (relative: inside the collector's ns)
  int tasks = 4;                   // task ids 0 .. tasks - 1
  int first_task = 0;              // this collector's first id (two collectors split the tasks)
  unsigned long task_seed = 1000;  // task i is sampled by sim_node from seed task_seed + i
  CollectionSchedule schedule;     // steps_prior, steps_posterior, steps_extra_posterior per visit
  int rounds = 1;                  // passes over the tasks (0: until shutdown)
  std::string artifact;            // "" or not yet written: uniform random actions
  unsigned long seed = 0;
  double step_timeout = 5.0;
  // Pacing (0: off, collect at the sim's pace). After one pass over its tasks (the initial data,
  // started once the learner subscribes to the transitions) the collector waits for the
  // trainer's first artifact, then, after every this many task visits, for a new one: with
  // trainer_node's new_transitions_per_round, mlps_train's loop of collection and updates (it
  // visits tasks_per_iteration tasks per iteration) with the collection spread over processes.
  int visits_per_artifact = 0;
  double artifact_timeout = 600.0;  // s to wait for a new artifact before giving up (exit 1)
  double initial_wait = 30.0;       // s without a first artifact before another initial pass
};
CollectorConfig readCollectorConfig(const mlps_sim::ConfigReader& r);

class Collector {
 public:
  static CollectorConfig loadConfig(const ros::NodeHandle& pnh);
  Collector(ros::NodeHandle nh, CollectorConfig cfg);
  int run();  // exit code

 private:
  void onObservation(const mlps_msgs::Observation::ConstPtr& m);
  // One episode with z (empty: none) to its end; recorded into `e`.
  bool episode(int task, const mlps_msgs::Observation& first, const std::vector<double>& z,
               Episode& e);
  bool visit(int task);
  void action(const mlps_msgs::Observation& o, std::vector<double>& a);
  void refreshPolicy();
  // Pacing: before a task visit, wait while pacer_ says so.
  bool awaitArtifact();
  bool learnerSubscribed() const;  // someone subscribes to the sim's transition topic

  ros::NodeHandle nh_;
  CollectorConfig cfg_;
  ArtifactPacer pacer_;  // pacing: when the next visit may start (collection.h)
  ros::Publisher cmd_pub_;
  ros::Subscriber obs_sub_;
  ros::ServiceClient set_task_, reset_;
  std::mutex mutex_;
  std::condition_variable cv_;
  mlps_msgs::Observation::ConstPtr latest_;
  std::unique_ptr<LearnedSkill> policy_;
  ArtifactEncoder encoder_;  // of the same artifact generation as policy_
  ArtifactStamp loaded_;
  bool bound_ = false;
  at::Generator gen_;  // z draws
  std::mt19937_64 rng_;
  long steps_ = 0, episodes_ = 0, posterior_episodes_ = 0;
};

}  // namespace mlps_skills
