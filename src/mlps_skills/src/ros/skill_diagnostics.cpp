#include "skill_diagnostics.h"

#include <utility>

namespace mlps_skills {

SkillDiagnostics::SkillDiagnostics(ros::NodeHandle nh, const std::string& node,
                                   const std::vector<std::string>& skills, double period,
                                   std::function<bool()> sim_connected,
                                   std::function<std::string()> sim_link)
    : node_(node),
      sim_connected_(std::move(sim_connected)),
      sim_link_(std::move(sim_link)),
      order_(skills) {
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
  diagnostic_msgs::KeyValue link;
  link.key = "sim link";
  link.value = sim_link_();
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& skill : order_) {
      a.status.push_back(ros_conv::toDiagnosticStatus(
          stats_[skill].status(sim), ros_conv::diagnosticName(node_, skill), node_));
      a.status.back().values.push_back(link);
    }
  }
  pub_.publish(a);
}

}  // namespace mlps_skills
