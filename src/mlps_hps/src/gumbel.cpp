#include "mlps_hps/gumbel.h"

#include <stdexcept>

namespace mlps_hps {

torch::Tensor straightThrough(const torch::Tensor& soft) {
  torch::Tensor idx = soft.argmax(-1);
  torch::Tensor hard = torch::one_hot(idx, soft.size(-1)).to(soft.scalar_type());
  return (hard - soft).detach() + soft;
}

torch::Tensor gumbelSoftmax(const torch::Tensor& logits, double tau, bool hard,
                            at::Generator& gen) {
  if (!(tau > 0)) throw std::invalid_argument("gumbel-softmax temperature must be > 0");
  // U in (0, 1): keep away from 0 and 1 so that -log(-log U) stays finite.
  torch::Tensor u = torch::rand(logits.sizes(), gen, logits.options()).clamp(1e-10, 1.0 - 1e-7);
  torch::Tensor g = -torch::log(-torch::log(u));
  torch::Tensor soft = torch::softmax((logits + g) / tau, -1);
  return hard ? straightThrough(soft) : soft;
}

}  // namespace mlps_hps
