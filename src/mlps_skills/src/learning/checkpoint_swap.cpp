#include "mlps_skills/learning/checkpoint_swap.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace mlps_skills {

namespace fs = std::filesystem;

namespace {

// A rename is durable only once the data it points to and the directory entry are on disk:
// without this a power loss after step 4 could leave a renamed directory of empty files.
void fsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("cannot open '" + p.string() +
                             "' to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error("cannot sync '" + p.string() + "': " + std::strerror(err));
}

fs::path parentOf(const fs::path& dir) {
  return dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
}

void step(int n) {
  if (detail::checkpointFaultHook()) detail::checkpointFaultHook()(n);
}

}  // namespace

std::function<void(int)>& detail::checkpointFaultHook() {
  static std::function<void(int)> hook;
  return hook;
}

std::string stageCheckpoint(const std::string& dir) {
  static std::atomic<int> counter{0};
  const fs::path staged =
      dir + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  fs::remove_all(staged);
  fs::create_directories(staged);
  return staged.string();
}

bool isCompleteCheckpoint(const std::string& dir, const std::vector<std::string>& required) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& f : required) {
    const fs::path p = fs::path(dir) / f;
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) == 0 || ec) return false;
  }
  return true;
}

void commitCheckpoint(const std::string& staged, const std::string& dir_in,
                      const std::vector<std::string>& required) {
  const fs::path dir(dir_in), prev(dir_in + ".prev"), legacy(dir_in + ".old");
  if (!isCompleteCheckpoint(staged, required))
    throw std::runtime_error("checkpoint staged in '" + staged + "' is incomplete (needs " +
                             std::to_string(required.size()) + " non-empty files)");
  for (const auto& e : fs::directory_iterator(staged))
    if (e.is_regular_file()) fsyncPath(e.path(), false);
  fsyncPath(staged, true);
  step(1);
  if (isCompleteCheckpoint(dir.string(), required)) {
    fs::remove_all(prev);  // the complete <dir> covers for it from here on
    fs::rename(dir, prev);
  } else {
    // Left by a kill (or absent): <dir>.prev, if any, is the complete checkpoint; keep it.
    fs::remove_all(dir);
  }
  fsyncPath(parentOf(dir), true);
  step(2);
  fs::rename(staged, dir);
  fsyncPath(parentOf(dir), true);
  step(3);
  fs::remove_all(prev);
  fs::remove_all(legacy);
  step(4);
}

FoundCheckpoint findCheckpoint(const std::string& dir, const std::vector<std::string>& required) {
  FoundCheckpoint f;
  if (isCompleteCheckpoint(dir, required)) {
    f.dir = dir;
    return f;
  }
  const std::string why = fs::exists(dir) ? "is incomplete" : "is missing";
  for (const std::string& other : {dir + ".prev", dir + ".old"}) {
    if (!isCompleteCheckpoint(other, required)) continue;
    f.dir = other;
    f.note = "checkpoint '" + dir + "' " + why + " (a save was killed); resuming from '" + other +
             "' instead";
    return f;
  }
  return f;
}

}  // namespace mlps_skills
