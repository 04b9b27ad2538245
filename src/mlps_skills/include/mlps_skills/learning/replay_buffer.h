// Per-task replay for PEARL-style meta-RL (App. A.1): a bounded ring of transitions plus the
// bookkeeping of whole trajectories (where they start and end, whether they succeeded, and the
// configured state dims for the DTW smoothness loss). MultiTaskReplay keeps an RL buffer and an
// encoder (context) buffer per training task, as PEARL does.
//
// Batches are plain row-major float arrays so the libtorch side wraps them with torch::from_blob
// without copying; this header does not depend on libtorch.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace mlps_skills {

struct Transition {
  std::vector<float> obs, action;
  float reward = 0.0f;
  std::vector<float> next_obs;
  bool done = false;  // terminal (bootstrap with 0), NOT truncation at the horizon
};

// rows x dims, row-major. reward and done have one entry per row (done is 0 or 1).
struct TransitionBatch {
  int rows = 0, obs_dim = 0, action_dim = 0;
  std::vector<float> obs, action, reward, next_obs, done;
  void resize(int rows, int obs_dim, int action_dim);
};

struct TrajectoryRecord {
  int64_t start = 0, end = 0;  // global transition indices [start, end) in the owning TaskReplay
  bool success = false;
  int state_dim = 0;
  // (length() + 1) x state_dim, row-major: the chosen dims of every step's obs, then of the final
  // next_obs. Kept in the record, so DTW still works after the ring overwrote the transitions.
  std::vector<float> states;
  int64_t length() const { return end - start; }
  Eigen::MatrixXd stateMatrix() const;  // for dtw()
};

class TaskReplay {
 public:
  TaskReplay() = default;
  // traj_dims: observation indices recorded per trajectory (ObsLayout::indices of the configured
  // names). max_successes bounds the success trajectories kept after their transitions are gone.
  TaskReplay(int obs_dim, int action_dim, int64_t capacity, std::vector<int> traj_dims = {},
             int max_successes = 16);

  // Appends a transition to the current trajectory (opening one if needed); once the ring is full
  // the oldest transition is overwritten. Sizes are obs_dim / action_dim / obs_dim.
  void add(const float* obs, const float* action, float reward, const float* next_obs, bool done);
  void add(const Transition& t);  // checks the vector sizes
  // Closes the current trajectory (terminal or truncated). Throws std::logic_error if none is open.
  void endTrajectory(bool success);
  bool trajectoryOpen() const { return open_.end > open_.start; }
  // Drops every transition and trajectory (PEARL clears the encoder buffer before collecting
  // fresh context for a task); dims and capacity stay.
  void clear();

  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }
  int64_t capacity() const { return capacity_; }
  int64_t size() const { return size_; }
  int64_t totalAdded() const { return total_; }
  const std::vector<int>& trajectoryDims() const { return traj_dims_; }

  // i in [0, size()), 0 = oldest still stored.
  Transition get(int64_t i) const;
  // n uniform draws with replacement into rows [row, row + n) of `out` (already resized, same
  // dims). Throws std::logic_error when empty. Same rng state -> same rows on every platform.
  void sample(int n, std::mt19937_64& rng, TransitionBatch& out, int row = 0) const;

  // Closed trajectories whose transitions are all still in the ring, oldest first.
  const std::deque<TrajectoryRecord>& trajectories() const { return trajectories_; }
  // The newest successful trajectories (up to max_successes), kept even after overwrite.
  const std::deque<TrajectoryRecord>& successes() const { return successes_; }
  bool hasSuccess() const { return !successes_.empty(); }
  int64_t numSuccesses() const { return num_successes_; }        // ever closed with success
  int64_t numTrajectories() const { return num_trajectories_; }  // ever closed
  const TrajectoryRecord& sampleSuccess(std::mt19937_64& rng) const;
  const TrajectoryRecord& sampleTrajectory(std::mt19937_64& rng) const;
  bool inRing(const TrajectoryRecord& t) const { return t.start >= total_ - size_; }
  // All transitions of a trajectory still in the ring, in time order (Algorithm 2's whole-
  // trajectory context). Resizes `out`. Throws std::logic_error if it was overwritten.
  void trajectoryTransitions(const TrajectoryRecord& t, TransitionBatch& out) const;

  // Bytes held, for the memory budget (capacity-sized arrays + trajectory states).
  size_t memoryBytes() const;

  std::string serialize() const;
  static TaskReplay deserialize(const std::string& bytes, const std::string& what);
  bool operator==(const TaskReplay& o) const;

 private:
  void copyRow(int64_t global, TransitionBatch& out, int row) const;
  void evictTrajectories();

  int obs_dim_ = 0, action_dim_ = 0;
  int64_t capacity_ = 0, size_ = 0, total_ = 0;
  std::vector<int> traj_dims_;
  int max_successes_ = 16;
  std::vector<float> obs_, action_, reward_, next_obs_;
  std::vector<uint8_t> done_;
  TrajectoryRecord open_;
  std::deque<TrajectoryRecord> trajectories_, successes_;
  int64_t num_successes_ = 0, num_trajectories_ = 0;
};

class MultiTaskReplay {
 public:
  enum class Buffer { kRl, kEncoder };

  MultiTaskReplay() = default;
  MultiTaskReplay(int num_tasks, int obs_dim, int action_dim, int64_t rl_capacity,
                  int64_t encoder_capacity, std::vector<int> traj_dims = {},
                  int max_successes = 16);

  int numTasks() const { return static_cast<int>(rl_.size()); }
  TaskReplay& rl(int task);
  const TaskReplay& rl(int task) const;
  TaskReplay& encoder(int task);
  const TaskReplay& encoder(int task) const;
  const TaskReplay& buffer(Buffer which, int task) const;

  // Into the RL buffer, and into the encoder buffer too when `to_encoder` (PEARL collects some
  // episodes for the RL buffer only, from the posterior).
  void add(int task, const float* obs, const float* action, float reward, const float* next_obs,
           bool done, bool to_encoder = true);
  // Closes the open trajectory of the task in each buffer that has one.
  void endTrajectory(int task, bool success);

  // n rows per task, task-major: rows [k n, (k+1) n) come from tasks[k] (a [tasks, n, dim] tensor).
  void sample(const std::vector<int>& tasks, int n, Buffer which, std::mt19937_64& rng,
              TransitionBatch& out) const;
  // Algorithm 1 switches the smoothness loss on once every task in the meta-batch has a success.
  bool allHaveSuccess(const std::vector<int>& tasks) const;

  size_t memoryBytes() const;
  std::string serialize() const;
  static MultiTaskReplay deserialize(const std::string& bytes, const std::string& what);
  // Atomic (temporary file + rename); load validates magic, version, size and checksum and
  // throws std::runtime_error naming the file and what is wrong.
  void save(const std::string& path) const;
  static MultiTaskReplay load(const std::string& path);
  bool operator==(const MultiTaskReplay& o) const;

 private:
  void checkTask(int task) const;
  std::vector<TaskReplay> rl_, enc_;
};

}  // namespace mlps_skills
