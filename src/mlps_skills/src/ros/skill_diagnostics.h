// skill_server's /diagnostics: one diagnostic_msgs/DiagnosticStatus per skill ("<node>: <skill>",
// hardware_id the node's name, the diagnostic_updater convention) from the ROS-free
// SkillCallStats, published every `period` s (0: never on a timer) and whenever a call ends.
// A plain publisher rather than diagnostic_updater: Debian has only diagnostic_msgs installed
// here, and the updater's one-status-per-task model would add a package for a loop of ten lines.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mlps_skills/ros/diagnostics.h"
#include "mlps_skills/runtime/call_stats.h"

namespace mlps_skills {
class SkillDiagnostics {
 public:
  // `node`: the private namespace of the server (its node or nodelet name); `skills`: the
  // statuses published from the start; `sim_connected` and `sim_link` (how a goal steps the sim
  // now: "co-located" or "topics", the value "sim link") are asked at each publication.
  SkillDiagnostics(ros::NodeHandle nh, const std::string& node,
                   const std::vector<std::string>& skills, double period,
                   std::function<bool()> sim_connected, std::function<std::string()> sim_link);

  // A call of `skill` ended; publishes at once. Thread-safe.
  void record(const std::string& skill, SkillOutcome outcome, double duration_s, int steps,
              const std::string& message);
  void publish();

 private:
  std::string node_;
  std::function<bool()> sim_connected_;
  std::function<std::string()> sim_link_;
  std::mutex mutex_;
  std::map<std::string, SkillCallStats> stats_;
  std::vector<std::string> order_;  // publication order: the skills, then others as they come
  ros::Publisher pub_;
  ros::WallTimer timer_;
};

}  // namespace mlps_skills
