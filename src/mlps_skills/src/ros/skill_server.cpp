#include "skill_server.h"

#include <mlps_msgs/Command.h>
#include <mlps_msgs/ResetEnv.h>

#include <chrono>

#include "goal_sender.h"
#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/ros/log_throttle.h"
#include "mlps_sim/ros/node_params.h"
#include "mlps_skills/runtime/learned_skill.h"
#include "timed_call.h"

namespace mlps_skills {

namespace {
using Clock = std::chrono::steady_clock;
using Obs = mlps_msgs::Observation;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
}

// After shutdown() ended a goal: wall time for its result and status messages to leave the
// process before ros::shutdown() closes the connections (roscpp has no flush).
constexpr double kResultGrace = 0.3;

mlps_msgs::ExecuteSkillResult resultMsg(std::uint8_t outcome, const std::string& message) {
  mlps_msgs::ExecuteSkillResult r;
  r.outcome = outcome;
  r.message = message;
  return r;
}
}  // namespace

ros_conv::SkillServerConfig SkillServer::loadConfig(const ros::NodeHandle& pnh) {
  return mlps_sim::ros_conv::loadNodeConfig(pnh, "skill_server", &ros_conv::readSkillServerConfig);
}

SkillServer::SkillServer(ros::NodeHandle nh, ros::NodeHandle pnh, ros_conv::SkillServerConfig cfg)
    : nh_(nh), pnh_(pnh), cfg_(std::move(cfg)), lib_(ros_conv::makeLibrary(cfg_)) {
  ros::AdvertiseOptions ao = ros::AdvertiseOptions::create<mlps_msgs::Command>(
      cfg_.sim + "/command", 10,
      [this](const ros::SingleSubscriberPublisher& p) { onCommandPeer(p, true); },
      [this](const ros::SingleSubscriberPublisher& p) { onCommandPeer(p, false); },
      ros::VoidConstPtr(), &obs_queue_);
  cmd_pub_ = nh_.advertise(ao);
  ros::SubscribeOptions so = ros::SubscribeOptions::create<Obs>(
      cfg_.sim + "/observation", 10,
      [this](const ros::MessageEvent<Obs const>& ev) { onObservation(ev); }, ros::VoidConstPtr(),
      &obs_queue_);
  so.transport_hints = ros::TransportHints().tcpNoDelay();
  obs_sub_ = nh_.subscribe(so);
  sim_ns_ = nh_.resolveName(cfg_.sim);
  diag_ = std::make_unique<SkillDiagnostics>(
      nh_, pnh_.getNamespace(), lib_.names(), cfg_.diagnostics_period,
      [this] { return simConnected(); },
      [this] { return std::string(findColocated() ? "co-located" : "topics"); });
  reset_client_ = nh_.serviceClient<mlps_msgs::ResetEnv>(cfg_.sim + "/reset");
  list_srv_ = pnh_.advertiseService("list_skills", &SkillServer::onList, this);
  reload_srv_ = pnh_.advertiseService("reload", &SkillServer::onReload, this);
  worker_ = std::thread([this] { workerLoop(); });
  // One server per skill, plus <action_ns>/execute that takes the skill by name or k (for
  // callers that pick k, like the HPS agent).
  std::vector<std::string> servers = lib_.names();
  for (const auto& n : servers)
    if (n == "execute")
      throw mlps_sim::ConfigError("skill name 'execute' is reserved (" + cfg_.action_ns +
                                  "/execute)");
  servers.push_back("");
  for (const std::string& name : servers) {
    auto s = std::make_unique<ActionServer>(
        nh_, actionName(name), [this, name](GoalHandle gh) { onGoal(name, gh); },
        [this](GoalHandle gh) { onCancel(gh); }, false);
    s->start();
    servers_.push_back(std::move(s));
    const std::string topic = actionName(name) + "/result";
    ros::AdvertiseOptions wo = ros::AdvertiseOptions::create<mlps_msgs::ExecuteSkillActionResult>(
        topic, 1, ros::SubscriberStatusCallback(),
        [this, topic](const ros::SingleSubscriberPublisher& p) {
          onClientGone(topic, p.getSubscriberName());
        },
        ros::VoidConstPtr(), &obs_queue_);
    client_watch_.push_back(nh_.advertise(wo));
  }
  if (cfg_.reload_period > 0)
    reload_timer_ = nh_.createWallTimer(ros::WallDuration(cfg_.reload_period),
                                        &SkillServer::onReloadTimer, this);
  ROS_INFO("skill_server: %d skills under %s (%s), sim %s, mode %s", lib_.size(),
           cfg_.action_ns.c_str(), mlps_sim::joinStrings(lib_.names()).c_str(), cfg_.sim.c_str(),
           cfg_.runner.mode.c_str());
}

