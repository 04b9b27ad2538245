#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mlps_sim/env.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

// The env's state, to check that a rejected action took no step.
struct Snapshot {
  int step;
  double time;
  std::vector<double> obs, qpos;
  explicit Snapshot(const Env& e)
      : step(e.episodeStep()),
        time(e.data()->time),
        obs(e.observation()),
        qpos(e.data()->qpos, e.data()->qpos + e.model()->nq) {}
  bool operator==(const Snapshot& o) const {
    return step == o.step && time == o.time && obs == o.obs && qpos == o.qpos;
  }
};

void expectRejected(Env& env, const std::vector<double>& a, const std::string& needle) {
  const Snapshot before(env);
  try {
    env.step(a);
    ADD_FAILURE() << "accepted an action of length " << a.size();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_TRUE(Snapshot(env) == before) << "a rejected action changed the state";
}

TEST(EnvInput, WrongLengthAndNonFiniteActionsAreRejectedWithoutAStep) {
  for (const auto& robot : robotRegistry().names()) {
    SCOPED_TRACE(robot);
    auto env = test::makeEnv(robot, "goal");
    env->resetSampled(1);
    const size_t n = env->actionDim();
    env->step(std::vector<double>(n, 0.0));  // mid-episode, not just after reset
    const std::string expects = "expects " + std::to_string(n);
    expectRejected(*env, {}, expects);
    expectRejected(*env, std::vector<double>(n + 1, 0.0), expects);
    expectRejected(*env, std::vector<double>(n - 1, 0.0), expects);
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      for (size_t i = 0; i < n; ++i) {
        std::vector<double> a(n, 0.0);
        a[i] = bad;
        expectRejected(*env, a, "action[" + std::to_string(i) + "] is not finite");
      }
    }
    // The env is still usable.
    EXPECT_NO_THROW(env->step(std::vector<double>(n, 0.0)));
    EXPECT_EQ(env->episodeStep(), 2);
  }
}

TEST(EnvInput, ActionsAreClippedToTheControlRange) {
  // A too-large (finite) action is legal and acts like the limit.
  for (const std::string robot : {"ant", "point"}) {
    SCOPED_TRACE(robot);
    auto a = test::makeEnv(robot, "goal");
    auto b = test::makeEnv(robot, "goal");
    a->reset({0.0}, 5);
    b->reset({0.0}, 5);
    const size_t n = a->actionDim();
    for (int t = 0; t < 5; ++t) {
      a->step(std::vector<double>(n, 7.0));
      b->step(std::vector<double>(n, 1.0));
    }
    EXPECT_EQ(a->observation(), b->observation());
  }
}

}  // namespace
}  // namespace mlps_sim
