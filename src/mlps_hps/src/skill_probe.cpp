#include "mlps_hps/skill_probe.h"

#include <stdexcept>
#include <string>

#include "mlps_skills/analysis/z_sweep.h"

namespace mlps_hps {

namespace {

void checkCall(const Tpamdp& tp, int k, const std::vector<double>* z_unit) {
  if (k < 0 || k >= tp.numSkills())
    throw std::invalid_argument("skill index " + std::to_string(k) + " is outside [0, " +
                                std::to_string(tp.numSkills()) + ")");
  const int dim = tp.skills().info(k).z_dim;
  if (z_unit && static_cast<int>(z_unit->size()) != dim)
    throw std::invalid_argument("skill " + std::to_string(k) + " (" + tp.skills().info(k).name +
                                ") takes " + std::to_string(dim) + " z values, got " +
                                std::to_string(z_unit->size()));
}

}  // namespace

ProbeResult probeSkill(Tpamdp& tp, const mlps_sim::TaskParams& task, std::uint64_t seed,
                       const std::vector<ProbeCall>& prefix, int k, int per_dim) {
  for (const auto& c : prefix) checkCall(tp, c.k, &c.z_unit);
  checkCall(tp, k, nullptr);
  if (per_dim < 1)
    throw std::invalid_argument("grid: " + std::to_string(per_dim) + " points per dim (need >= 1)");
  mlps_skills::ParamBounds unit;
  unit.lower.assign(tp.skills().info(k).z_dim, -1.0);
  unit.upper.assign(tp.skills().info(k).z_dim, 1.0);
  // A discrete skill has one "grid point": no z.
  const std::vector<std::vector<double>> grid =
      unit.dim() == 0 ? std::vector<std::vector<double>>{{}} : mlps_skills::zGrid(unit, per_dim);
  ProbeResult r;
  for (const auto& z : grid) {
    tp.reset(task, seed);
    for (const auto& c : prefix) {
      r.after_prefix = tp.step(c.k, c.z_unit);
      if (tp.done())
        throw std::invalid_argument("the prefix ends the episode (" + r.after_prefix.reason + ")");
    }
    r.barriers_before = prefix.empty() ? 0 : r.after_prefix.subtasks_completed;
    ProbePoint p;
    p.z_unit = z;
    p.step = tp.step(k, z);
    p.advanced = p.step.subtasks_completed > r.barriers_before;
    r.advanced += p.advanced ? 1 : 0;
    r.points.push_back(std::move(p));
  }
  return r;
}

}  // namespace mlps_hps