std::string SkillServer::actionName(const std::string& server) const {
  return cfg_.action_ns + "/" + (server.empty() ? "execute" : server);
}

SkillServer::~SkillServer() { shutdown("skill_server shutting down"); }

void SkillServer::shutdown(const std::string& why) {
  std::optional<GoalHandle> queued;
  std::string queued_skill;
  bool had_goal = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    stop_ = true;
    stop_why_ = why;
    preempt_ = true;  // wakes the active goal's waits
    had_goal = active_ || pending_;
    if (pending_) {
      queued = pending_->gh;
      queued_skill = pending_->counted;
    }
    pending_.reset();
  }
  if (queued) {
    const auto r =
        resultMsg(mlps_msgs::ExecuteSkillResult::ABORTED, why + " before the goal started");
    queued->setAborted(r, r.message);
    diag_->record(queued_skill, SkillOutcome::Aborted, 0.0, 0, r.message);
  }
  wakeWorker();
  if (worker_.joinable()) worker_.join();  // the active goal ends ABORTED (execute, interrupt)
  if (had_goal && ros::ok()) {
    ROS_WARN("skill_server: %s: ended the goals", why.c_str());
    ros::WallDuration(kResultGrace).sleep();
  }
}

namespace {
// A no-op entry of the worker's queue: makes a blocked callOne/callAvailable return.
class WakeUp : public ros::CallbackInterface {
 public:
  CallResult call() override { return Success; }
};
}  // namespace

void SkillServer::wakeWorker() { obs_queue_.addCallback(boost::make_shared<WakeUp>()); }

void SkillServer::onObservation(const ros::MessageEvent<Obs const>& ev) {
  latest_ = ev.getConstMessage();
  latest_publisher_ = ev.getPublisherName();
  inbox_.push_back(latest_);
  // Bounded: between goals nobody takes them (only the newest matters then).
  if (inbox_.size() > 1000) inbox_.pop_front();
}

void SkillServer::onCommandPeer(const ros::SingleSubscriberPublisher& peer, bool connected) {
  // sim_node's command subscription going away means sim_node went away (or restarted): its
  // last observation describes nothing any more. This runs in queue order, so an observation
  // of the next sim_node (latched, sent as soon as we connect) always comes after it.
  if (!connected && latest_ && peer.getSubscriberName() == latest_publisher_) {
    ROS_WARN("skill_server: %s left (its %s subscription closed)", latest_publisher_.c_str(),
             cmd_pub_.getTopic().c_str());
    latest_.reset();
    inbox_.clear();
  }
}

void SkillServer::onClientGone(const std::string& result_topic, const std::string& node) {
  if (active_client_.empty() || node != active_client_ || result_topic != active_result_topic_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!active_ || preempt_) return;
  ROS_WARN("skill_server: %s went away during its goal: ending it", node.c_str());
  preempt_ = true;
  preempt_why_ = "canceled: its client " + node + " went away";
}

void SkillServer::pump(Clock::time_point deadline) {
  const auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
  // Capped so that a change without an event (a publisher link appearing) is seen soon.
  obs_queue_.callAvailable(ros::WallDuration(std::max(0.0, std::min(left, 0.1))));
}

bool SkillServer::preempted() {
  std::lock_guard<std::mutex> lock(mutex_);
  return preempt_;
}

bool SkillServer::interrupt(SkillRun& run, RunStatus* st) {
  if (stop_)
    *st = run.abort(stop_why_ + " after " + std::to_string(run.steps()) + " steps");
  else if (preempt_)
    *st = run.preempt(preempt_why_);
  return stop_ || preempt_;
}

std::string SkillServer::countedSkill(const std::string& server,
                                      const mlps_msgs::ExecuteSkillGoal& goal, int k) const {
  if (!server.empty()) return server;
  const std::vector<std::string> names = lib_.names();
  for (const auto& n : names)
    if (n == goal.skill) return n;
  if (k >= 0 && k < static_cast<int>(names.size())) return names[k];
  if (goal.skill.empty() && goal.k >= 0 && goal.k < static_cast<int>(names.size()))
    return names[goal.k];
  return "execute";
}

