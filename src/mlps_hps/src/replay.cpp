#include "mlps_hps/replay.h"

#include <stdexcept>

namespace mlps_hps {

Replay::Replay(int capacity, int state_dim, int z_dim)
    : capacity_(capacity), state_dim_(state_dim), z_dim_(z_dim) {
  if (capacity < 1) throw std::invalid_argument("replay capacity must be >= 1");
  s_ = torch::zeros({capacity, state_dim});
  k_ = torch::zeros({capacity}, torch::kLong);
  z_ = torch::zeros({capacity, z_dim});
  r_ = torch::zeros({capacity, 1});
  s2_ = torch::zeros({capacity, state_dim});
  terminal_ = torch::zeros({capacity, 1});
}

void Replay::add(const std::vector<double>& s, int k, const std::vector<double>& z, double r,
                 const std::vector<double>& s2, bool terminal) {
  if (static_cast<int>(s.size()) != state_dim_ || static_cast<int>(s2.size()) != state_dim_ ||
      static_cast<int>(z.size()) != z_dim_) {
    throw std::invalid_argument("replay: transition dims (s " + std::to_string(s.size()) + ", z " +
                                std::to_string(z.size()) + ") do not match (" +
                                std::to_string(state_dim_) + ", " + std::to_string(z_dim_) + ")");
  }
  auto sa = s_.accessor<float, 2>();
  auto s2a = s2_.accessor<float, 2>();
  auto za = z_.accessor<float, 2>();
  for (int i = 0; i < state_dim_; ++i) {
    sa[next_][i] = static_cast<float>(s[i]);
    s2a[next_][i] = static_cast<float>(s2[i]);
  }
  for (int i = 0; i < z_dim_; ++i) za[next_][i] = static_cast<float>(z[i]);
  k_[next_] = k;
  r_[next_][0] = r;
  terminal_[next_][0] = terminal ? 1.0 : 0.0;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

Batch Replay::sample(int n, at::Generator& gen) const {
  if (size_ == 0) throw std::logic_error("replay: sample from an empty buffer");
  torch::Tensor idx = torch::randint(size_, {n}, gen, torch::kLong);
  return {s_.index_select(0, idx), k_.index_select(0, idx),  z_.index_select(0, idx),
          r_.index_select(0, idx), s2_.index_select(0, idx), terminal_.index_select(0, idx)};
}

std::vector<std::pair<const char*, torch::Tensor*>> Replay::fields() {
  return {{"replay.s", &s_}, {"replay.k", &k_},   {"replay.z", &z_},
          {"replay.r", &r_}, {"replay.s2", &s2_}, {"replay.terminal", &terminal_}};
}

void Replay::save(torch::serialize::OutputArchive& a) const {
  // fields() only hands out the tensors' addresses; saving reads through them.
  for (const auto& [name, t] : const_cast<Replay*>(this)->fields()) a.write(name, *t);
  a.write("replay.meta", torch::tensor({static_cast<int64_t>(size_), static_cast<int64_t>(next_),
                                        static_cast<int64_t>(capacity_)}));
}

void Replay::load(torch::serialize::InputArchive& a) {
  torch::Tensor meta;
  a.read("replay.meta", meta);
  if (meta[2].item<int64_t>() != capacity_) {
    throw std::runtime_error("checkpoint replay capacity " +
                             std::to_string(meta[2].item<int64_t>()) +
                             " differs from the configured " + std::to_string(capacity_));
  }
  for (const auto& [name, t] : fields()) a.read(name, *t);
  size_ = static_cast<int>(meta[0].item<int64_t>());
  next_ = static_cast<int>(meta[1].item<int64_t>());
}

}  // namespace mlps_hps
