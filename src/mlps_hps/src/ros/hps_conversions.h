// Message <-> core conversions of hps_node (skill list, goals, results, decisions, transitions,
// markers): no node handles, unit-tested without a roscore.
#pragma once

#include <mlps_msgs/ExecuteSkillAction.h>
#include <mlps_msgs/HpsDecision.h>
#include <mlps_msgs/HpsTransition.h>
#include <mlps_msgs/ListSkills.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <string>
#include <vector>

#include "mlps_hps/solver.h"
#include "mlps_sim/config_reader.h"

namespace mlps_hps {
namespace ros_conv {

// Throws std::invalid_argument for an unknown kind.
mlps_skills::SkillInfo skillInfoFromMsg(const mlps_msgs::SkillInfo& m);
// The served skills in k order; throws std::invalid_argument if the list's k are not 0..K-1 in
// order.
std::vector<mlps_skills::SkillInfo> skillsFromList(const std::vector<mlps_msgs::SkillInfo>& list);

// The goal for <action_ns>/<call.skill>: the skill by name, z already mapped into its bounds,
// the skill's own duration.
mlps_msgs::ExecuteSkillGoal goalFromCall(const PlannedCall& call);
// The server's result; its final observation counts only if it has `obs_size` entries.
CallResult callResultFromMsg(const mlps_msgs::ExecuteSkillResult& r, int obs_size);

mlps_msgs::HpsDecision toDecisionMsg(const PlannedCall& call, const std::vector<double>& state,
                                     const CallResult& res, const HighLevelTransition& t,
                                     std::uint64_t episode, std::uint32_t step,
                                     const ros::Time& stamp);
mlps_msgs::HpsTransition toTransitionMsg(const HighLevelTransition& t, const std::string& algorithm,
                                         std::uint64_t episode, std::uint32_t step,
                                         const ros::Time& stamp);
HighLevelTransition transitionFromMsg(const mlps_msgs::HpsTransition& m);

// A text label "k skill z=[..] Q=.." and a sphere where the decision was taken (x, y_course of
// the observation when it has them, else the gripper's hand), one id per step so that an
// episode's decisions stay visible; `scale` sizes both (sphere 0.4, text 0.5, lifted 1.0 + 0.6 x
// (step mod 5) so that nearby labels do not overlap).
visualization_msgs::MarkerArray decisionMarkers(const PlannedCall& call,
                                                const std::vector<double>& obs,
                                                const mlps_sim::ObsLayout& layout,
                                                std::uint32_t step, const std::string& frame_id,
                                                const ros::Time& stamp, double scale = 1.0);

}  // namespace ros_conv
}  // namespace mlps_hps