bool SkillServer::simConnected() const {
  return obs_sub_.getNumPublishers() > 0 && cmd_pub_.getNumSubscribers() > 0;
}

void SkillServer::onGoal(const std::string& server, GoalHandle gh) {
  const auto goal = gh.getGoal();
  CheckedGoal checked;
  std::string counted;
  {
    std::lock_guard<std::mutex> lock(lib_mutex_);
    checked = checkGoal(lib_, ros_conv::goalFromMsg(*goal), cfg_.runner, server);
    counted = countedSkill(server, *goal, checked.k);
  }
  if (!checked.ok) {
    // Throttled: a client retrying a bad goal in a loop must not flood /rosout.
    MLPS_WARN_THROTTLE_WALL(1.0, "skill_server: %s/%s: goal rejected: %s", cfg_.action_ns.c_str(),
                            server.empty() ? "execute" : server.c_str(), checked.message.c_str());
    gh.setRejected(ros_conv::rejectedResult(checked.message), checked.message);
    diag_->record(counted, SkillOutcome::Rejected, 0.0, 0, checked.message);
    return;
  }
  std::string stopping;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) stopping = stop_why_;
  }
  if (!stopping.empty()) {
    gh.setRejected(resultMsg(mlps_msgs::ExecuteSkillResult::REJECTED, stopping), stopping);
    diag_->record(counted, SkillOutcome::Rejected, 0.0, 0, stopping);
    return;
  }
  gh.setAccepted(checked.clipped ? checked.message : "");
  std::optional<Pending> superseded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) {  // shutdown() began after the check above: it would not see this goal
      stopping = stop_why_ + " before the goal started";
    } else {
      superseded = std::move(pending_);
      pending_ = Pending{gh, checked, goalSender(gh.getGoalID().id), actionName(server) + "/result",
                         counted};
      if (active_) {  // one robot: the newest goal wins (see README, "Preemption")
        preempt_ = true;
        preempt_why_ = "preempted by a new goal on " + actionName(server);
      }
    }
  }
  if (!stopping.empty()) {
    gh.setAborted(resultMsg(mlps_msgs::ExecuteSkillResult::ABORTED, stopping), stopping);
    diag_->record(counted, SkillOutcome::Aborted, 0.0, 0, stopping);
    return;
  }
  if (superseded) {
    const auto r = resultMsg(mlps_msgs::ExecuteSkillResult::PREEMPTED,
                             "superseded by a newer goal before it started");
    superseded->gh.setCanceled(r, r.message);
    diag_->record(superseded->counted, SkillOutcome::Preempted, 0.0, 0, r.message);
  }
  wakeWorker();
}

void SkillServer::onCancel(GoalHandle gh) {
  std::optional<Pending> recalled;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_ && *active_ == gh) {
      preempt_ = true;
      preempt_why_ = "canceled by the client";
    } else if (pending_ && pending_->gh == gh) {
      recalled = std::move(pending_);
      pending_.reset();
    }
  }
  wakeWorker();
  if (recalled) {
    const auto r =
        resultMsg(mlps_msgs::ExecuteSkillResult::PREEMPTED, "canceled before it started");
    recalled->gh.setCanceled(r, r.message);
    diag_->record(recalled->counted, SkillOutcome::Preempted, 0.0, 0, r.message);
  }
}

void SkillServer::workerLoop() {
  while (true) {
    Pending p;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stop_) return;
      if (!pending_) {
        lock.unlock();
        // Idle: keep taking observations and connection events (a goal posts a wake-up).
        obs_queue_.callAvailable(ros::WallDuration(0.1));
        inbox_.clear();  // a goal starts from the newest observation
        continue;
      }
      p = std::move(*pending_);
      pending_.reset();
      active_ = p.gh;
      preempt_ = false;
      preempt_why_.clear();
    }
    active_client_ = p.client;  // worker thread only, like the client events (onClientGone)
    active_result_topic_ = p.result_topic;
    {
      std::lock_guard<std::mutex> run(run_mutex_);
      std::string report;
      if (applyStaged(&report)) ROS_INFO("skill_server: %s", report.c_str());
      obs_queue_.callAvailable();  // whatever arrived meanwhile
      inbox_.clear();
      const std::shared_ptr<mlps_sim::ColocatedSim> colocated = findColocated();
      if (last_colocated_ != (colocated ? 1 : 0))
        ROS_INFO("skill_server: stepping %s %s", cfg_.sim.c_str(),
                 colocated ? "by function calls (co-located: a sim_node nodelet in this process)"
                           : "through its topics");
      last_colocated_ = colocated ? 1 : 0;
      if (colocated) {
        executeColocated(std::move(p), colocated);
      } else {
        inprocess_sim_ = mlps_sim::InProcessSim::find(cmd_pub_.getTopic());
        execute(std::move(p));
        inprocess_sim_.reset();
      }
    }
    active_client_.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    active_.reset();
  }
}

