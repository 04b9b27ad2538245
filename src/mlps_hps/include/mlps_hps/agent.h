// A PAMDP agent over an ordered skill set: acts (k, z in [-1, 1]^dz_k) from a high-level state
// and learns from high-level transitions. HPS and every baseline implement this, picked by the
// `algorithm` key through agentRegistry(), so the same CLI trains and evaluates them all.
#pragma once

#include <torch/torch.h>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mlps_hps/replay.h"
#include "mlps_sim/config_reader.h"
#include "mlps_sim/registry.h"
#include "mlps_skills/runtime/skill.h"

namespace mlps_hps {

struct Decision {
  int k = 0;
  std::vector<double> z;       // unit z of skill k (length z_dim_k)
  std::vector<double> stored;  // what goes into replay (width storedZDim())
  double q = std::numeric_limits<double>::quiet_NaN();  // the critic's value of the choice
};

// What an agent makes of skill k at a state, for diagnostics (hps_trace): the probability its
// discrete policy gives k (NaN if it has none) and its critic's value of k with the z the
// deterministic policy would send. A policy whose choice the critic rates below another k has a
// discrete policy that stopped following its critic.
struct SkillValue {
  double prob = std::numeric_limits<double>::quiet_NaN();
  double q = std::numeric_limits<double>::quiet_NaN();
};

struct AgentContext {
  int state_dim = 0;
  std::vector<mlps_skills::SkillInfo> skills;
  std::uint64_t seed = 0;
};

using Losses = std::map<std::string, double>;

class PamdpAgent {
 public:
  virtual ~PamdpAgent() = default;
  virtual std::string algorithm() const = 0;
  // explore: sample (training); otherwise the deterministic policy (evaluation).
  virtual Decision act(const std::vector<double>& state, bool explore) = 0;
  virtual int storedZDim() const = 0;
  // One entry per skill, in k order; empty if the agent does not say (the default).
  virtual std::vector<SkillValue> skillValues(const std::vector<double>& state) {
    (void)state;
    return {};
  }
  virtual Losses update(const Batch& batch) = 0;
  // Steps of representation pre-training on replay data before RL updates (HyAR's VAE); 0 if none.
  virtual int pretrainSteps() const { return 0; }
  virtual Losses pretrain(const Batch& batch) {
    (void)batch;
    return {};
  }
  // Called once per environment step (exploration schedules).
  virtual void onEnvStep() {}
  // Weights (artifact) and full learner state (checkpoint: + optimisers, targets, counters).
  virtual void saveWeights(torch::serialize::OutputArchive& a) = 0;
  virtual void loadWeights(torch::serialize::InputArchive& a) = 0;
  virtual void saveState(torch::serialize::OutputArchive& a) = 0;
  virtual void loadState(torch::serialize::InputArchive& a) = 0;
  // The generator all sampling uses (checkpointed with the state).
  virtual at::Generator& generator() = 0;
};

using AgentRegistry =
    mlps_sim::Registry<PamdpAgent, const AgentContext&, const mlps_sim::ConfigReader&>;
// hps (incl. the epsilon-greedy and HHQN ablations), pdqn, hyar (registries.cpp).
AgentRegistry& agentRegistry();

// Helpers shared by the agents.
torch::Tensor toTensor(const std::vector<double>& v);  // [1, n] float
std::vector<double> toVector(const torch::Tensor& t);  // flattened
// Saves / loads every named parameter and buffer of a module under prefix.
void saveModule(torch::serialize::OutputArchive& a, const std::string& prefix,
                const torch::nn::Module& m);
void loadModule(torch::serialize::InputArchive& a, const std::string& prefix, torch::nn::Module& m);
void saveOptimizer(torch::serialize::OutputArchive& a, const std::string& name,
                   const torch::optim::Optimizer& o);
void loadOptimizer(torch::serialize::InputArchive& a, const std::string& name,
                   torch::optim::Optimizer& o);
void saveGenerator(torch::serialize::OutputArchive& a, const std::string& name, at::Generator& g);
void loadGenerator(torch::serialize::InputArchive& a, const std::string& name, at::Generator& g);

}  // namespace mlps_hps
