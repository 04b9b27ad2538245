#include "skill_diagnostics.h"

#include <diagnostic_msgs/KeyValue.h>

#include <utility>

namespace mlps_skills {
namespace ros_conv {

diagnostic_msgs::DiagnosticStatus toDiagnosticStatus(const CallStatus& s, const std::string& name,
                                                     const std::string& hardware_id) {
  diagnostic_msgs::DiagnosticStatus d;
  d.level = static_cast<std::uint8_t>(s.level);
  d.name = name;
  d.message = s.message;
  d.hardware_id = hardware_id;
  for (const auto& [key, value] : s.values) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    d.values.push_back(kv);
  }
  return d;
}

}  // namespace ros_conv

SkillDiagnostics::SkillDiagnostics(ros::NodeHandle nh, const std::string& node,
                                   const std::vector<std::string>& skills, double period,
                                   std::function<bool()> sim_connected)
    : node_(node), sim_connected_(std::move(sim_connected)), order_(skills) {
  for (const auto& s : skills) stats_[s];
  pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  if (period > 0)
    timer_ = nh.createWallTimer(ros::WallDuration(period),
                                [this](const ros::WallTimerEvent&) { publish(); });
}

void SkillDiagnostics::record(const std::string& skill, SkillOutcome outcome, double duration_s,
                              int steps, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stats_.count(skill)) order_.push_back(skill);
    stats_[skill].record(outcome, duration_s, steps, message);
  }
  publish();
}

void SkillDiagnostics::publish() {
  const bool sim = sim_connected_();
  // "<node without the leading slash>: <skill>", as diagnostic_updater names its tasks.
  const std::string prefix = (!node_.empty() && node_[0] == '/' ? node_.substr(1) : node_) + ": ";
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& skill : order_)
      a.status.push_back(
          ros_conv::toDiagnosticStatus(stats_[skill].status(sim), prefix + skill, node_));
  }
  pub_.publish(a);
}

}  // namespace mlps_skills
