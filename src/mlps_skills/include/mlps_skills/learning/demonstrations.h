// Scripted demonstrations seeded into the RL replay before training: a named deviation from the
// paper for tasks whose dense reward has a local optimum that random exploration at a two-core
// budget does not leave (coffee push: the hand parked open at the mug, docs/experiments/
// coffee_skills.md). A scripted controller (runtime/scripted/) solves each training task from
// its hidden parameters, with Gaussian noise on its actions; the episodes go to the task's RL
// buffer only, so the critic sees what solving pays while the context encoder, the smoothness
// loss and every meta-test see only the policy's own episodes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_skills/learning/rollout.h"
#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

struct DemonstrationConfig {
  int episodes = 0;           // per training task (0: none, the paper's setting)
  double action_noise = 0.2;  // std of the Gaussian added to each scripted action, in [-1, 1] units
  // The controller's z: these entries of the task's hidden parameters, in order (its length is
  // the controller's z_dim). A controller whose target is center + z * half_range takes the
  // parameters themselves with center 0 and half_range 1.
  std::vector<int> task_params;
  YAML::Node controller;  // a scripted skill entry: {name, kind: scripted, controller, ...}
  // Behaviour cloning on the demonstrations (Nair et al. 2018, with TD3+BC's scale): the actor
  // loss gains bc_weight * max(1, mean|Q|) * ||mean action - demo action||^2 over a demonstration
  // batch per task, only where Q(s, a_demo) > Q(s, mean action) when q_filter (Nair's Q filter: the
  // clone gives way where the policy already does better). 0: the demonstrations only seed the
  // replay.
  double bc_weight = 0.0;
  bool q_filter = true;
};

// Reads `demonstrations` (mlps section); unknown keys and a controller that does not build are
// errors naming the key. Leaves the defaults when the section is absent.
DemonstrationConfig readDemonstrationConfig(const mlps_sim::ConfigReader& r);

// Builds the controller and checks it against the env: task_params in range of the family's
// parameters and as many as the controller's z_dim. Throws std::invalid_argument naming the key.
std::unique_ptr<Skill> makeDemonstrator(const DemonstrationConfig& c, const mlps_sim::Env& env);

// One episode of the demonstrator from env.reset(params, seed): its action plus N(0, noise^2),
// clipped to [-1, 1] and sent to the env times action_scale; recorded like rollout() (the stored
// action is the clipped one, in the policy's [-1, 1] units), observations restricted to
// obs_select.
Episode demonstrate(mlps_sim::Env& env, const mlps_sim::TaskParams& params, std::uint64_t seed,
                    Skill& demonstrator, const DemonstrationConfig& c, double action_scale,
                    std::mt19937_64& rng, const std::vector<int>& obs_select);

}  // namespace mlps_skills
