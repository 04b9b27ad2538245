#include "hps_node.h"
#include "mlps_sim/common/threads.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <mlps_msgs/HpsDecision.h>
#include <mlps_msgs/HpsTransition.h>
#include <mlps_msgs/ListSkills.h>
#include <mlps_msgs/ResetEnv.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "hps_conversions.h"
#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/ros/graceful_shutdown.h"
#include "mlps_sim/ros/node_params.h"
#include "mlps_skills/ros/diagnostics.h"

namespace mlps_hps {

namespace {
using Clock = std::chrono::steady_clock;
using Obs = mlps_msgs::Observation;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
}

// False once ROS is down or a signal / the master asked hps_node to stop (graceful_shutdown.h):
// every wait ends then, so that the node answers its Solve client before ROS goes down.
bool running() { return ros::ok() && !mlps_sim::ros_conv::shutdownRequested(); }

// Wall seconds the skill server may be unreachable during a call before the call counts as lost
// (as mlps_skills.client's LOST): a reconnect after a transient drop takes well under this.
constexpr double kLostGrace = 2.0;

// SimpleActionClient::waitForServer counts its timeout in ROS time, which stands still while a
// lockstep sim_node waits for commands: wait on the wall clock instead.
bool waitForServer(const HpsNode::SkillClient& c, double timeout) {
  const auto deadline = after(timeout);
  while (!c.isServerConnected()) {
    if (Clock::now() >= deadline || !running()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::string list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return "[" + s + "]";
}
}  // namespace

// Written by actionlib's done callback, read by the solving thread; shared so that a late
// result after we gave up on a call lands in a slot that still exists.
struct HpsNode::Pending {
  bool done = false;
  actionlib::SimpleClientGoalState state{actionlib::SimpleClientGoalState::PENDING};
  mlps_msgs::ExecuteSkillResultConstPtr result;
};

HpsNodeConfig HpsNode::loadConfig(const ros::NodeHandle& pnh) {
  return mlps_sim::ros_conv::loadNodeConfig(pnh, "hps_node", &readHpsNodeConfig);
}

HpsNode::HpsNode(ros::NodeHandle nh, ros::NodeHandle pnh, HpsNodeConfig cfg)
    : nh_(nh), pnh_(pnh), cfg_(std::move(cfg)) {
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  obs_sub_ = nh_.subscribe(cfg_.sim + "/observation", 10, &HpsNode::onObservation, this,
                           ros::TransportHints().tcpNoDelay());
  reset_client_ = nh_.serviceClient<mlps_msgs::ResetEnv>(cfg_.sim + "/reset");
  decision_pub_ = pnh_.advertise<mlps_msgs::HpsDecision>("decision", 100);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 10);
  if (cfg_.record) transition_pub_ = pnh_.advertise<mlps_msgs::HpsTransition>("transition", 1000);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  if (cfg_.diagnostics_period > 0)
    diag_timer_ = nh_.createWallTimer(ros::WallDuration(cfg_.diagnostics_period),
                                      [this](const ros::WallTimerEvent&) { publishDiagnostics(); });
}

void HpsNode::recordSolve(const mlps_msgs::SolveResult& r, double duration_s) {
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    solve_stats_.record(r.success, r.reason, r.total_return, static_cast<int>(r.steps), duration_s);
  }
  publishDiagnostics();
}

void HpsNode::publishDiagnostics() {
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  const std::string node = pnh_.getNamespace();
  std::lock_guard<std::mutex> lock(stats_mutex_);
  a.status.push_back(mlps_skills::ros_conv::toDiagnosticStatus(
      solve_stats_.status(), mlps_skills::ros_conv::diagnosticName(node, "solve"), node));
  diag_pub_.publish(a);
}

void HpsNode::onObservation(const Obs::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = m;
    ++obs_count_;
  }
  cv_.notify_all();
}

