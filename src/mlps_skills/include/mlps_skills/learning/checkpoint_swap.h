// Crash-safe replacement of a checkpoint directory <dir>, shared by mlps_train and hps_train.
// Once a checkpoint was written, at no instant is there no complete one on disk, whatever kills
// interrupt a save (two in a row included):
//   1. the new checkpoint is written into a staged <dir>.tmp-<pid>-<n>, files and directory
//   fsynced;
//   2. a complete <dir> is renamed to <dir>.prev (an incomplete <dir> is removed and <dir>.prev,
//      then the complete one, is kept);
//   3. the staged directory is renamed to <dir>;
//   4. <dir>.prev (and <dir>.old, the previous protocol's name) is removed.
// findCheckpoint takes <dir> if it is complete, else <dir>.prev, else <dir>.old, and says why.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mlps_skills {

// A new empty directory <dir>.tmp-<pid>-<n> beside dir, to write a checkpoint into.
std::string stageCheckpoint(const std::string& dir);

// Steps 1-4 above for a staged directory whose files are all written. `required`: the files
// (relative names) every complete checkpoint holds. Throws std::runtime_error naming the path.
void commitCheckpoint(const std::string& staged, const std::string& dir,
                      const std::vector<std::string>& required);

// True if dir holds every `required` file, each non-empty.
bool isCompleteCheckpoint(const std::string& dir, const std::vector<std::string>& required);

struct FoundCheckpoint {
  std::string dir;   // the complete checkpoint to load; empty: there is none
  std::string note;  // non-empty when it is not <dir> itself: which one was taken and why
};
FoundCheckpoint findCheckpoint(const std::string& dir, const std::vector<std::string>& required);

namespace detail {
// Test hook: called with the step number (1-4) after each step of commitCheckpoint; a throw
// there stands for a kill at that point (nothing is cleaned up).
std::function<void(int)>& checkpointFaultHook();
}  // namespace detail

}  // namespace mlps_skills
