// High-level replay: (s, k, z, r, s', terminal) in preallocated tensors (a ring of fixed size).
// z is whatever parameter vector the agent stores (HPS: skill k's unit z padded to the shared
// width; P-DQN: every skill's parameters).
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

namespace mlps_hps {

struct Batch {
  torch::Tensor s, k, z, r, s2, terminal;  // [N, ds], [N] long, [N, dz], [N, 1], [N, ds], [N, 1]
};

class Replay {
 public:
  Replay(int capacity, int state_dim, int z_dim);
  // terminal: no bootstrap (true episode end, not a horizon cut).
  void add(const std::vector<double>& s, int k, const std::vector<double>& z, double r,
           const std::vector<double>& s2, bool terminal);
  Batch sample(int n, at::Generator& gen) const;
  int size() const { return size_; }
  int capacity() const { return capacity_; }
  // Exact copy for checkpoints.
  void save(torch::serialize::OutputArchive& a) const;
  void load(torch::serialize::InputArchive& a);

 private:
  // The archive name of each tensor (checkpoints).
  std::vector<std::pair<const char*, torch::Tensor*>> fields();

  int capacity_, state_dim_, z_dim_;
  int size_ = 0, next_ = 0;
  torch::Tensor s_, k_, z_, r_, s2_, terminal_;
};

}  // namespace mlps_hps
