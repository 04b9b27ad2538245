// A ROS-free CallStatus (mlps_skills/runtime/call_stats.h) as a diagnostic_msgs status: what
// skill_server and hps_node publish on /diagnostics. Header-only (diagnostic_msgs only).
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <string>

#include "mlps_skills/runtime/call_stats.h"

namespace mlps_skills {
namespace ros_conv {

// "<node without its leading slash>: <task>", as diagnostic_updater names a status.
inline std::string diagnosticName(const std::string& node, const std::string& task) {
  return (!node.empty() && node[0] == '/' ? node.substr(1) : node) + ": " + task;
}

inline diagnostic_msgs::DiagnosticStatus toDiagnosticStatus(const CallStatus& s,
                                                            const std::string& name,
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
}  // namespace mlps_skills
