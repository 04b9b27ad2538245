// The co-located sim registry (mlps_sim/colocated_sim.h): a skill server finds the sim of its
// namespace, holds it weakly, and sees it expire when the sim node goes.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "mlps_sim/colocated_sim.h"

namespace mlps_sim {
namespace {

class FakeSim : public ColocatedSim {
 public:
  bool lockstep() override { return true; }
  bool state(ColocatedState*, ObsLayout*, std::string*) override { return true; }
  Step step(const std::vector<double>&, ColocatedState* out, std::string*) override {
    ++out->step;
    return Step::Stepped;
  }
  void publish() override {}
};

TEST(ColocatedSim, FoundUnderItsNamespaceUntilItsEnrollmentGoes) {
  auto sim = std::make_shared<FakeSim>();
  EXPECT_EQ(findColocatedSim("/sim_a"), nullptr);
  auto enrolled = enrollColocatedSim("/sim_a", sim);
  EXPECT_EQ(findColocatedSim("/sim_a"), sim);
  EXPECT_EQ(findColocatedSim("/sim_b"), nullptr);  // another namespace: topics
  enrolled.reset();
  EXPECT_EQ(findColocatedSim("/sim_a"), nullptr);
}

TEST(ColocatedSim, APeersWeakHandleExpiresWithTheSim) {
  auto sim = std::make_shared<FakeSim>();
  auto enrolled = enrollColocatedSim("/sim_c", sim);
  const std::weak_ptr<ColocatedSim> held = findColocatedSim("/sim_c");
  ASSERT_FALSE(held.expired());
  sim.reset();  // the nodelet unloaded: nothing keeps it alive, not even the registry
  EXPECT_TRUE(held.expired());
  EXPECT_EQ(findColocatedSim("/sim_c"), nullptr);
}

TEST(ColocatedSim, OneLiveSimPerNamespaceAndARestartedOneTakesItOver) {
  auto first = std::make_shared<FakeSim>();
  auto enrolled = enrollColocatedSim("/sim_d", first);
  EXPECT_THROW(enrollColocatedSim("/sim_d", std::make_shared<FakeSim>()), std::runtime_error);
  EXPECT_EQ(findColocatedSim("/sim_d"), first);
  // A restarted sim node enrolls while the old enrollment handle still exists (the old one is
  // gone); dropping the old handle later must not remove the new entry.
  first.reset();
  auto second = std::make_shared<FakeSim>();
  auto again = enrollColocatedSim("/sim_d", second);
  enrolled.reset();
  EXPECT_EQ(findColocatedSim("/sim_d"), second);
  again.reset();
  EXPECT_EQ(findColocatedSim("/sim_d"), nullptr);
}

}  // namespace
}  // namespace mlps_sim
