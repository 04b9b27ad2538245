#include "mlps_skills/runtime/skill_runner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mlps_skills {

const char* toString(SkillOutcome o) {
  switch (o) {
    case SkillOutcome::Unknown:
      return "UNKNOWN";
    case SkillOutcome::Succeeded:
      return "SUCCEEDED";
    case SkillOutcome::TimedOut:
      return "TIMED_OUT";
    case SkillOutcome::Failed:
      return "FAILED";
    case SkillOutcome::Preempted:
      return "PREEMPTED";
    case SkillOutcome::Rejected:
      return "REJECTED";
    case SkillOutcome::Aborted:
      return "ABORTED";
  }
  return "?";
}

SkillRunnerConfig readSkillRunnerConfig(const mlps_sim::ConfigReader& r) {
  SkillRunnerConfig c;
  r.get("feedback_every", c.feedback_every, 1, 1000000);
  r.get("clip_z", c.clip_z);
  r.get("max_steps_limit", c.max_steps_limit, 1, 100000000);
  r.get("sim_wait", c.sim_wait, 0.0, 3600.0);
  r.get("step_timeout", c.step_timeout, 0.001, 3600.0);
  r.get("reset_if_done", c.reset_if_done);
  r.get("done_grace", c.done_grace, 0.0, 60.0);
  r.getChoice("mode", c.mode, {"lockstep", "realtime"});
  return c;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

CheckedGoal reject(std::string msg) {
  CheckedGoal g;
  g.message = std::move(msg);
  return g;
}

}  // namespace

CheckedGoal checkGoal(const SkillLibrary& lib, const GoalRequest& goal,
                      const SkillRunnerConfig& cfg, const std::string& expected_name) {
  int k = -1;
  if (!expected_name.empty()) {
    if (!goal.skill.empty() && goal.skill != expected_name)
      return reject("goal names skill '" + goal.skill + "' but this action server runs '" +
                    expected_name + "' (leave skill empty or send it to /skills/" + goal.skill +
                    ")");
    try {
      k = lib.index(expected_name);
    } catch (const std::exception& e) {
      return reject(e.what());
    }
  } else if (!goal.skill.empty()) {
    try {
      k = lib.index(goal.skill);
    } catch (const std::exception& e) {
      return reject(e.what());
    }
  } else {
    if (goal.k < 0 || goal.k >= lib.size())
      return reject("unknown skill k = " + std::to_string(goal.k) + "; expected 0.." +
                    std::to_string(lib.size() - 1) + " (" + mlps_sim::joinStrings(lib.names()) +
                    ")");
    k = goal.k;
  }
  const SkillInfo& info = lib.info(k);
  CheckedGoal g;
  g.k = k;
  if (static_cast<int>(goal.z.size()) != info.z_dim)
    return reject("skill '" + info.name + "' expects z of length " + std::to_string(info.z_dim) +
                  "; got " + std::to_string(goal.z.size()));
  for (int i = 0; i < info.z_dim; ++i)
    if (!std::isfinite(goal.z[i]))
      return reject("skill '" + info.name + "': z[" + std::to_string(i) + "] = " + num(goal.z[i]) +
                    " is not finite; expected a number in [" + num(info.z_lower[i]) + ", " +
                    num(info.z_upper[i]) + "]");
  if (goal.max_steps > static_cast<std::uint32_t>(cfg.max_steps_limit))
    return reject("max_steps " + std::to_string(goal.max_steps) + " exceeds the limit " +
                  std::to_string(cfg.max_steps_limit) + " (0 = the skill's duration " +
                  std::to_string(info.duration) + ")");
  g.max_steps = goal.max_steps > 0 ? static_cast<int>(goal.max_steps) : info.duration;
  g.z = goal.z;
  std::vector<std::string> clipped;
  for (int i = 0; i < info.z_dim; ++i) {
    const double lo = info.z_lower[i], hi = info.z_upper[i];
    if (g.z[i] >= lo && g.z[i] <= hi) continue;
    const std::string what = "z[" + std::to_string(i) + "] = " + num(g.z[i]) + " outside [" +
                             num(lo) + ", " + num(hi) + "]";
    if (!cfg.clip_z) return reject("skill '" + info.name + "': " + what + " (clip_z is off)");
    g.z[i] = std::clamp(g.z[i], lo, hi);
    clipped.push_back(what + " clipped to " + num(g.z[i]));
  }
  g.ok = true;
  g.clipped = !clipped.empty();
  if (g.clipped) g.message = mlps_sim::joinStrings(clipped, "; ");
  return g;
}

