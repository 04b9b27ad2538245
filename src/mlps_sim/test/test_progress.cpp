// Progress output: a bar redrawn in place on a terminal, whole lines in a log.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "mlps_sim/common/progress.h"

namespace mlps_sim {
namespace {

std::string readBack(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

TEST(Progress, ALogGetsPlainLinesAtItsPeriodAndTheLastUpdate) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressReporter p(f, 3600.0, false);
    p.update(0.0, "0/4");
    p.update(0.25, "1/4");  // inside the period: held back
    p.update(0.5, "2/4");
    p.finish();  // the last update is printed
  }
  const std::string s = readBack(f);
  std::fclose(f);
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;
  EXPECT_EQ(s, "[  0%] 0/4\n[ 50%] 2/4\n");
}

TEST(Progress, ALogPrintsTheFinalUpdateAtOnce) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressReporter p(f, 3600.0, false);
  p.update(0.1, "a");
  p.update(1.0, "done");
  p.finish();  // nothing pending: no repeat
  const std::string s = readBack(f);
  std::fclose(f);
  EXPECT_EQ(s, "[ 10%] a\n[100%] done\n");
}

TEST(Progress, ATerminalGetsOneBarRedrawnInPlace) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressReporter p(f, 3600.0, true);
  p.update(0.5, "x");
  p.update(1.0, "y");
  p.finish();
  const std::string s = readBack(f);
  std::fclose(f);
  EXPECT_EQ(s, "\r[###############...............] x \r[##############################] y \n");
}

TEST(Progress, AFileIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(ProgressReporter(f).terminal());
  std::fclose(f);
}

TEST(Progress, DurationsReadAsHoursMinutesSeconds) {
  EXPECT_EQ(formatDuration(0), "0:00:00");
  EXPECT_EQ(formatDuration(3725.9), "1:02:05");
  EXPECT_EQ(formatDuration(-5), "0:00:00");
}

}  // namespace
}  // namespace mlps_sim
