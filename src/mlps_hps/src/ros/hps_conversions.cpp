#include "hps_conversions.h"

#include <cstdio>
#include <stdexcept>

namespace mlps_hps {
namespace ros_conv {

mlps_skills::SkillInfo skillInfoFromMsg(const mlps_msgs::SkillInfo& m) {
  mlps_skills::SkillInfo i;
  i.name = m.name;
  i.kind = mlps_skills::skillKindFromString(m.kind);
  i.z_dim = static_cast<int>(m.z_dim);
  i.z_lower = m.z_lower;
  i.z_upper = m.z_upper;
  i.duration = static_cast<int>(m.duration);
  i.run_to_duration = m.run_to_duration;
  return i;
}

std::vector<mlps_skills::SkillInfo> skillsFromList(const std::vector<mlps_msgs::SkillInfo>& list) {
  std::vector<mlps_skills::SkillInfo> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].k != i) {
      throw std::invalid_argument("ListSkills entry " + std::to_string(i) + " ('" + list[i].name +
                                  "') has k = " + std::to_string(list[i].k) +
                                  "; expected the skills in k order");
    }
    out.push_back(skillInfoFromMsg(list[i]));
  }
  return out;
}

mlps_msgs::ExecuteSkillGoal goalFromCall(const PlannedCall& call) {
  mlps_msgs::ExecuteSkillGoal g;
  g.skill = call.skill;
  g.k = call.k;
  g.z = call.z;
  g.max_steps = 0;
  return g;
}

CallResult callResultFromMsg(const mlps_msgs::ExecuteSkillResult& r, int obs_size) {
  CallResult c;
  c.outcome = r.outcome;
  c.message = r.message;
  c.reward = r.total_return;
  c.low_steps = static_cast<int>(r.steps);
  const auto& o = r.final_observation;
  c.have_obs = obs_size > 0 && static_cast<int>(o.data.size()) == obs_size;
  if (c.have_obs) {
    c.obs = o.data;
    c.done = o.done;
    c.success = o.success;
    c.reason = o.reason;
  }
  return c;
}

mlps_msgs::HpsDecision toDecisionMsg(const PlannedCall& call, const std::vector<double>& state,
                                     const CallResult& res, const HighLevelTransition& t,
                                     std::uint64_t episode, std::uint32_t step,
                                     const ros::Time& stamp) {
  mlps_msgs::HpsDecision m;
  m.header.stamp = stamp;
  m.episode = episode;
  m.step = step;
  m.state = state;
  m.k = static_cast<std::uint32_t>(call.k);
  m.skill = call.skill;
  m.z_unit = call.z_unit;
  m.z = call.z;
  m.q = call.q;
  m.outcome = static_cast<std::uint8_t>(res.outcome);
  m.outcome_name = outcomeName(res.outcome);
  m.message = res.message;
  m.subtask_done = res.subtask_done;
  m.reward = res.reward;
  m.low_level_steps = static_cast<std::uint32_t>(res.low_steps);
  m.done = t.done;
  m.success = t.success;
  m.reason = t.reason;
  return m;
}

mlps_msgs::HpsTransition toTransitionMsg(const HighLevelTransition& t, const std::string& algorithm,
                                         std::uint64_t episode, std::uint32_t step,
                                         const ros::Time& stamp) {
  mlps_msgs::HpsTransition m;
  m.header.stamp = stamp;
  m.algorithm = algorithm;
  m.episode = episode;
  m.step = step;
  m.state = t.state;
  m.k = static_cast<std::uint32_t>(t.k);
  m.z_stored = t.stored;
  m.reward = t.reward;
  m.next_state = t.next_state;
  m.terminal = t.terminal;
  m.done = t.done;
  m.success = t.success;
  return m;
}

HighLevelTransition transitionFromMsg(const mlps_msgs::HpsTransition& m) {
  HighLevelTransition t;
  t.state = m.state;
  t.k = static_cast<int>(m.k);
  t.stored = m.z_stored;
  t.reward = m.reward;
  t.next_state = m.next_state;
  t.terminal = m.terminal;
  t.done = m.done;
  t.success = m.success;
  return t;
}

visualization_msgs::MarkerArray decisionMarkers(const PlannedCall& call,
                                                const std::vector<double>& obs,
                                                const mlps_sim::ObsLayout& layout,
                                                std::uint32_t step, const std::string& frame_id,
                                                const ros::Time& stamp, double scale) {
  double x = 0.0, y = 0.0, z = 0.0;
  if (layout.has("x") && layout.entry("x").start < static_cast<int>(obs.size()))
    x = obs[layout.entry("x").start];
  if (layout.has("y_course") && layout.entry("y_course").start < static_cast<int>(obs.size()))
    y = obs[layout.entry("y_course").start];
  else if (layout.has("y") && layout.entry("y").start < static_cast<int>(obs.size()))
    y = obs[layout.entry("y").start];
  if (!layout.has("x") && layout.has("hand") && layout.entry("hand").size == 3 &&
      layout.entry("hand").start + 3 <= static_cast<int>(obs.size())) {
    const int h = layout.entry("hand").start;
    x = obs[h];
    y = obs[h + 1];
    z = obs[h + 2];
  }
  std::string label =
      std::to_string(step) + ": " + call.skill + " (k " + std::to_string(call.k) + ") z=[";
  char buf[32];
  for (std::size_t i = 0; i < call.z.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.2f", i ? ", " : "", call.z[i]);
    label += buf;
  }
  std::snprintf(buf, sizeof buf, "] Q=%.1f", call.q);
  label += buf;

  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.pose.position.x = x;
  m.pose.position.y = y;
  m.pose.position.z = z;
  m.ns = "hps_decision";
  m.id = static_cast<int>(step);
  m.type = visualization_msgs::Marker::SPHERE;
  m.scale.x = m.scale.y = m.scale.z = 0.4 * scale;
  // Colour by skill so the sequence of k reads at a glance.
  static const float palette[][3] = {{0.9f, 0.3f, 0.2f}, {0.2f, 0.6f, 0.9f}, {0.3f, 0.8f, 0.3f},
                                     {0.9f, 0.7f, 0.1f}, {0.7f, 0.3f, 0.8f}, {0.5f, 0.5f, 0.5f}};
  const auto& c = palette[call.k % 6];
  m.color.r = c[0];
  m.color.g = c[1];
  m.color.b = c[2];
  m.color.a = 0.9f;
  arr.markers.push_back(m);
  m.ns = "hps_label";
  m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  // Lifted by 1, 1.6, 2.2, 2.8, 3.4 (x scale) in turn, so that the labels of decisions taken near
  // one another (the gripper's) do not overlap.
  m.pose.position.z = z + scale * (1.0 + 0.6 * (step % 5));
  m.scale.x = m.scale.y = 0.0;
  m.scale.z = 0.5 * scale;
  m.color.r = m.color.g = m.color.b = 1.0f;
  m.text = label;
  arr.markers.push_back(m);
  return arr;
}

}  // namespace ros_conv
}  // namespace mlps_hps
