// What the PAMDP agents (HPS, P-DQN, HyAR) share: the skill set, optional state normalisation,
// the sampling generator, their config readers, and saving / loading of what each registers in
// its constructor (modules and tensors = the weights of an artifact; optimisers, the generator
// and counters on top = the exactly resumable checkpoint state).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "mlps_hps/agent.h"

namespace mlps_hps {

// Layer widths under `key`: positive integers, at least one layer.
std::vector<int> readWidths(const mlps_sim::ConfigReader& r, const std::string& key,
                            const std::vector<int>& def);
// Optional input normalisation: `state_mean` / `state_std`, empty or state_dim entries (std > 0).
void readStateNorm(const mlps_sim::ConfigReader& r, int state_dim, std::vector<double>& mean,
                   std::vector<double>& std);
// `epsilon_start`, `epsilon_end` in [0, 1], `epsilon_decay_steps` >= 1.
void readEpsilon(const mlps_sim::ConfigReader& r, double& start, double& end, int& decay_steps);
// Linear decay from start to end over decay_steps env steps, then end.
double linearEpsilon(double start, double end, int decay_steps, std::int64_t steps);
// One gradient step on `loss`: zero_grad, backward, step of every optimiser given (null ones
// are skipped); returns the loss value.
double minimize(const torch::Tensor& loss,
                std::initializer_list<torch::optim::Optimizer*> optimizers);

class AgentBase : public PamdpAgent {
 public:
  at::Generator& generator() override { return gen_; }
  void saveWeights(torch::serialize::OutputArchive& a) override;
  void loadWeights(torch::serialize::InputArchive& a) override;
  void saveState(torch::serialize::OutputArchive& a) override;
  void loadState(torch::serialize::InputArchive& a) override;

 protected:
  // Throws std::invalid_argument for an empty skill set.
  AgentBase(const AgentContext& ctx, const std::vector<double>& state_mean,
            const std::vector<double>& state_std);

  torch::Tensor norm(const torch::Tensor& s) const { return (s - mean_) / std_; }
  int maxZDim() const;
  // [K, width]: row k has ones on skill k's first z_dim entries (a shared parameter head).
  torch::Tensor skillMasks(int width) const;

  // Registration, once per member in the constructor (names are the archive keys). The members
  // must not be reassigned afterwards (tensors may: they are held by address and loaded in place).
  void addModule(const std::string& name, torch::nn::Module& m) { modules_.emplace_back(name, &m); }
  void addTensor(const std::string& name, torch::Tensor& t, bool buffer) {
    tensors_.push_back({name, &t, buffer});
  }
  void addOptimizer(const std::string& name, torch::optim::Optimizer& o) {
    optimizers_.emplace_back(name, &o);
  }
  void addCounter(std::int64_t& c) { counters_.push_back(&c); }

  int ds_, K_;
  std::vector<mlps_skills::SkillInfo> skills_;
  torch::Tensor mean_, std_;
  at::Generator gen_;

 private:
  struct NamedTensor {
    std::string name;
    torch::Tensor* t;
    bool buffer;
  };
  std::vector<std::pair<std::string, torch::nn::Module*>> modules_;
  std::vector<NamedTensor> tensors_;
  std::vector<std::pair<std::string, torch::optim::Optimizer*>> optimizers_;
  std::vector<std::int64_t*> counters_;
};

}  // namespace mlps_hps
