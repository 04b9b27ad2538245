#include "trainer_node.h"
#include "mlps_sim/common/threads.h"

#include <torch/torch.h>

#include <unistd.h>

#include <filesystem>

#include "mlps_sim/ros/bag_reader.h"
#include "mlps_sim/ros/node_params.h"
#include "mlps_skills/artifacts/artifact_tools.h"

namespace mlps_skills {

TrainerNodeConfig readTrainerNodeConfig(const mlps_sim::ConfigReader& r) {
  TrainerNodeConfig c;
  r.get("skill_config", c.skill_config);
  if (c.skill_config.empty())
    r.fail("skill_config", "", "a skill training config file (config/skills/*.yaml)");
  r.get("profile", c.profile);
  r.get("topics", c.topics);
  r.get("bags", c.bags);
  r.get("bag_topic", c.bag_topic);
  r.get("out_dir", c.out_dir);
  r.get("artifact_every", c.artifact_every, 1, 1000000);
  r.get("max_rounds", c.max_rounds, 0, 100000000);
  r.getChoice("bounds", c.bounds, {"meta_test", "prior"});
  r.get("task_seed", c.task_seed);
  c.stream = readStreamTrainerConfig(r);
  if (c.topics.empty() && c.bags.empty()) r.fail("topics", "[]", "at least one topic or one bag");
  if (c.topics.empty() && c.stream.new_transitions_per_round > 0)
    r.fail("new_transitions_per_round", std::to_string(c.stream.new_transitions_per_round),
           "0 when training from bags only (topics: []): it paces live collectors");
  if (c.stream.new_transitions_per_round > 0 && c.artifact_every != 1)
    r.fail("artifact_every", std::to_string(c.artifact_every),
           "1 when new_transitions_per_round > 0 (paced collectors wait for each round's "
           "artifact, the round for their data)");
  r.rejectUnknownKeys();
  return c;
}

TrainerNodeConfig TrainerNode::loadConfig(const ros::NodeHandle& pnh) {
  return mlps_sim::ros_conv::loadNodeConfig(pnh, "trainer_node", &readTrainerNodeConfig);
}

TrainerNode::TrainerNode(ros::NodeHandle nh, TrainerNodeConfig cfg)
    : nh_(nh),
      cfg_(std::move(cfg)),
      train_cfg_(readSkillTrainConfig(cfg_.skill_config, cfg_.profile)) {
  trainer_ = std::make_unique<StreamTrainer>(train_cfg_, cfg_.stream);
  for (const auto& t : cfg_.topics)
    subs_.push_back(nh_.subscribe(t, 100000, &TrainerNode::onTransition, this));
  ROS_INFO("trainer_node: skill '%s' (%s x %s), %d tasks, %zu topics, %zu bags -> %s",
           train_cfg_.name.c_str(), train_cfg_.robot.c_str(), train_cfg_.family.c_str(),
           train_cfg_.mlps.train_tasks, cfg_.topics.size(), cfg_.bags.size(),
           artifactDir().c_str());
}

std::string TrainerNode::artifactDir() const { return cfg_.out_dir + "/" + train_cfg_.name; }

void TrainerNode::onTransition(const mlps_msgs::Transition::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back(m);
}

namespace {

StreamTransition fromMsg(const mlps_msgs::Transition& m) {
  StreamTransition t;
  t.robot = m.robot;
  t.family = m.family;
  t.task = static_cast<int>(m.task_id);
  t.obs = m.obs;
  t.action = m.action;
  t.next_obs = m.next_obs;
  t.reward = m.reward;
  t.done = m.done;
  t.success = m.success;
  t.reason = m.reason;
  if (m.phase != mlps_msgs::Transition::PHASE_UNKNOWN)
    t.phase = static_cast<CollectionPhase>(m.phase - 1);  // PHASE_PRIOR = 1 -> Prior = 0
  t.visit = m.visit;
  return t;
}

}  // namespace

void TrainerNode::add(const mlps_msgs::Transition& m) {
  std::string error;
  if (m.phase > mlps_msgs::Transition::PHASE_EXTRA_POSTERIOR) {
    if (rejected_++ % 1000 == 0)
      ROS_ERROR("trainer_node: transition dropped (%ld so far): phase %u is not a PHASE_*",
                rejected_, static_cast<unsigned>(m.phase));
    return;
  }
  if (!trainer_->add(fromMsg(m), error) && rejected_++ % 1000 == 0)
    ROS_ERROR("trainer_node: transition dropped (%ld so far): %s", rejected_, error.c_str());
}

bool TrainerNode::readBags() {
  for (const auto& file : cfg_.bags) {
    // A bag is refused at its first transition that does not fit the skill (another robot,
    // family or skill, other dims): before any update, since rounds start after the bags.
    std::string refused;
    long seen = 0;
    const auto r = mlps_sim::ros_conv::readBagMessages<mlps_msgs::Transition>(
        file, cfg_.bag_topic, [&](const mlps_msgs::Transition& m) {
          std::string error;
          ++seen;
          if (refused.empty() && !trainer_->add(fromMsg(m), error))
            refused = "transition " + std::to_string(seen) + " (" + m.robot + " x " + m.family +
                      ", task " + std::to_string(m.task_id) + "): " + error;
        });
    if (!refused.empty()) {
      ROS_ERROR("trainer_node: bag %s refused before any update: %s", file.c_str(),
                refused.c_str());
      return false;
    }
    if (r.truncated)
      ROS_WARN("trainer_node: bag %s is truncated: %s; training on its %ld transitions",
               file.c_str(), r.note.c_str(), r.messages);
    const std::string on = cfg_.bag_topic.empty() ? "" : " on " + cfg_.bag_topic;
    ROS_INFO("trainer_node: %s: read %ld transitions%s (%s)", file.c_str(), r.messages, on.c_str(),
             trainer_->readiness().c_str());
  }
  return true;
}

std::string TrainerNode::writeArtifact() {
  // Staged next to the artifact (".tmp-" names are skipped by skill directories), then saved
  // with its bounds in one atomic replace, so a server never loads the prior's bounds first.
  const std::string staging = artifactDir() + ".tmp-bounds-" + std::to_string(::getpid());
  trainer_->writeArtifact(staging);
  Artifact a = loadArtifact(staging);
  std::filesystem::remove_all(staging);
  std::string what;
  auto& metrics = a.meta.provenance.metrics;
  if (cfg_.bounds == "meta_test" && a.meta.z_dim > 0) {
    auto env = makeArtifactEnv(a.meta);
    const auto tasks = setTaskTasks(env->family(), cfg_.task_seed, 0, train_cfg_.mlps.train_tasks);
    const BoundsResult b = artifactBounds(a, *env, tasks, train_cfg_.mlps.seed + 31337);
    a.meta.bounds = b.bounds;
    metrics["bounds_meta_test"] = 1.0;
    metrics["bounds_success"] = b.success_rate;
    metrics["bounds_samples"] = static_cast<double>(b.samples.size());
    what = "bounds from " + std::to_string(b.samples.size()) + " meta-test z, success " +
           std::to_string(b.success_rate);
    for (int k = 0; k < b.bounds.dim(); ++k)
      what += ", z" + std::to_string(k) + " in [" + std::to_string(b.bounds.lower[k]) + ", " +
              std::to_string(b.bounds.upper[k]) + "]";
  } else {
    // Not the paper's bounds: +-bounds_sigma of the N(0, I) prior, and the artifact says so.
    metrics["bounds_meta_test"] = 0.0;
    metrics["bounds_prior_sigma"] = cfg_.stream.bounds_sigma;
    what = a.meta.z_dim > 0 ? "prior bounds +-" + std::to_string(cfg_.stream.bounds_sigma)
                            : "discrete skill";
  }
  saveArtifact(artifactDir(), a.meta, a.weights);
  return what;
}

int TrainerNode::run() {
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  if (!readBags()) return 1;
  const bool live = !cfg_.topics.empty();
  ros::WallTime last_wait_log;
  while (ros::ok()) {
    {
      std::deque<mlps_msgs::Transition::ConstPtr> q;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        q.swap(queue_);
      }
      for (const auto& m : q) add(*m);
    }
    if (!trainer_->ready()) {
      if (!live) {
        ROS_ERROR("trainer_node: the bags do not hold enough data: %s",
                  trainer_->readiness().c_str());
        return 1;
      }
      if ((ros::WallTime::now() - last_wait_log).toSec() > 5.0) {
        ROS_INFO("trainer_node: waiting for data: %s", trainer_->readiness().c_str());
        last_wait_log = ros::WallTime::now();
      }
      ros::WallDuration(0.05).sleep();
      continue;
    }
    const IterationMetrics im = trainer_->round();
    ROS_INFO(
        "trainer_node: round %d: %ld transitions, %ld train steps, q_loss %.4f, policy_loss %.4f "
        "(%.2f s)",
        trainer_->rounds(), trainer_->added(), im.train_steps, im.sac.q_loss, im.sac.policy_loss,
        im.seconds);
    const bool last = cfg_.max_rounds > 0 && trainer_->rounds() >= cfg_.max_rounds;
    if (trainer_->rounds() % cfg_.artifact_every == 0 || last) {
      std::filesystem::create_directories(cfg_.out_dir);
      const std::string what = writeArtifact();
      trainer_->writeCheckpoint(cfg_.out_dir + "/checkpoint");
      ROS_INFO("trainer_node: wrote %s (%s) and %s/checkpoint", artifactDir().c_str(), what.c_str(),
               cfg_.out_dir.c_str());
    }
    if (last) return 0;
  }
  return 0;
}

}  // namespace mlps_skills