Obs::ConstPtr HpsNode::waitForObservation(std::uint64_t after_count, double timeout,
                                          const std::function<bool(const Obs&)>& accept) {
  const auto deadline = after(timeout);
  std::unique_lock<std::mutex> lock(mutex_);
  std::uint64_t seen = after_count;
  while (true) {
    if (obs_count_ > seen && latest_) {
      seen = obs_count_;
      if (accept(*latest_)) return latest_;
    }
    if (Clock::now() >= deadline || !running()) return nullptr;
    cv_.wait_until(lock, std::min(deadline, after(0.05)));
  }
}

void HpsNode::start() {
  Obs::ConstPtr first =
      waitForObservation(0, cfg_.startup_timeout, [](const Obs&) { return true; });
  if (!first) {
    throw std::runtime_error("no observation on " + cfg_.sim + "/observation within " +
                             std::to_string(cfg_.startup_timeout) + " s (is sim_node running?)");
  }
  // With /use_sim_time, actionlib's clients wait for a valid clock when they are constructed; the
  // latched /clock of sim_node may not have arrived yet, so start from the sim time its
  // observation carries.
  if (ros::Time::isSimTime() && ros::Time::now().isZero())
    ros::Time::setNow(first->header.stamp.isZero() ? ros::Time(0, 1) : first->header.stamp);
  const auto list_deadline = after(cfg_.startup_timeout);
  while (!ros::service::exists(cfg_.list_skills, false) && running() &&
         Clock::now() < list_deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!running()) throw std::runtime_error(mlps_sim::ros_conv::shutdownReason("hps_node"));
  if (!ros::service::exists(cfg_.list_skills, false)) {
    throw std::runtime_error("no ListSkills service " + cfg_.list_skills + " within " +
                             std::to_string(cfg_.startup_timeout) +
                             " s (is skill_server running?)");
  }
  mlps_msgs::ListSkills srv;
  if (!ros::service::call(cfg_.list_skills, srv))
    throw std::runtime_error(cfg_.list_skills + " failed");
  served_ = ros_conv::skillsFromList(srv.response.skills);
  layout_ = mlps_sim::ros_conv::layoutFromMsg(first->layout);
  // Throws ArtifactError naming the first mismatch: the node must not act with a policy
  // trained over other skills or another state.
  policy_ = makePolicy(cfg_.artifact);
  for (const auto& s : served_) {
    auto c = std::make_unique<SkillClient>(nh_, cfg_.action_ns + "/" + s.name, false);
    if (!waitForServer(*c, cfg_.server_timeout))
      ROS_WARN(
          "hps_node: action server %s/%s not up yet (its calls count as NO_RESULT until it is)",
          cfg_.action_ns.c_str(), s.name.c_str());
    clients_[s.name] = std::move(c);
  }
  solve_server_ = std::make_unique<SolveServer>(
      pnh_, "solve",
      SolveServer::ExecuteCallback([this](const mlps_msgs::SolveGoalConstPtr& g) { onSolve(g); }),
      false);
  solve_server_->start();
  reload_srv_ = pnh_.advertiseService("reload", &HpsNode::onReload, this);
  ROS_INFO("hps_node: %s artifact %s over %zu skills, state [%s]; solving on %s/solve",
           policy_->algorithm().c_str(), cfg_.artifact.c_str(), served_.size(),
           mlps_sim::joinStrings(policy_->meta().state).c_str(), pnh_.getNamespace().c_str());
}

std::unique_ptr<HighLevelPolicy> HpsNode::makePolicy(const std::string& artifact) const {
  auto p = std::make_unique<HighLevelPolicy>(artifact, cfg_.state, served_, layout_, cfg_.seed);
  p->watchSubtasks(cfg_.subtask_entries);
  return p;
}

void HpsNode::applyStagedPolicy() {
  std::lock_guard<std::mutex> lock(staged_mutex_);
  if (!staged_) return;
  policy_ = std::move(staged_);
  ROS_INFO("hps_node: now acting with %s", staged_artifact_.c_str());
}