mlps_msgs::Observation::ConstPtr SkillServer::waitForSim(double timeout) {
  const auto deadline = after(timeout);
  while (true) {
    if (latest_ && simConnected()) return latest_;
    if (preempted() || Clock::now() >= deadline) return nullptr;
    pump(deadline);
  }
}

mlps_msgs::Observation::ConstPtr SkillServer::waitForObservation(
    double timeout, const std::function<bool(const Obs&)>& accept) {
  const bool realtime = cfg_.runner.mode != "lockstep";
  const auto deadline = after(timeout);
  while (true) {
    if (realtime && inbox_.size() > 1) inbox_.erase(inbox_.begin(), inbox_.end() - 1);
    while (!inbox_.empty()) {
      Obs::ConstPtr o = inbox_.front();
      inbox_.pop_front();
      if (accept(*o)) return o;
    }
    if (Clock::now() >= deadline) return nullptr;
    pump(deadline);
  }
}

void SkillServer::sendCommand(const std::vector<double>& action) {
  // By shared pointer: sim_node in the same process (the nodelets) gets it without serialization.
  auto c = boost::make_shared<mlps_msgs::Command>();
  c->header.stamp = ros::Time::now();
  c->data = action;
  if (inprocess_sim_)
    inprocess_sim_->publishAndRun([&] { cmd_pub_.publish(c); });
  else
    cmd_pub_.publish(c);
}

std::shared_ptr<mlps_sim::ColocatedSim> SkillServer::findColocated() const {
  if (!cfg_.colocate || cfg_.runner.mode != "lockstep") return nullptr;
  auto sim = mlps_sim::findColocatedSim(sim_ns_);
  return sim && sim->lockstep() ? sim : nullptr;
}

void SkillServer::finishGoal(Pending& p, const SkillRun& run, const RunStatus& st, const Obs* last,
                             Clock::time_point started) {
  if (cfg_.runner.mode != "lockstep" && last)
    sendCommand(std::vector<double>(run.action().size(), 0.0));  // hold still
  const auto result = ros_conv::toResultMsg(st, run.steps(), run.totalReturn(), last);
  const std::string where = cfg_.action_ns + "/" + lib_.info(run.k()).name;
  // One line per call would flood /rosout (an HPS agent or the soak makes tens of calls a
  // second): the counts and the last call are on /diagnostics; ABORTED (sim_node lost) warns.
  if (st.outcome == SkillOutcome::Aborted)
    MLPS_WARN_THROTTLE_WALL(1.0, "skill_server: %s: %s: %s (return %.3f)", where.c_str(),
                            toString(st.outcome), st.message.c_str(), run.totalReturn());
  else
    ROS_DEBUG("skill_server: %s: %s: %s (return %.3f)", where.c_str(), toString(st.outcome),
              st.message.c_str(), run.totalReturn());
  if (st.outcome == SkillOutcome::Succeeded)
    p.gh.setSucceeded(result, st.message);
  else if (st.outcome == SkillOutcome::Preempted)
    p.gh.setCanceled(result, st.message);
  else
    p.gh.setAborted(result, st.message);
  diag_->record(p.counted, st.outcome,
                std::chrono::duration<double>(Clock::now() - started).count(), run.steps(),
                st.message);
}

