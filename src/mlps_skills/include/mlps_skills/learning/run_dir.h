// The start of a training run in an --out directory, shared by mlps_train and hps_train: what a
// fresh start refuses, what --overwrite removes, and the temporaries of killed saves that every
// start removes. Each function returns the lines to log (one per entry it removed or restored).
#pragma once

#include <string>
#include <vector>

namespace mlps_skills {

// A fresh start (no --resume) into dir: if dir holds any of `outputs` (a run's files and
// folders), throws std::runtime_error naming dir and what it holds, unless `overwrite`: then
// those are removed. `tool` names the command in the message ("mlps_train").
std::vector<std::string> claimRunDir(const std::string& dir,
                                     const std::vector<std::string>& outputs, bool overwrite,
                                     const std::string& tool);

// Removes what killed saves left in dir: checkpoint.tmp-* (staged checkpoints), and for each
// artifact name N, N.tmp-* (staged artifacts) and N.old-* (a previous artifact moved aside). An
// N.old-* whose N is missing (a save killed between its two renames) is the last artifact: it
// is renamed back to N instead.
std::vector<std::string> cleanStaleTemporaries(const std::string& dir,
                                               const std::vector<std::string>& artifacts);

}  // namespace mlps_skills
