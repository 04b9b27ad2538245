// mlps_sim::useOneComputeThread reaches libtorch without linking it (mlps_sim looks
// at::set_num_threads up at run time): a silent miss would train on every core.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "mlps_sim/common/threads.h"

namespace mlps_skills {
namespace {

TEST(ComputeThreads, UseOneComputeThreadSetsLibtorchsThreadCount) {
  torch::set_num_threads(2);
  ASSERT_EQ(torch::get_num_threads(), 2);
  mlps_sim::useOneComputeThread();
  EXPECT_EQ(torch::get_num_threads(), 1);
}

}  // namespace
}  // namespace mlps_skills
