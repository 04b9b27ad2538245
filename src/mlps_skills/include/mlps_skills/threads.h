// Forwarding header, only for src/mlps_hps/src/tools/hps_train.cpp (edited on another branch of
// issue 26): the compute settings live in mlps_sim/common/threads.h. Delete this file once that
// tool includes the new header and calls mlps_sim::configureComputeProcess.
#pragma once

#include "mlps_sim/common/threads.h"

namespace mlps_skills {
using mlps_sim::blasCoreName;
using mlps_sim::configureComputeProcess;
using mlps_sim::keepFreedMemoryInHeap;
using mlps_sim::useOneComputeThread;
}  // namespace mlps_skills
