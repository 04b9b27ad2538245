// course ("ant-mix"): N consecutive barriers drawn from M obstacle-course families. The config
// seed fixes the order and each barrier's hidden parameter, so the family has no hidden
// parameter of its own (ParamSpec dim 0). Sparse reward: +per_barrier for each barrier passed,
// +final at the last goal; `reward: dense` adds each barrier's own dense reward.
#pragma once

#include <map>

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

// One barrier of a course: its family and hidden parameters (for evaluation code).
struct CourseBarrierSpec {
  std::string family;
  TaskParams params;
};

class CourseFamily : public TaskFamily {
 public:
  // Families a course can draw barriers from.
  static const std::vector<std::string>& barrierFamilies();

  CourseFamily(std::string name, std::map<std::string, std::unique_ptr<TaskFamily>> families,
               std::vector<CourseBarrierSpec> barriers, CorridorConfig corridor,
               CorridorReward mode, CourseRewards rewards, int horizon);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg);

  std::string name() const override { return name_; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

  const std::vector<CourseBarrierSpec>& barriers() const { return barriers_; }

  // Helpers for course-like families (course, goal_smooth), reading from the course's section:
  // the barrier family `name` configured from the sub-section of that name, sharing the
  // course-level corridor (a sub-section may not set its own).
  static std::unique_ptr<TaskFamily> makeSubFamily(const ConfigReader& r, const std::string& name);
  // reward (sparse | dense), per_barrier_reward, final_reward.
  static void readRewards(const ConfigReader& r, CorridorReward& mode, CourseRewards& rewards);

 private:
  std::string name_;
  std::map<std::string, std::unique_ptr<TaskFamily>> families_;
  std::vector<CourseBarrierSpec> barriers_;
  CorridorConfig corridor_;
  CorridorReward mode_;
  CourseRewards rewards_;
  int horizon_;
  ParamSpec spec_;  // empty
};

}  // namespace mlps_sim
