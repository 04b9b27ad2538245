// The wall-clock throttle of MLPS_*_THROTTLE_WALL: at most one line per period of steady time
// per call site, however fast or slow ros::Time moves.
#include <gtest/gtest.h>

#include <thread>

#include "mlps_sim/ros/log_throttle.h"

namespace mlps_sim {
namespace ros_conv {
namespace {

TEST(WallThrottle, PassesTheFirstCallThenOnePerPeriod) {
  std::atomic<std::int64_t> last{std::numeric_limits<std::int64_t>::min()};
  EXPECT_TRUE(wallThrottle(last, 0.2));
  int passed = 0;
  for (int i = 0; i < 1000; ++i) passed += wallThrottle(last, 0.2);
  EXPECT_EQ(passed, 0);  // a tight loop: all within the period
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_TRUE(wallThrottle(last, 0.2));
  EXPECT_FALSE(wallThrottle(last, 0.2));
}

TEST(WallThrottle, EachCallSiteHasItsOwnSlot) {
  std::atomic<std::int64_t> a{std::numeric_limits<std::int64_t>::min()};
  std::atomic<std::int64_t> b{std::numeric_limits<std::int64_t>::min()};
  EXPECT_TRUE(wallThrottle(a, 10.0));
  EXPECT_TRUE(wallThrottle(b, 10.0));
  EXPECT_FALSE(wallThrottle(a, 10.0));
}

}  // namespace
}  // namespace ros_conv
}  // namespace mlps_sim
