#include "skill_conversions.h"

#include "mlps_sim/ros/conversions.h"
#include "mlps_skills/runtime/learned_skill.h"

namespace mlps_skills {
namespace ros_conv {

SkillServerConfig readSkillServerConfig(const mlps_sim::ConfigReader& in) {
  SkillServerConfig c;
  c.skills = YAML::Node(YAML::NodeType::Undefined);  // a default Node is a defined null: true
  // `skills` is a list handed to SkillLibrary as is; the rest is read (and checked) here.
  YAML::Node rest =
      in.node() && in.node().IsMap() ? YAML::Clone(in.node()) : YAML::Node(YAML::NodeType::Map);
  if (rest["skills"] && !rest["skills"].IsNull()) c.skills = YAML::Clone(rest["skills"]);
  rest.remove("skills");
  const mlps_sim::ConfigReader r(rest, in.path());
  r.get("sim", c.sim);
  r.get("action_ns", c.action_ns);
  r.get("skill_dir", c.skill_dir);
  r.get("skill_order", c.skill_order);
  r.get("config_dir", c.config_dir);
  r.get("reload_period", c.reload_period, 0.0, 3600.0);
  r.get("diagnostics_period", c.diagnostics_period, 0.0, 3600.0);
  r.get("colocate", c.colocate);
  c.runner = readSkillRunnerConfig(r);
  if (!c.skill_dir.empty())
    c.skills = YAML::Node(YAML::NodeType::Undefined);  // a directory replaces the file's list
  if (!c.skills && c.skill_dir.empty())
    r.fail("skills", "(none)",
           "a list of {name, kind, ...}, or 'skill_dir' (a directory of artifacts)");
  if (c.sim.empty() || c.action_ns.empty())
    r.fail("sim", c.sim, "non-empty namespaces for sim and action_ns");
  r.rejectUnknownKeys();
  return c;
}

SkillLibrary makeLibrary(const SkillServerConfig& cfg) {
  setSkillBaseDir(cfg.config_dir);
  if (!cfg.skill_dir.empty()) return loadArtifactLibrary(cfg.skill_dir, cfg.skill_order);
  return SkillLibrary::fromYaml(cfg.skills, "skills");
}

GoalRequest goalFromMsg(const mlps_msgs::ExecuteSkillGoal& g) {
  GoalRequest r;
  r.skill = g.skill;
  r.k = g.k;
  r.z = g.z;
  r.max_steps = g.max_steps;
  return r;
}

mlps_msgs::SkillInfo toSkillInfoMsg(const SkillInfo& info, int k) {
  mlps_msgs::SkillInfo m;
  m.name = info.name;
  m.k = static_cast<std::uint32_t>(k);
  m.kind = toString(info.kind);
  m.z_dim = static_cast<std::uint32_t>(info.z_dim);
  m.z_lower = info.z_lower;
  m.z_upper = info.z_upper;
  m.duration = static_cast<std::uint32_t>(info.duration);
  m.run_to_duration = info.run_to_duration;
  return m;
}

ObservedStep observedStep(const mlps_msgs::Observation& o) {
  ObservedStep s;
  s.obs = o.data;
  s.reward = o.reward;
  s.done = o.done;
  s.success = o.success;
  s.subtask_done = o.subtask_done;
  s.reason = o.reason;
  return s;
}

ObservedStep observedStep(const mlps_sim::ColocatedState& s) {
  ObservedStep o;
  o.obs = s.obs;
  o.reward = s.result.reward;
  o.done = s.result.done;
  o.success = s.result.success;
  o.subtask_done = s.result.subtask_done;
  o.reason = s.result.reason;
  return o;
}

mlps_msgs::Observation toObservationMsg(const mlps_sim::ColocatedState& s,
                                        const mlps_sim::ObsLayout& layout,
                                        const std::string& frame_id) {
  const mlps_sim::ros_conv::ObsInfo info{s.episode, s.step, s.after_reset ? nullptr : &s.result};
  ros::Time stamp;
  stamp.fromNSec(static_cast<std::uint64_t>(s.stamp_ns));
  return mlps_sim::ros_conv::toObservationMsg(s.obs, layout, info, stamp, frame_id);
}

namespace {
using R = mlps_msgs::ExecuteSkillResult;
constexpr bool sameValue(SkillOutcome o, int v) { return static_cast<int>(o) == v; }
static_assert(sameValue(SkillOutcome::Unknown, R::UNKNOWN) &&
                  sameValue(SkillOutcome::Succeeded, R::SUCCEEDED) &&
                  sameValue(SkillOutcome::TimedOut, R::TIMED_OUT) &&
                  sameValue(SkillOutcome::Failed, R::FAILED) &&
                  sameValue(SkillOutcome::Preempted, R::PREEMPTED) &&
                  sameValue(SkillOutcome::Rejected, R::REJECTED) &&
                  sameValue(SkillOutcome::Aborted, R::ABORTED),
              "SkillOutcome must match mlps_msgs/ExecuteSkill.action's outcome constants");
}  // namespace

mlps_msgs::ExecuteSkillResult toResultMsg(const RunStatus& st, int steps, double total_return,
                                          const mlps_msgs::Observation* final_obs) {
  mlps_msgs::ExecuteSkillResult r;
  r.outcome = static_cast<std::uint8_t>(st.outcome);
  r.message = st.message;
  r.steps = static_cast<std::uint32_t>(steps);
  r.total_return = total_return;
  if (final_obs) r.final_observation = *final_obs;
  return r;
}

mlps_msgs::ExecuteSkillResult rejectedResult(const std::string& message) {
  mlps_msgs::ExecuteSkillResult r;
  r.outcome = mlps_msgs::ExecuteSkillResult::REJECTED;
  r.message = message;
  return r;
}

}  // namespace ros_conv
}  // namespace mlps_skills
