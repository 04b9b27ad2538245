#include "mlps_skills/learning/run_dir.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace mlps_skills {

namespace fs = std::filesystem;

namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::vector<std::string> claimRunDir(const std::string& dir,
                                     const std::vector<std::string>& outputs, bool overwrite,
                                     const std::string& tool) {
  std::vector<std::string> held;
  for (const auto& o : outputs)
    if (fs::exists(fs::path(dir) / o)) held.push_back(o);
  if (held.empty()) return {};
  std::string list;
  for (const auto& h : held) list += (list.empty() ? "" : ", ") + h;
  if (!overwrite)
    throw std::runtime_error("--out '" + dir + "' holds a run (" + list +
                             "); pass --resume to continue it, or --overwrite to delete it and "
                             "start over, or choose another --out (" +
                             tool + " --help)");
  std::vector<std::string> log;
  for (const auto& h : held) {
    fs::remove_all(fs::path(dir) / h);
    log.push_back("--overwrite: removed the earlier run's '" + (fs::path(dir) / h).string() + "'");
  }
  return log;
}

std::vector<std::string> cleanStaleTemporaries(const std::string& dir,
                                               const std::vector<std::string>& artifacts) {
  std::vector<std::string> log;
  if (!fs::is_directory(dir)) return log;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  // Newest first, so that of two moved-aside artifacts the later one is restored.
  std::sort(entries.begin(), entries.end(), [](const fs::path& a, const fs::path& b) {
    return fs::last_write_time(a) > fs::last_write_time(b);
  });
  for (const auto& p : entries) {
    const std::string n = p.filename().string();
    if (startsWith(n, "checkpoint.tmp-")) {
      fs::remove_all(p);
      log.push_back("removed '" + p.string() + "' (the staged checkpoint of a killed save)");
      continue;
    }
    for (const auto& a : artifacts) {
      const fs::path target = fs::path(dir) / a;
      if (startsWith(n, a + ".old-") && !fs::exists(target)) {
        fs::rename(p, target);
        log.push_back("restored '" + target.string() + "' from '" + p.string() +
                      "' (a save was killed between its renames)");
      } else if (startsWith(n, a + ".old-") || startsWith(n, a + ".tmp-")) {
        fs::remove_all(p);
        log.push_back("removed '" + p.string() + "' (left by a killed save of '" + a + "')");
      }
    }
  }
  return log;
}

}  // namespace mlps_skills
