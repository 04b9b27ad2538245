#include "collector.h"
#include "mlps_sim/common/threads.h"
#include "mlps_skills/learning/rollout.h"

#include <mlps_msgs/Command.h>
#include <mlps_msgs/ResetEnv.h>
#include <mlps_msgs/SetTask.h>
#include <mlps_msgs/Transition.h>
#include <ros/master.h>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <chrono>
#include <filesystem>

#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/ros/node_params.h"

namespace mlps_skills {

namespace {

// Transition PHASE_* of a visit's phase (Prior = 0 -> PHASE_PRIOR = 1).
std::uint8_t phaseCode(CollectionPhase p) {
  static_assert(
      static_cast<int>(CollectionPhase::Prior) + 1 == mlps_msgs::Transition::PHASE_PRIOR &&
          static_cast<int>(CollectionPhase::ExtraPosterior) + 1 ==
              mlps_msgs::Transition::PHASE_EXTRA_POSTERIOR,
      "CollectionPhase and Transition PHASE_* disagree");
  return static_cast<std::uint8_t>(static_cast<int>(p) + 1);
}

}  // namespace

CollectorConfig readCollectorConfig(const mlps_sim::ConfigReader& r) {
  CollectorConfig c;
  r.get("sim", c.sim);
  r.get("tasks", c.tasks, 1, 1000000);
  r.get("first_task", c.first_task, 0, 1000000);
  r.get("task_seed", c.task_seed);
  r.get("steps_prior", c.schedule.steps_prior, 0, 100000000);
  r.get("steps_posterior", c.schedule.steps_posterior, 0, 100000000);
  r.get("steps_extra_posterior", c.schedule.steps_extra_posterior, 0, 100000000);
  if (c.schedule.total() <= 0)
    r.fail("steps_prior", std::to_string(c.schedule.steps_prior),
           "steps_prior + steps_posterior + steps_extra_posterior > 0");
  r.get("rounds", c.rounds, 0, 100000000);
  r.get("artifact", c.artifact);
  r.get("seed", c.seed);
  r.get("step_timeout", c.step_timeout, 0.01, 3600.0);
  r.get("visits_per_artifact", c.visits_per_artifact, 0, 1000000);
  r.get("artifact_timeout", c.artifact_timeout, 0.1, 1e6);
  r.get("initial_wait", c.initial_wait, 0.1, 1e6);
  if (c.visits_per_artifact > 0 && c.artifact.empty())
    r.fail("visits_per_artifact", std::to_string(c.visits_per_artifact),
           "0 without an `artifact` to wait for");
  r.rejectUnknownKeys();
  return c;
}

CollectorConfig Collector::loadConfig(const ros::NodeHandle& pnh) {
  return mlps_sim::ros_conv::loadNodeConfig(pnh, "collector", &readCollectorConfig);
}

Collector::Collector(ros::NodeHandle nh, CollectorConfig cfg)
    : nh_(nh),
      cfg_(std::move(cfg)),
      pacer_(PacingConfig{cfg_.tasks, cfg_.visits_per_artifact, cfg_.artifact_timeout,
                          cfg_.initial_wait}),
      gen_(at::make_generator<at::CPUGeneratorImpl>(cfg_.seed + 1)),
      rng_(cfg_.seed) {
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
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
  if (cfg_.artifact.empty()) return;
  const ArtifactStamp before = artifactStamp(cfg_.artifact);
  if (!before.exists || before == loaded_) return;
  try {
    // Actor and encoder from one generation of the artifact: load both, and keep them only if
    // the trainer did not replace the artifact in between (else: the next episode retries).
    LearnedSkillConfig c;
    c.artifact = cfg_.artifact;
    c.deterministic = false;  // exploration: sample the tanh-Gaussian
    c.seed = cfg_.seed + static_cast<std::uint64_t>(episodes_);
    auto policy = std::make_unique<LearnedSkill>(c);
    ArtifactEncoder enc = loadArtifactEncoder(loadArtifact(cfg_.artifact));
    if (artifactStamp(cfg_.artifact) != before) return;
    const bool first = !policy_;
    policy_ = std::move(policy);
    encoder_ = std::move(enc);
    loaded_ = before;
    bound_ = false;
    ROS_INFO("collector: %s %s (z dim %d, %s)", first ? "acting with" : "reloaded",
             cfg_.artifact.c_str(), policy_->info().z_dim,
             encoder_.net ? "posterior z from its encoder" : "no encoder");
  } catch (const std::exception& e) {
    loaded_ = before;  // not retried until it changes again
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

bool Collector::episode(int task, const mlps_msgs::Observation& first, const std::vector<double>& z,
                        Episode& e) {
  if (policy_) policy_->begin(z);
  // The robot's action dim is not in the observation: the policy's, else the first command's
  // length that sim_node accepts is the point robot's 2 (set `artifact` for other robots).
  std::vector<double> a(policy_ ? policy_->meta().action_dim : 2, 0.0);
  // The encoder's context holds the policy's inputs only, as the trainer stores them.
  const std::vector<int> select = policy_ ? policy_->meta().policyIndices() : std::vector<int>{};
  e = Episode();
  e.obs_dim =
      select.empty() ? static_cast<int>(first.data.size()) : static_cast<int>(select.size());
  std::vector<float> row;
  e.act_dim = static_cast<int>(a.size());
  mlps_msgs::Observation::ConstPtr obs = boost::make_shared<mlps_msgs::Observation>(first);
  while (ros::ok() && !obs->done) {
    action(*obs, a);
    mlps_msgs::Command c;
    c.data = a;
    cmd_pub_.publish(c);
    mlps_msgs::Observation::ConstPtr next;
    {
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
      next = latest_;
    }
    // The episode as the encoder's context sees it (sim_node publishes the same Transition).
    selectObservation(obs->data, select, row);
    e.obs.insert(e.obs.end(), row.begin(), row.end());
    e.action.insert(e.action.end(), a.begin(), a.end());
    e.reward.push_back(static_cast<float>(next->reward));
    selectObservation(next->data, select, row);
    e.next_obs.insert(e.next_obs.end(), row.begin(), row.end());
    e.terminal.push_back(next->done && next->reason != "timeout" ? 1.0f : 0.0f);
    mlps_sim::StepResult r;  // booked as the in-process rollout books it
    r.reward = next->reward;
    r.done = next->done;
    r.success = next->success;
    r.reason = next->reason;
    recordStep(e, r);
    obs = next;
    ++steps_;
  }
  e.reason = obs->reason;
  ++episodes_;
  return true;
}

bool Collector::visit(int task) {
  TaskVisit v(cfg_.schedule);
  mlps_msgs::SetTask st;
  st.request.task_id = static_cast<std::uint32_t>(task);
  st.request.seed = cfg_.task_seed + static_cast<unsigned long>(task);
  st.request.phase = phaseCode(v.phase());
  if (!set_task_.call(st) || !st.response.success) {
    ROS_ERROR("collector: set_task %d failed: %s", task, st.response.message.c_str());
    return false;
  }
  mlps_msgs::Observation first = st.response.observation;
  while (ros::ok() && !v.done()) {
    if (v.episodes() > 0) {
      mlps_msgs::ResetEnv r;  // same task, next reset-noise seed
      r.request.phase = phaseCode(v.phase());
      if (!reset_.call(r) || !r.response.success) {
        ROS_ERROR("collector: reset failed: %s", r.response.message.c_str());
        return false;
      }
      first = r.response.observation;
    }
    refreshPolicy();
    std::vector<double> z;
    if (policy_) {
      z = v.nextZ(encoder_.net ? &encoder_ : nullptr, policy_->info().z_dim, gen_);
      const bool posterior =
          v.phase() != CollectionPhase::Prior && encoder_.net && !v.context().empty();
      if (posterior) ++posterior_episodes_;
    }
    Episode e;
    if (!episode(task, first, z, e)) return false;
    if (e.steps == 0) {
      ROS_ERROR("collector: task %d: the episode ended at once (%s)", task, e.reason.c_str());
      return false;
    }
    v.add(std::move(e));
  }
  return true;
}

bool Collector::awaitArtifact() {
  if (!pacer_.mustWait()) return true;
  const bool initial = pacer_.initial();
  const auto start = ros::WallTime::now();
  auto last_log = start;
  while (ros::ok()) {
    const double waited = (ros::WallTime::now() - start).toSec();
    switch (pacer_.poll(artifactStamp(cfg_.artifact), waited)) {
      case PaceDecision::Collect:
        return true;
      case PaceDecision::AnotherInitialPass:
        ROS_WARN("collector: no first artifact %s after %.0f s: another pass of initial data",
                 cfg_.artifact.c_str(), waited);
        return true;
      case PaceDecision::TimedOut:
        ROS_ERROR(
            "collector: no new artifact %s within %.0f s (artifact_timeout): is the trainer "
            "running?",
            cfg_.artifact.c_str(), cfg_.artifact_timeout);
        return false;
      case PaceDecision::Wait:
        break;
    }
    if ((ros::WallTime::now() - last_log).toSec() > 10.0) {
      ROS_INFO("collector: waiting %.0f s for the trainer's %s artifact", waited,
               initial ? "first" : "next");
      last_log = ros::WallTime::now();
    }
    ros::WallDuration(0.01).sleep();
  }
  return false;
}

bool Collector::learnerSubscribed() const {
  // The transitions go from sim_node to the learner (trainer_node or rosbag record); the master
  // lists who subscribed to them.
  const std::string topic = nh_.resolveName(cfg_.sim + "/transition");
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", request, response, payload, false)) return false;
  XmlRpc::XmlRpcValue& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i)
    if (static_cast<std::string>(subscribers[i][0]) == topic && subscribers[i][1].size() > 0)
      return true;
  return false;
}

int Collector::run() {
  if (!set_task_.waitForExistence(ros::Duration(30))) {
    ROS_ERROR("collector: no %s/set_task", nh_.resolveName(cfg_.sim).c_str());
    return 1;
  }
  const auto deadline = ros::WallTime::now() + ros::WallDuration(30);
  while (ros::ok() && cmd_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.02).sleep();
  if (cfg_.visits_per_artifact > 0) {
    // Paced: the initial pass is collected once, so nothing of it may go unheard.
    while (ros::ok() && !learnerSubscribed() && ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    if (!learnerSubscribed())
      ROS_WARN("collector: nobody subscribes to %s/transition yet; collecting anyway",
               cfg_.sim.c_str());
  }
  for (int round = 0; ros::ok() && (cfg_.rounds == 0 || round < cfg_.rounds); ++round) {
    for (int i = 0; i < cfg_.tasks && ros::ok(); ++i, pacer_.visited())
      if (!awaitArtifact() || !visit(cfg_.first_task + i)) return 1;
    ROS_INFO("collector: round %d done: %ld episodes (%ld with posterior z), %ld steps", round + 1,
             episodes_, posterior_episodes_, steps_);
  }
  return 0;
}

}  // namespace mlps_skills
