// Message <-> core conversions and the parameter tree of skill_server; no node handles, unit-
// tested without a roscore.
#pragma once

#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/Observation.h>
#include <mlps_msgs/SkillInfo.h>

#include <string>
#include <vector>

#include "mlps_sim/colocated_sim.h"
#include "mlps_sim/config_reader.h"
#include "mlps_skills/runtime/skill_runner.h"

namespace mlps_skills {
namespace ros_conv {

struct SkillServerConfig {
  std::string sim = "/sim";              // namespace of sim_node (observation, command, reset)
  std::string action_ns = "/skills";     // one action server per skill: <action_ns>/<name>
  YAML::Node skills;                     // the library list (SkillLibrary::fromYaml), or:
  std::string skill_dir;                 // a directory of artifacts ...
  std::vector<std::string> skill_order;  // ... in this order (default: sorted by name)
  std::string config_dir;                // base of relative artifact paths
  double reload_period = 1.0;            // s between artifact checks (0: only on ~reload)
  double diagnostics_period = 1.0;       // s between /diagnostics messages (0: only at call ends)
  bool colocate = true;  // lockstep: step a sim_node nodelet of this process by calls, if any
  SkillRunnerConfig runner;
};
// Keys: the above plus the SkillRunnerConfig keys at top level. skill_dir, when set, replaces
// skills. Throws ConfigError naming key, value and what is allowed.
SkillServerConfig readSkillServerConfig(const mlps_sim::ConfigReader& r);
// The library the config describes.
SkillLibrary makeLibrary(const SkillServerConfig& cfg);

GoalRequest goalFromMsg(const mlps_msgs::ExecuteSkillGoal& g);
mlps_msgs::SkillInfo toSkillInfoMsg(const SkillInfo& info, int k);
ObservedStep observedStep(const mlps_msgs::Observation& o);
ObservedStep observedStep(const mlps_sim::ColocatedState& s);
// The Observation message a co-located sim would have published for `s`.
mlps_msgs::Observation toObservationMsg(const mlps_sim::ColocatedState& s,
                                        const mlps_sim::ObsLayout& layout,
                                        const std::string& frame_id);
mlps_msgs::ExecuteSkillResult toResultMsg(const RunStatus& st, int steps, double total_return,
                                          const mlps_msgs::Observation* final_obs);
mlps_msgs::ExecuteSkillResult rejectedResult(const std::string& message);

}  // namespace ros_conv
}  // namespace mlps_skills
