// Progress of a long run on stderr: a bar redrawn in place on a terminal, plain lines at a fixed
// period when stderr goes to a file or a pipe (a log of \r-redrawn bars is one unreadable line).
#pragma once
#include <cstdio>
#include <string>

namespace mlps_sim {

class ProgressReporter {
 public:
  // `terminal` decides the style; by default whether `out` is a terminal. `period_s`: seconds
  // between plain lines (the first and the last update are always printed).
  explicit ProgressReporter(std::FILE* out = stderr, double period_s = 60.0);
  ProgressReporter(std::FILE* out, double period_s, bool terminal);

  // `fraction` in [0, 1] draws the bar; `text` follows it (counts, losses, eta).
  void update(double fraction, const std::string& text);
  // Ends the bar's line on a terminal; a plain log gets the last update if it was skipped.
  void finish();

  bool terminal() const { return terminal_; }

 private:
  void printPlain(double fraction, const std::string& text);

  std::FILE* out_;
  double period_s_;
  bool terminal_;
  double last_print_ = -1.0;  // steady-clock seconds of the last plain line, -1: none yet
  std::string pending_;       // the last update not printed (plain style)
  double pending_fraction_ = 0.0;
  bool drawn_ = false;
};

// "h:mm:ss", for elapsed and remaining times.
std::string formatDuration(double seconds);

}  // namespace mlps_sim