bool HpsNode::onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string artifact = cfg_.artifact;
  pnh_.getParam("artifact", artifact);
  try {
    auto fresh = makePolicy(artifact);
    std::lock_guard<std::mutex> lock(staged_mutex_);
    staged_ = std::move(fresh);
    staged_artifact_ = artifact;
  } catch (const std::exception& e) {
    res.success = false;
    res.message = "reload of " + artifact + " refused, keeps the running policy: " + e.what();
    ROS_WARN("hps_node: %s", res.message.c_str());
    return true;
  }
  std::unique_lock<std::mutex> solving(solve_mutex_, std::try_to_lock);
  if (solving.owns_lock()) applyStagedPolicy();
  res.success = true;
  res.message = "loaded " + artifact +
                (solving.owns_lock() ? ", acting with it now (no solve active)"
                                     : ", acts from the next solve (a solve is active)");
  ROS_INFO("hps_node: reload: %s", res.message.c_str());
  return true;
}

void HpsNode::onSolve(const mlps_msgs::SolveGoalConstPtr& goal) {
  mlps_msgs::SolveResult r =
      solve(*goal, [this] { return solve_server_->isPreemptRequested() || !running(); });
  const std::string stopping = mlps_sim::ros_conv::shutdownReason("hps_node");
  if (!stopping.empty()) {
    r.message = stopping + " during the solve (" + r.message + ")";
    solve_server_->setAborted(r, r.message);
  } else if (r.reason == "preempted")
    solve_server_->setPreempted(r, r.message);
  else if (r.reason == "error")
    solve_server_->setAborted(r, r.message);
  else
    solve_server_->setSucceeded(r, r.message);
}

