#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>

#include "mlps_skills/analysis/dtw.h"
#include "mlps_skills/learning/replay_buffer.h"

namespace mlps_skills {
namespace {

// Transition number i has obs = (i, 10 i, -i), action = (0.5 i), reward = i, next_obs = obs + 1.
void addNumbered(TaskReplay& b, int i, bool done = false) {
  const float obs[3] = {float(i), 10.0f * i, -float(i)};
  const float next[3] = {obs[0] + 1, obs[1] + 1, obs[2] + 1};
  const float act[1] = {0.5f * i};
  b.add(obs, act, float(i), next, done);
}

TEST(TaskReplay, RingOverwritesTheOldestTransitions) {
  TaskReplay b(3, 1, 4);
  for (int i = 0; i < 6; ++i) addNumbered(b, i);
  EXPECT_EQ(b.size(), 4);
  EXPECT_EQ(b.totalAdded(), 6);
  for (int k = 0; k < 4; ++k) {
    const auto t = b.get(k);
    EXPECT_EQ(t.reward, float(k + 2)) << "slot " << k;  // 0 and 1 were overwritten
    EXPECT_EQ(t.obs[1], 10.0f * (k + 2));
    EXPECT_EQ(t.next_obs[0], float(k + 3));
    EXPECT_EQ(t.action[0], 0.5f * (k + 2));
  }
  EXPECT_THROW(b.get(4), std::out_of_range);
  // Sampling only ever returns stored transitions.
  std::mt19937_64 rng(1);
  TransitionBatch batch;
  batch.resize(200, 3, 1);
  b.sample(200, rng, batch);
  for (int r = 0; r < 200; ++r) {
    EXPECT_GE(batch.reward[r], 2.0f);
    EXPECT_EQ(batch.obs[r * 3 + 1], 10.0f * batch.reward[r]);  // rows stay consistent
  }
}

TEST(TaskReplay, DoneIsStoredAsTerminalFlag) {
  TaskReplay b(3, 1, 8);
  addNumbered(b, 0);
  addNumbered(b, 1, true);
  EXPECT_FALSE(b.get(0).done);
  EXPECT_TRUE(b.get(1).done);
}

TEST(TaskReplay, TracksTrajectoriesWithSuccessMarksAndDtwStates) {
  TaskReplay b(3, 1, 100, {0, 2});  // DTW over obs dims 0 and 2
  for (int i = 0; i < 3; ++i) addNumbered(b, i);
  b.endTrajectory(false);
  for (int i = 10; i < 15; ++i) addNumbered(b, i);
  b.endTrajectory(true);
  ASSERT_EQ(b.trajectories().size(), 2u);
  const auto& fail = b.trajectories()[0];
  const auto& ok = b.trajectories()[1];
  EXPECT_EQ(fail.start, 0);
  EXPECT_EQ(fail.end, 3);
  EXPECT_FALSE(fail.success);
  EXPECT_EQ(ok.start, 3);
  EXPECT_EQ(ok.end, 8);
  EXPECT_TRUE(ok.success);
  EXPECT_TRUE(b.hasSuccess());
  EXPECT_EQ(b.numSuccesses(), 1);
  EXPECT_EQ(b.numTrajectories(), 2);
  // States: each step's obs dims (0, 2), then the final next_obs: 6 rows for 5 steps.
  const auto m = ok.stateMatrix();
  ASSERT_EQ(m.rows(), 6);
  ASSERT_EQ(m.cols(), 2);
  EXPECT_EQ(m(0, 0), 10.0);
  EXPECT_EQ(m(0, 1), -10.0);
  EXPECT_EQ(m(4, 0), 14.0);
  EXPECT_EQ(m(5, 0), 15.0);  // next_obs of step 14
  EXPECT_EQ(m(5, 1), -13.0);
  EXPECT_GT(dtw(fail.stateMatrix(), m), 0.0);
  // Whole-trajectory context (Algorithm 2).
  TransitionBatch tb;
  b.trajectoryTransitions(ok, tb);
  ASSERT_EQ(tb.rows, 5);
  EXPECT_EQ(tb.reward[0], 10.0f);
  EXPECT_EQ(tb.reward[4], 14.0f);
  std::mt19937_64 rng(3);
  EXPECT_TRUE(b.sampleSuccess(rng).success);
  EXPECT_THROW(b.endTrajectory(true), std::logic_error);  // nothing open
}

TEST(TaskReplay, OverwrittenTrajectoriesLeaveTheRingButSuccessesStayForDtw) {
  TaskReplay b(3, 1, 6, {0}, 2);
  for (int i = 0; i < 4; ++i) addNumbered(b, i);
  b.endTrajectory(true);
  for (int i = 4; i < 8; ++i) addNumbered(b, i);
  b.endTrajectory(false);
  // The first trajectory's transitions 0, 1 are gone: only the second is still in the ring.
  ASSERT_EQ(b.trajectories().size(), 1u);
  EXPECT_EQ(b.trajectories()[0].start, 4);
  ASSERT_EQ(b.successes().size(), 1u);
  EXPECT_FALSE(b.inRing(b.successes()[0]));
  EXPECT_EQ(b.successes()[0].stateMatrix().rows(), 5);
  TransitionBatch tb;
  EXPECT_THROW(b.trajectoryTransitions(b.successes()[0], tb), std::logic_error);
  // Bounded: only the newest max_successes are kept.
  for (int r = 0; r < 3; ++r) {
    addNumbered(b, 100 + r);
    b.endTrajectory(true);
  }
  ASSERT_EQ(b.successes().size(), 2u);
  EXPECT_EQ(b.successes()[1].stateMatrix()(0, 0), 102.0);
  EXPECT_EQ(b.numSuccesses(), 4);
}

TEST(TaskReplay, SamplingIsReproducibleWithASeed) {
  TaskReplay b(3, 1, 50);
  for (int i = 0; i < 50; ++i) addNumbered(b, i);
  TransitionBatch x, y;
  x.resize(64, 3, 1);
  y.resize(64, 3, 1);
  std::mt19937_64 r1(42), r2(42), r3(43);
  b.sample(64, r1, x);
  b.sample(64, r2, y);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(x.obs, y.obs);
  b.sample(64, r3, y);
  EXPECT_NE(x.reward, y.reward);
  // Uniform: every stored transition shows up in a long draw.
  TransitionBatch big;
  big.resize(5000, 3, 1);
  b.sample(5000, r1, big);
  std::vector<int> seen(50, 0);
  for (float r : big.reward) seen[static_cast<int>(r)]++;
  for (int i = 0; i < 50; ++i) EXPECT_GT(seen[i], 50) << i;  // expected 100 each
}

TEST(TaskReplay, ClearEmptiesButKeepsTheShape) {
  TaskReplay b(3, 1, 10, {0});
  for (int i = 0; i < 5; ++i) addNumbered(b, i);
  b.endTrajectory(true);
  b.clear();
  EXPECT_EQ(b.size(), 0);
  EXPECT_TRUE(b.trajectories().empty());
  EXPECT_FALSE(b.hasSuccess());
  std::mt19937_64 rng(1);
  TransitionBatch tb;
  tb.resize(1, 3, 1);
  EXPECT_THROW(b.sample(1, rng, tb), std::logic_error);
  addNumbered(b, 7);
  EXPECT_EQ(b.get(0).reward, 7.0f);
}

MultiTaskReplay filled() {
  MultiTaskReplay m(3, 3, 1, 8, 4, {0, 1});
  for (int task = 0; task < 3; ++task) {
    for (int ep = 0; ep < 2; ++ep) {
      for (int i = 0; i < 5; ++i) {
        const int v = 100 * task + 10 * ep + i;
        const float obs[3] = {float(v), 1, 2}, next[3] = {float(v + 1), 1, 2}, act[1] = {0};
        m.add(task, obs, act, float(v), next, i == 4, /*to_encoder=*/ep == 1);
      }
      m.endTrajectory(task, task != 2 && ep == 1);
    }
  }
  const float o[3] = {9, 9, 9}, a[1] = {1};
  m.add(0, o, a, 5.0f, o, false);  // an open trajectory must survive a checkpoint as well
  return m;
}

TEST(MultiTaskReplay, SamplesTaskMajorFromTheChosenBuffer) {
  const auto m = filled();
  std::mt19937_64 rng(5);
  TransitionBatch b;
  m.sample({2, 0}, 6, MultiTaskReplay::Buffer::kEncoder, rng, b);
  ASSERT_EQ(b.rows, 12);
  for (int r = 0; r < 6; ++r) {
    EXPECT_GE(b.reward[r], 210.0f);  // task 2's encoder buffer holds only episode 1
    EXPECT_LT(b.reward[r], 215.0f);
  }
  for (int r = 6; r < 12; ++r) EXPECT_LT(b.reward[r], 100.0f);
  EXPECT_TRUE(m.allHaveSuccess({0, 1}));
  EXPECT_FALSE(m.allHaveSuccess({0, 2}));
  EXPECT_THROW(m.rl(3), std::out_of_range);
}

TEST(MultiTaskReplay, SaveLoadRoundTripRestoresEverythingIncludingSampling) {
  const auto m = filled();
  const std::string path = "/tmp/mlps_skills_test_replay_" + std::to_string(::getpid()) + ".bin";
  m.save(path);
  auto r = MultiTaskReplay::load(path);
  EXPECT_TRUE(r == m);
  EXPECT_EQ(r.rl(0).totalAdded(), m.rl(0).totalAdded());
  EXPECT_TRUE(r.rl(0).trajectoryOpen());
  EXPECT_EQ(r.rl(1).successes().size(), m.rl(1).successes().size());
  std::mt19937_64 a(9), b(9);
  TransitionBatch x, y;
  m.sample({0, 1, 2}, 16, MultiTaskReplay::Buffer::kRl, a, x);
  r.sample({0, 1, 2}, 16, MultiTaskReplay::Buffer::kRl, b, y);
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(x.done, y.done);
  // Continuing after a reload gives the same buffer as continuing without one.
  auto m2 = m;
  const float o[3] = {1, 2, 3}, act[1] = {0};
  m2.add(0, o, act, 1.0f, o, true);
  m2.endTrajectory(0, true);
  r.add(0, o, act, 1.0f, o, true);
  r.endTrajectory(0, true);
  EXPECT_TRUE(r == m2);

  // Corruption and truncation are reported, naming the file.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto expectError = [&](const std::string& content, const std::string& needle) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      MultiTaskReplay::load(path);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expectError(bytes.substr(0, bytes.size() / 2), "truncated");
  auto flipped = bytes;
  flipped[bytes.size() / 2] ^= 1;
  expectError(flipped, "checksum mismatch");
  std::remove(path.c_str());
}

TEST(ReplayMemory, CostPerTransitionIsTheStoredFloats) {
  TaskReplay b(27, 2, 1000);
  // obs + next_obs + action + reward as float, done as one byte.
  EXPECT_EQ(b.memoryBytes(), 1000u * ((27 + 27 + 2 + 1) * 4 + 1));
}

}  // namespace
}  // namespace mlps_skills
