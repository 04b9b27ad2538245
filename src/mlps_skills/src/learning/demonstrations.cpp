#include "mlps_skills/learning/demonstrations.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

DemonstrationConfig readDemonstrationConfig(const mlps_sim::ConfigReader& r) {
  DemonstrationConfig c;
  r.get("episodes", c.episodes, 0, 100000);
  r.get("action_noise", c.action_noise, 0.0, 10.0);
  r.get("bc_weight", c.bc_weight, 0.0, 1e6);
  r.get("q_filter", c.q_filter);
  std::vector<double> idx;
  r.get("task_params", idx);
  for (double v : idx) {
    if (v < 0 || v != static_cast<int>(v))
      r.fail("task_params", std::to_string(v), "allowed: indices of the task's hidden parameters");
    c.task_params.push_back(static_cast<int>(v));
  }
  if (r.has("controller")) {
    const mlps_sim::ConfigReader entry = r.child("controller");
    makeScriptedSkill(entry);  // a bad entry fails here, naming its key
    c.controller = YAML::Clone(entry.node());
  }
  r.rejectUnknownKeys();
  if (c.bc_weight > 0 && c.episodes == 0)
    r.fail("bc_weight", std::to_string(c.bc_weight), "needs episodes > 0 to clone");
  if (c.episodes > 0 && !c.controller.IsMap())
    r.fail("controller", "(missing)",
           "demonstrations need a scripted skill entry {name, kind: scripted, controller, ...}");
  return c;
}

std::unique_ptr<Skill> makeDemonstrator(const DemonstrationConfig& c, const mlps_sim::Env& env) {
  auto skill = makeScriptedSkill(mlps_sim::ConfigReader(c.controller, "demonstrations.controller"));
  const int n_params = env.family().paramSpec().dim();
  for (int i : c.task_params)
    if (i >= n_params)
      throw std::invalid_argument("demonstrations.task_params: index " + std::to_string(i) +
                                  " is past family '" + env.family().name() + "''s " +
                                  std::to_string(n_params) + " hidden parameters");
  if (static_cast<int>(c.task_params.size()) != skill->info().z_dim)
    throw std::invalid_argument(
        "demonstrations.task_params: " + std::to_string(c.task_params.size()) +
        " entries, but controller '" + skill->info().name + "' takes z_dim " +
        std::to_string(skill->info().z_dim));
  return skill;
}

Episode demonstrate(mlps_sim::Env& env, const mlps_sim::TaskParams& params, std::uint64_t seed,
                    Skill& demonstrator, const DemonstrationConfig& c, double action_scale,
                    std::mt19937_64& rng, const std::vector<int>& obs_select) {
  Episode e;
  env.reset(params, seed);
  demonstrator.bind(env.layout());
  std::vector<double> z;
  for (int i : c.task_params) z.push_back(params.at(i));
  demonstrator.begin(z);
  std::vector<float> cur, next;
  selectObservation(env.observation(), obs_select, cur);
  e.obs_dim = static_cast<int>(cur.size());
  e.act_dim = env.actionDim();
  std::normal_distribution<double> noise(0.0, c.action_noise);
  std::vector<double> scripted, act(e.act_dim);
  std::vector<float> a(e.act_dim);
  for (int t = 0; t < env.horizon(); ++t) {
    demonstrator.act(env.observation(), scripted);
    for (int i = 0; i < e.act_dim; ++i) {
      const double u = scripted.at(i) / action_scale + (c.action_noise > 0 ? noise(rng) : 0.0);
      a[i] = static_cast<float>(std::clamp(u, -1.0, 1.0));
      act[i] = action_scale * a[i];
    }
    mlps_sim::StepResult r = env.step(act);
    selectObservation(env.observation(), obs_select, next);
    recordTransition(e, cur, a.data(), r, next);
    cur.swap(next);
    if (r.done) break;
  }
  if (e.reason.empty()) e.reason = "cut";
  return e;
}

}  // namespace mlps_skills