void SkillServer::execute(Pending p) {
  GoalHandle& gh = p.gh;
  Skill& skill = lib_.at(p.goal.k);
  const bool lockstep = cfg_.runner.mode == "lockstep";
  SkillRun run(skill, p.goal, cfg_.runner.feedback_every);
  const auto started = Clock::now();
  auto finish = [&](const RunStatus& st, const Obs* last) {
    finishGoal(p, run, st, last, started);
  };

  Obs::ConstPtr obs = waitForSim(cfg_.runner.sim_wait);
  if (!obs) {
    std::lock_guard<std::mutex> lock(mutex_);
    RunStatus st;
    if (interrupt(run, &st)) return finish(st, nullptr);
    return finish(run.abort("no sim_node at " + cfg_.sim + " (waited " +
                            std::to_string(cfg_.runner.sim_wait) + " s for " + cfg_.sim +
                            "/observation and a subscriber of " + cfg_.sim + "/command)"),
                  nullptr);
  }
  inbox_.clear();  // obs is the newest; the loop below looks only at later ones
  // Lockstep: the state the first command acts on, from the sim itself. The client may have
  // called <sim>/reset just before sending the goal, and the new episode's observation message
  // comes over another connection than the goal: it can still be on its way.
  bool synced = false;
  if (lockstep) {
    std::string why;
    if (Obs::ConstPtr now = askObservation(&why)) {
      obs = now;
      synced = true;
    } else if (!why.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      RunStatus st;
      if (interrupt(run, &st)) return finish(st, obs.get());
      return finish(run.abort(why), obs.get());
    }
  }
  if (obs->done && !synced && cfg_.runner.done_grace > 0) {
    // The client may have called <sim>/reset just before sending the goal: the new episode's
    // observation comes over another connection than the goal and can still be on its way.
    if (auto newer =
            waitForObservation(cfg_.runner.done_grace, [](const Obs& o) { return !o.done; }))
      obs = newer;
  }
  if (obs->done && cfg_.runner.reset_if_done) {
    mlps_msgs::ResetEnv srv;
    const std::string failed = resetSim(&srv);
    if (!failed.empty()) return finish(run.abort(failed), obs.get());
    obs = boost::make_shared<Obs>(srv.response.observation);
    inbox_.clear();  // older than the reset's observation (its own copy may still come: skipped
                     // below)
  }
  try {
    binding_.ensure(lib_, mlps_sim::ros_conv::layoutFromMsg(obs->layout));
  } catch (const std::exception& e) {
    binding_.invalidate();
    return finish(run.abort(std::string("the skills cannot read this observation: ") + e.what()),
                  obs.get());
  }
  RunStatus st = run.start(obs->data, obs->done, obs->reason);
  mlps_msgs::ExecuteSkillFeedback fb;
  bool command_in_flight = false;
  while (!st.finished) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (interrupt(run, &st)) break;
    }
    if (!command_in_flight) sendCommand(run.action());
    command_in_flight = false;
    const std::uint64_t episode = obs->episode;
    const std::uint32_t step = obs->step;
    // Lockstep: exactly the observation of this command. Realtime: the next one that arrives.
    Obs::ConstPtr next = waitForObservation(cfg_.runner.step_timeout, [&](const Obs& o) {
      // Messages sent before the state the sim reported (the reset's, the last episode's) are
      // still arriving until the first command's observation.
      if (synced && (o.episode < episode || (o.episode == episode && o.step <= step))) return false;
      return o.episode != episode || o.step != step;
    });
    synced = false;  // from here on in order: an older episode is a restarted sim
    if (!next) {
      st = run.abort("no observation from " + cfg_.sim + " within " +
                     std::to_string(cfg_.runner.step_timeout) +
                     " s of a command (sim_node gone or paused?)");
      break;
    }
    if (lockstep && run.steps() == 0 && next->episode > episode && next->step == 0 && !next->done) {
      // A ~reset that sim_node handled before our first command but whose observation reached
      // us only after the goal started (the client reset, then sent the goal at once): that
      // command acts on the new episode. Restart the call there and wait for its observation;
      // its first action is the one computed from the pre-reset observation.
      obs = next;
      try {
        binding_.ensure(lib_, mlps_sim::ros_conv::layoutFromMsg(obs->layout));
      } catch (const std::exception& e) {
        binding_.invalidate();
        st = run.abort(std::string("the skills cannot read this observation: ") + e.what());
        break;
      }
      st = run.start(obs->data, obs->done, obs->reason);
      command_in_flight = true;
      continue;
    }
    if (next->episode != episode || (lockstep && next->step != step + 1) || next->step < step) {
      obs = next;
      st = run.abort(
          "sim_node started a new episode (or restarted) during the goal: expected episode " +
          std::to_string(episode) + " step " + std::to_string(step + 1) + ", got episode " +
          std::to_string(next->episode) + " step " + std::to_string(next->step));
      break;
    }
    obs = next;
    st = run.observe(ros_conv::observedStep(*obs));
    if (!st.finished && run.feedbackDue()) {
      fb.step = static_cast<std::uint32_t>(run.steps());
      fb.return_so_far = run.totalReturn();
      fb.observation = *obs;
      gh.publishFeedback(fb);
    }
  }
  finish(st, obs.get());
}

