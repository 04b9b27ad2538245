#include "mlps_sim/common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>

namespace mlps_sim {

namespace {
double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressReporter::ProgressReporter(std::FILE* out, double period_s)
    : ProgressReporter(out, period_s, out != nullptr && isatty(fileno(out)) == 1) {}

ProgressReporter::ProgressReporter(std::FILE* out, double period_s, bool terminal)
    : out_(out), period_s_(period_s), terminal_(terminal) {}

void ProgressReporter::update(double fraction, const std::string& text) {
  if (out_ == nullptr) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (!terminal_) {
    const double t = nowSeconds();
    if (last_print_ < 0.0 || t - last_print_ >= period_s_ || fraction >= 1.0) {
      printPlain(fraction, text);
      last_print_ = t;
      pending_.clear();
    } else {
      pending_ = text;
      pending_fraction_ = fraction;
    }
    return;
  }
  const int width = 30;
  std::string bar(static_cast<size_t>(fraction * width), '#');
  bar.resize(width, '.');
  std::fprintf(out_, "\r[%s] %s ", bar.c_str(), text.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressReporter::finish() {
  if (out_ == nullptr) return;
  if (terminal_) {
    if (drawn_) std::fprintf(out_, "\n");
    drawn_ = false;
  } else if (!pending_.empty()) {
    printPlain(pending_fraction_, pending_);
    pending_.clear();
  }
  std::fflush(out_);
}

void ProgressReporter::printPlain(double fraction, const std::string& text) {
  std::fprintf(out_, "[%3.0f%%] %s\n", 100.0 * fraction, text.c_str());
  std::fflush(out_);
}

std::string formatDuration(double seconds) {
  const int t = static_cast<int>(std::max(0.0, seconds));
  char b[32];
  std::snprintf(b, sizeof b, "%d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

}  // namespace mlps_sim
