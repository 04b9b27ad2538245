#include "mlps_skills/artifacts/torch_weights.h"

namespace mlps_skills {

void exportTensor(const torch::Tensor& t, const std::string& name, WeightFile& out) {
  torch::Tensor c = t.detach().to(torch::kFloat).contiguous();
  std::vector<int64_t> shape(c.sizes().begin(), c.sizes().end());
  out.set(name, shape, c.data_ptr<float>());
}

void exportModule(const torch::nn::Module& module, const std::string& prefix, WeightFile& out) {
  for (const auto& p : module.named_parameters(true))
    exportTensor(p.value(), prefix + p.key(), out);
  for (const auto& b : module.named_buffers(true)) exportTensor(b.value(), prefix + b.key(), out);
}

void importTensor(torch::Tensor& t, const std::string& name, const WeightFile& in) {
  std::vector<int64_t> shape(t.sizes().begin(), t.sizes().end());
  const WeightTensor& w = in.get(name, shape);
  torch::NoGradGuard ng;
  // from_blob does not copy; copy_ into the existing storage keeps optimizer references valid.
  t.copy_(torch::from_blob(const_cast<float*>(w.data.data()), shape, torch::kFloat));
}

void importModule(torch::nn::Module& module, const std::string& prefix, const WeightFile& in) {
  for (auto& p : module.named_parameters(true)) importTensor(p.value(), prefix + p.key(), in);
  for (auto& b : module.named_buffers(true)) importTensor(b.value(), prefix + b.key(), in);
}

}  // namespace mlps_skills