mlps_msgs::Observation::ConstPtr SkillServer::askObservation(std::string* why) {
  why->clear();
  const std::string name = cfg_.sim + "/get_observation";
  // A persistent link breaks when the sim restarts: a new one then.
  if (!get_observation_client_.isValid())
    get_observation_client_ = nh_.serviceClient<mlps_msgs::GetObservation>(name, true);
  mlps_msgs::GetObservation srv;
  switch (callWithin(get_observation_client_, &srv, cfg_.runner.step_timeout,
                     [this] { return preempted(); })) {
    case CallOutcome::Answered:
      return boost::make_shared<Obs>(srv.response.observation);
    case CallOutcome::TimedOut:
      *why = "no answer from " + name + " within " + std::to_string(cfg_.runner.step_timeout) +
             " s (sim_node hung or paused by a debugger?)";
      return nullptr;
    case CallOutcome::Failed:
      break;
  }
  get_observation_client_ = ros::ServiceClient();
  MLPS_WARN_THROTTLE_WALL(60.0,
                          "skill_server: no %s (a sim without it?): a goal sent right after a "
                          "reset may act once on the pre-reset observation",
                          name.c_str());
  return nullptr;
}

std::string SkillServer::resetSim(mlps_msgs::ResetEnv* srv) {
  if (reset_client_.call(*srv) && srv->response.success) return "";
  return "the episode had ended and " + cfg_.sim + "/reset failed: " + srv->response.message;
}

mlps_sim::ColocatedSim::Step SkillServer::stepColocated(
    const std::weak_ptr<mlps_sim::ColocatedSim>& sim, const std::vector<double>& action,
    mlps_sim::ColocatedState* s, std::string* why) {
  // As over the topics, where sim_node drops a command it refuses (paused, say) and the goal
  // waits step_timeout for an observation: a refused step is retried until then (a pause may
  // end), and a cancel still ends the goal meanwhile.
  const auto deadline = after(cfg_.runner.step_timeout);
  while (true) {
    auto link = sim.lock();  // held for the step only: an unload must not wait for the goal
    const auto r = link ? link->step(action, s, why) : mlps_sim::ColocatedSim::Step::Gone;
    if (r != mlps_sim::ColocatedSim::Step::Refused || Clock::now() >= deadline || preempted())
      return r;
    link.reset();
    obs_queue_.callAvailable(ros::WallDuration(0.01));  // connection events, wake-ups
  }
}

void SkillServer::executeColocated(Pending p, const std::weak_ptr<mlps_sim::ColocatedSim>& sim) {
  SkillRun run(lib_.at(p.goal.k), p.goal, cfg_.runner.feedback_every);
  const auto started = Clock::now();
  mlps_sim::ColocatedState s;
  mlps_sim::ObsLayout layout;
  std::string frame, why;
  bool have_state = false;
  auto gone = [&] {
    return run.abort("sim_node " + cfg_.sim + " went away (its nodelet was unloaded) during the " +
                     "goal, after " + std::to_string(run.steps()) + " steps");
  };
  auto finish = [&](const RunStatus& st) {
    if (auto link = sim.lock()) link->publish();  // where the call left the robot, for all
    const Obs last = ros_conv::toObservationMsg(s, layout, frame);
    finishGoal(p, run, st, have_state ? &last : nullptr, started);
  };
  auto link = sim.lock();
  if (!link || !(have_state = link->state(&s, &layout, &frame))) return finish(gone());
  if (s.result.done && cfg_.runner.reset_if_done) {
    mlps_msgs::ResetEnv srv;
    const std::string failed = resetSim(&srv);  // sim_node's own thread answers it
    if (!failed.empty()) return finish(run.abort(failed));
    if (!(have_state = link->state(&s, &layout, &frame))) return finish(gone());
  }
  try {
    binding_.ensure(lib_, layout);
  } catch (const std::exception& e) {
    binding_.invalidate();
    return finish(run.abort(std::string("the skills cannot read this observation: ") + e.what()));
  }
  link.reset();  // held per step only: an unload must not wait for the goal
  RunStatus st = run.start(s.obs, s.result.done, s.result.reason);
  mlps_msgs::ExecuteSkillFeedback fb;
  while (!st.finished) {
    obs_queue_.callAvailable();  // connection events (a client that went away); no wait
    inbox_.clear();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (interrupt(run, &st)) break;
    }
    const std::uint64_t episode = s.episode;
    const std::uint32_t step = s.step;
    const auto r = stepColocated(sim, run.action(), &s, &why);
    if (r == mlps_sim::ColocatedSim::Step::Gone) {
      st = gone();
    } else if (r == mlps_sim::ColocatedSim::Step::Refused) {
      if (preempted()) continue;  // ends PREEMPTED above
      st = run.abort("sim_node " + cfg_.sim + " refused the command for " +
                     std::to_string(cfg_.runner.step_timeout) + " s (step_timeout): " + why);
    } else if (s.episode != episode || s.step != step + 1) {
      // Someone reset it between two of our steps (its ~reset runs between them).
      st = run.abort(
          "sim_node started a new episode (or restarted) during the goal: expected episode " +
          std::to_string(episode) + " step " + std::to_string(step + 1) + ", got episode " +
          std::to_string(s.episode) + " step " + std::to_string(s.step));
    } else {
      st = run.observe(ros_conv::observedStep(s));
      if (!st.finished && run.feedbackDue()) {
        fb.step = static_cast<std::uint32_t>(run.steps());
        fb.return_so_far = run.totalReturn();
        fb.observation = ros_conv::toObservationMsg(s, layout, frame);
        p.gh.publishFeedback(fb);
      }
    }
  }
  finish(st);
}