void HpsNode::shutdown() {
  if (!solve_server_) return;
  // The solve sees the request (running() is false): it cancels its skill call, waits up to
  // cancel_timeout for that result, and ends the Solve goal ABORTED (onSolve).
  const auto deadline = after(cfg_.cancel_timeout + 2.0);
  const bool was_active = solve_server_->isActive();
  while (solve_server_->isActive() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (was_active) {
    ROS_WARN("hps_node: %s: ended the solve",
             mlps_sim::ros_conv::shutdownReason("hps_node").c_str());
    ros::WallDuration(0.3).sleep();  // for the result to leave before ros::shutdown (no flush)
  }
}

CallResult HpsNode::runCall(const PlannedCall& call, const Obs& start,
                            const std::function<bool()>& preempted, Obs* last) {
  CallResult res;
  const std::string where = cfg_.action_ns + "/" + call.skill;
  SkillClient& client = *clients_.at(call.skill);
  if (!waitForServer(client, cfg_.server_timeout)) {
    res.message = "action server " + where + " not available within " +
                  std::to_string(cfg_.server_timeout) + " s";
    return res;
  }
  auto pending = std::make_shared<Pending>();
  std::uint64_t count;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    count = obs_count_;
  }
  client.sendGoal(ros_conv::goalFromCall(call),
                  [this, pending](const actionlib::SimpleClientGoalState& st,
                                  const mlps_msgs::ExecuteSkillResultConstPtr& r) {
                    {
                      std::lock_guard<std::mutex> lock(mutex_);
                      pending->done = true;
                      pending->state = st;
                      pending->result = r;
                    }
                    cv_.notify_all();
                  });
  const std::vector<double> start_sig = policy_->subtaskSignature(start.data);
  // A skill served with run_to_duration goes on past its subtask's end (as in-process, where
  // the TPAMDP ends a call when the skill says it is finished): not canceled there.
  const bool to_duration = std::any_of(served_.begin(), served_.end(), [&](const auto& s) {
    return s.name == call.skill && s.run_to_duration;
  });
  const auto skill_deadline = after(cfg_.skill_timeout);
  Clock::time_point give_up = Clock::time_point::max();
  std::string canceled;  // why we canceled ("" = we did not)
  bool timed_out = false;
  Clock::time_point unconnected_since = Clock::time_point::max(), next_check = after(0.1);
  std::string lost;  // why we gave up on a server that went away ("" = we did not)
  std::unique_lock<std::mutex> lock(mutex_);
  while (!pending->done) {
    if (canceled.empty()) {
      if (!to_duration && obs_count_ > count && latest_ && latest_->episode == start.episode &&
          latest_->step > start.step && policy_->subtaskSignature(latest_->data) != start_sig) {
        // The TPAMDP ends a skill when its subtask ends; the server only knows the episode's end.
        canceled = "ended at its subtask's end (" + list(start_sig) + " -> " +
                   list(policy_->subtaskSignature(latest_->data)) + ")";
        res.subtask_done = true;
      } else if (preempted()) {
        canceled = "solve preempted";
      } else if (Clock::now() >= skill_deadline) {
        canceled = "no result within skill_timeout " + std::to_string(cfg_.skill_timeout) + " s";
        timed_out = true;
      }
      count = obs_count_;
      if (!canceled.empty()) {
        lock.unlock();
        client.cancelGoal();
        lock.lock();
        give_up = after(cfg_.cancel_timeout);
        continue;
      }
    } else if (Clock::now() >= give_up) {
      break;
    }
    cv_.wait_until(lock, std::min(skill_deadline, after(0.05)));
    if (Clock::now() >= next_check && !pending->done) {  // the server still there? (unlocked:
      lock.unlock();                                     // actionlib's locks come first)
      const bool connected = client.isServerConnected();
      lock.lock();
      next_check = after(0.1);
      if (connected) {
        unconnected_since = Clock::time_point::max();
      } else if (unconnected_since == Clock::time_point::max()) {
        unconnected_since = Clock::now();
      } else if (Clock::now() - unconnected_since > std::chrono::duration<double>(kLostGrace)) {
        lost = "lost " + where + " during the call (not connected for " +
               std::to_string(kLostGrace) + " s: the server went away)";
        break;  // nobody is left to answer, nor to take a cancel
      }
    }
  }
  const bool answered = pending->done && pending->result;
  const Obs::ConstPtr latest = latest_;
  lock.unlock();

  if (answered) {
    const int obs_size = policy_->layout().size();
    res = [&] {
      CallResult r = ros_conv::callResultFromMsg(*pending->result, obs_size);
      // The server also ends a call on its subtask's end, and its result can arrive before the
      // observation topic shows that end: the final observation decides too, not only our cancel.
      r.subtask_done = res.subtask_done || pending->result->final_observation.subtask_done ||
                       (r.have_obs && policy_->subtaskSignature(r.obs) != start_sig);
      return r;
    }();
    if (res.have_obs && last) *last = pending->result->final_observation;
  } else {
    res.message = lost.empty() ? "no result from " + where : lost;
    if (!lost.empty()) client.stopTrackingGoal();
  }
  if (timed_out) res.outcome = CallResult::kNoResult;  // the server's own answer came too late
  if (!canceled.empty()) res.message = canceled + (res.message.empty() ? "" : ": " + res.message);
  if (!res.have_obs && latest && latest->episode == start.episode &&
      static_cast<int>(latest->data.size()) == policy_->layout().size()) {
    // No final observation from the server (it never answered, or had none): the newest one
    // of this episode is the best knowledge of where the call left the robot.
    res.have_obs = true;
    res.obs = latest->data;
    res.done = latest->done;
    res.success = latest->success;
    res.reason = latest->reason;
    if (last) *last = *latest;
  }
  return res;
}