SkillRun::SkillRun(Skill& skill, const CheckedGoal& goal, int feedback_every)
    : skill_(skill), goal_(goal), feedback_every_(std::max(1, feedback_every)) {
  if (!goal_.ok) throw std::invalid_argument("SkillRun: goal was rejected: " + goal_.message);
}

RunStatus SkillRun::finish(SkillOutcome o, const std::string& msg) {
  status_.finished = true;
  status_.outcome = o;
  status_.message = msg;
  if (goal_.clipped && o != SkillOutcome::Rejected) status_.message += " (" + goal_.message + ")";
  return status_;
}

RunStatus SkillRun::start(const std::vector<double>& obs, bool episode_done,
                          const std::string& reason) {
  if (episode_done)
    return finish(SkillOutcome::Failed, "the episode had already ended (" +
                                            (reason.empty() ? std::string("done") : reason) +
                                            ") before the goal started; reset the simulator");
  try {
    skill_.begin(goal_.z);
    skill_.act(obs, action_);
  } catch (const std::exception& e) {
    return finish(SkillOutcome::Aborted, std::string("skill failed to act: ") + e.what());
  }
  return status_;
}

RunStatus SkillRun::observe(const ObservedStep& s) {
  if (status_.finished) return status_;
  ++steps_;
  return_ += s.reward;
  mlps_sim::StepResult r;
  r.reward = s.reward;
  r.done = s.done;
  r.success = s.success;
  r.reason = s.reason;
  // The episode's success ends the subtask too (families without subtasks never set it).
  r.subtask_done = s.subtask_done || s.success;
  const std::string after = " after " + std::to_string(steps_) + " steps";
  if (skill_.finished(s.obs, r)) return finish(SkillOutcome::Succeeded, "subtask done" + after);
  if (s.done)
    return finish(SkillOutcome::Failed,
                  "episode ended (" + (s.reason.empty() ? "done" : s.reason) + ")" + after);
  if (steps_ >= goal_.max_steps)
    return finish(SkillOutcome::TimedOut,
                  "step limit " + std::to_string(goal_.max_steps) + " reached");
  try {
    skill_.act(s.obs, action_);
  } catch (const std::exception& e) {
    return finish(SkillOutcome::Aborted, std::string("skill failed to act: ") + e.what());
  }
  return status_;
}

RunStatus SkillRun::preempt(const std::string& why) {
  if (status_.finished) return status_;
  return finish(SkillOutcome::Preempted, why + " after " + std::to_string(steps_) + " steps");
}

RunStatus SkillRun::abort(const std::string& why) {
  if (status_.finished) return status_;
  return finish(SkillOutcome::Aborted, why);
}

void LayoutBinding::ensure(SkillLibrary& lib, const mlps_sim::ObsLayout& layout) {
  if (bound_ && layout == layout_) return;
  bound_ = false;
  lib.bind(layout);
  layout_ = layout;
  bound_ = true;
}

InProcessResult runInProcess(mlps_sim::Env& env, Skill& skill, const CheckedGoal& goal) {
  SkillRun run(skill, goal, 1 << 30);
  InProcessResult out;
  RunStatus st = run.start(env.observation(), env.done());
  ObservedStep s;
  while (!st.finished) {
    const mlps_sim::StepResult r = env.step(run.action());
    s.obs = env.observation();
    s.reward = r.reward;
    s.done = r.done;
    s.success = r.success;
    s.reason = r.reason;
    s.subtask_done = r.subtask_done;
    st = run.observe(s);
  }
  out.status = st;
  out.steps = run.steps();
  out.total_return = run.totalReturn();
  return out;
}

}  // namespace mlps_skills