bool SkillServer::applyStaged(std::string* report) {
  bool any = false;
  std::lock_guard<std::mutex> lock(lib_mutex_);
  for (int k = 0; k < lib_.size(); ++k) {
    auto* l = dynamic_cast<LearnedSkill*>(&lib_.at(k));
    if (l && l->applyStaged()) {
      any = true;
      if (report)
        *report += "skill '" + l->info().name + "': now serving artifact generation " +
                   std::to_string(l->generation()) + " of " + l->artifactDir() + "; ";
    }
  }
  return any;
}

std::string SkillServer::checkArtifacts(bool force, bool* ok) {
  std::string msg;
  std::lock_guard<std::mutex> lock(lib_mutex_);  // loading reads what applyStaged writes
  for (int k = 0; k < lib_.size(); ++k) {
    auto* l = dynamic_cast<LearnedSkill*>(&lib_.at(k));
    if (!l) continue;
    try {
      if (force) {
        l->stageReload();
        msg += "skill '" + l->info().name + "': loaded; ";
      } else if (l->reloadIfChanged()) {
        msg += "skill '" + l->info().name + "': changed on disk, loaded; ";
      }
    } catch (const std::exception& e) {
      if (ok) *ok = false;
      msg += "skill '" + l->info().name +
             "': reload refused, keeps the running weights: " + e.what() + "; ";
    }
  }
  return msg;
}

bool SkillServer::onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  bool ok = true;
  std::string msg = checkArtifacts(true, &ok);
  std::unique_lock<std::mutex> run(run_mutex_, std::try_to_lock);
  if (run.owns_lock()) {
    applyStaged(nullptr);
    msg += "applied now (no goal active)";
  } else {
    msg += "applies from the next goal (a goal is active)";
  }
  res.success = ok;
  res.message = msg;
  ROS_INFO("skill_server: reload: %s", msg.c_str());
  return true;
}

void SkillServer::onReloadTimer(const ros::WallTimerEvent&) {
  bool ok = true;
  const std::string msg = checkArtifacts(false, &ok);
  if (!msg.empty() && ok) ROS_INFO("skill_server: %s", msg.c_str());
  if (!msg.empty() && !ok) ROS_ERROR("skill_server: %s", msg.c_str());
  std::unique_lock<std::mutex> run(run_mutex_, std::try_to_lock);
  std::string report;
  if (run.owns_lock() && applyStaged(&report)) ROS_INFO("skill_server: %s", report.c_str());
}

bool SkillServer::onList(mlps_msgs::ListSkills::Request&, mlps_msgs::ListSkills::Response& res) {
  std::lock_guard<std::mutex> lock(lib_mutex_);
  for (int k = 0; k < lib_.size(); ++k)
    res.skills.push_back(ros_conv::toSkillInfoMsg(lib_.info(k), k));
  return true;
}

}  // namespace mlps_skills
