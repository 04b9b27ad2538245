// libtorch module <-> WeightFile (weights.h): every named parameter and buffer under a prefix,
// e.g. actor.trunk.0.weight, so that libtorch-free consumers load what the trainer learned.
#pragma once

#include <torch/torch.h>

#include <string>

#include "mlps_skills/artifacts/weights.h"

namespace mlps_skills {

// Adds module's parameters and buffers as `<prefix><name>` (float32, contiguous copies).
void exportModule(const torch::nn::Module& module, const std::string& prefix, WeightFile& out);
void exportTensor(const torch::Tensor& t, const std::string& name, WeightFile& out);

// Copies `<prefix><name>` into every parameter and buffer of the module; throws
// WeightFileError naming a missing tensor or a shape mismatch (expected vs found).
void importModule(torch::nn::Module& module, const std::string& prefix, const WeightFile& in);
void importTensor(torch::Tensor& t, const std::string& name, const WeightFile& in);

}  // namespace mlps_skills
