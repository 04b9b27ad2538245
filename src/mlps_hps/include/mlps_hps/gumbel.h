// Gumbel-softmax (Jang et al. 2017): a differentiable sample from Categorical(softmax(logits)).
#pragma once

#include <torch/torch.h>

namespace mlps_hps {

// softmax((logits + g) / tau) with g ~ Gumbel(0, 1) from `gen`, over the last dim. With hard,
// the forward value is the one-hot argmax (an exact categorical sample, whatever tau) while the
// gradient is that of the soft sample (straight-through estimator).
torch::Tensor gumbelSoftmax(const torch::Tensor& logits, double tau, bool hard, at::Generator& gen);

// one_hot(argmax(soft)) in the forward pass, d/d soft in the backward pass.
torch::Tensor straightThrough(const torch::Tensor& soft);

}  // namespace mlps_hps
