// Forwarding header, only for src/mlps_hps/src/tools/hps_train.cpp (edited on another branch of
// issue 26): the parser lives in mlps_sim/common/command_line.h. Delete this file once that tool
// includes the new header and says mlps_sim::CommandLine.
#pragma once

#include "mlps_sim/common/command_line.h"

namespace mlps_skills {
using mlps_sim::CommandLine;
using mlps_sim::parseNumber;
using mlps_sim::UsageError;
}  // namespace mlps_skills