mlps_msgs::SolveResult HpsNode::solve(const mlps_msgs::SolveGoal& goal,
                                      const std::function<bool()>& preempted) {
  std::lock_guard<std::mutex> solving(solve_mutex_);
  applyStagedPolicy();
  const auto started = Clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(Clock::now() - started).count();
  };
  mlps_msgs::SolveResult out;
  auto fail = [&](const std::string& why) {
    out.reason = "error";
    out.message = why;
    ROS_ERROR("hps_node: solve: %s", why.c_str());
    recordSolve(out, seconds());
    return out;
  };
  Obs obs;
  if (goal.reset) {
    mlps_msgs::ResetEnv srv;
    srv.request.use_seed = goal.use_seed;
    srv.request.seed = goal.seed;
    if (!reset_client_.waitForExistence(ros::Duration(cfg_.server_timeout)) ||
        !reset_client_.call(srv) || !srv.response.success)
      return fail(cfg_.sim + "/reset failed: " + srv.response.message);
    obs = srv.response.observation;
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latest_) return fail("no observation from " + cfg_.sim);
    obs = *latest_;
  }
  if (obs.done)
    return fail("the episode has already ended (" + obs.reason + "); solve with reset: true");
  const int horizon =
      goal.max_decisions > 0 ? static_cast<int>(goal.max_decisions) : cfg_.max_decisions;
  const bool explore = goal.explore || cfg_.explore;
  SolveEpisode ep(horizon);
  try {
    while (!ep.finished()) {
      if (preempted()) {
        ep.abort("preempted");
        break;
      }
      const std::vector<double> state = policy_->state(obs.data, ep.decisions());
      const PlannedCall call = policy_->decide(state, explore);
      const auto step = static_cast<std::uint32_t>(ep.decisions());
      marker_pub_.publish(ros_conv::decisionMarkers(call, obs.data, policy_->layout(), step,
                                                    cfg_.frame_id, ros::Time::now(),
                                                    cfg_.marker_scale));
      Obs last = obs;
      const CallResult res = runCall(call, obs, preempted, &last);
      const std::vector<double> next_state =
          res.have_obs ? policy_->state(res.obs, ep.decisions() + 1) : state;
      const HighLevelTransition t = ep.record(call, state, res, next_state);
      const auto d =
          ros_conv::toDecisionMsg(call, state, res, t, obs.episode, step, ros::Time::now());
      decision_pub_.publish(d);
      if (solve_server_ && solve_server_->isActive()) {
        mlps_msgs::SolveFeedback fb;
        fb.decision = d;
        solve_server_->publishFeedback(fb);
      }
      if (cfg_.record) {
        transition_pub_.publish(ros_conv::toTransitionMsg(t, policy_->algorithm(), obs.episode,
                                                          step, ros::Time::now()));
      }
      const std::string note = res.message.empty() ? "" : " (" + res.message + ")";
      ROS_INFO("hps_node: step %u: %s (k %d) z=%s Q=%.2f -> %s, reward %.1f, %d steps%s", step,
               call.skill.c_str(), call.k, list(call.z).c_str(), call.q, outcomeName(res.outcome),
               res.reward, res.low_steps, note.c_str());
      if (res.outcome == CallResult::kNoResult && !res.have_obs) {
        // Nothing is known of where the robot is: acting on with a stale state would be blind.
        ep.abort("error");
        out.message =
            "skill call " + call.skill + " gave no result and no observation: " + res.message;
        break;
      }
      obs = last;
    }
  } catch (const std::exception& e) {
    ep.abort("error");
    out.message = e.what();
  }
  out.success = ep.success();
  out.total_return = ep.totalReturn();
  out.steps = static_cast<std::uint32_t>(ep.decisions());
  out.low_level_steps = static_cast<std::uint32_t>(ep.lowLevelSteps());
  out.reason = ep.reason();
  if (out.message.empty())
    out.message = (ep.success() ? "solved" : "not solved") + std::string(" (") + ep.reason() + ")";
  ROS_INFO("hps_node: solve: %s, return %.1f in %u decisions (%u low-level steps)",
           out.message.c_str(), out.total_return, out.steps, out.low_level_steps);
  recordSolve(out, seconds());
  return out;
}

}  // namespace mlps_hps
