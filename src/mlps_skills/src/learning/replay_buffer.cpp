#include "mlps_skills/learning/replay_buffer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "artifacts/binary_io.h"

namespace mlps_skills {
namespace {

// Lemire's multiply-shift: unbiased enough for n << 2^64 and, unlike
// std::uniform_int_distribution, the same on every standard library.
inline int64_t uniformIndex(std::mt19937_64& rng, int64_t n) {
  return static_cast<int64_t>((static_cast<unsigned __int128>(rng()) * static_cast<uint64_t>(n)) >>
                              64);
}

void putRecord(binio::Writer& w, const TrajectoryRecord& r) {
  w.put<int64_t>(r.start);
  w.put<int64_t>(r.end);
  w.put<uint8_t>(r.success ? 1 : 0);
  w.put<int32_t>(r.state_dim);
  w.put<uint64_t>(r.states.size());
  w.putArray(r.states.data(), r.states.size());
}

TrajectoryRecord getRecord(binio::Reader& r, bool open) {
  TrajectoryRecord t;
  t.start = r.get<int64_t>("trajectory start");
  t.end = r.get<int64_t>("trajectory end");
  t.success = r.get<uint8_t>("trajectory success") != 0;
  t.state_dim = r.get<int32_t>("trajectory state dim");
  const auto n = r.get<uint64_t>("trajectory state count");
  const int64_t expect = (t.end - t.start + (open ? 0 : 1)) * t.state_dim;
  if (t.end < t.start || t.state_dim < 0 || static_cast<int64_t>(n) != expect)
    throw std::runtime_error(r.what() + ": inconsistent trajectory record [" +
                             std::to_string(t.start) + ", " + std::to_string(t.end) + ") with " +
                             std::to_string(n) + " state values");
  t.states.resize(n);
  r.getArray(t.states.data(), n, "trajectory states");
  return t;
}

}  // namespace

void TransitionBatch::resize(int n, int od, int ad) {
  rows = n;
  obs_dim = od;
  action_dim = ad;
  obs.resize(static_cast<size_t>(n) * od);
  next_obs.resize(static_cast<size_t>(n) * od);
  action.resize(static_cast<size_t>(n) * ad);
  reward.resize(static_cast<size_t>(n));
  done.resize(static_cast<size_t>(n));
}

Eigen::MatrixXd TrajectoryRecord::stateMatrix() const {
  const long rows = state_dim > 0 ? static_cast<long>(states.size()) / state_dim : length() + 1;
  Eigen::MatrixXd m(rows, state_dim);
  for (long t = 0; t < rows; ++t)
    for (int d = 0; d < state_dim; ++d) m(t, d) = states[static_cast<size_t>(t * state_dim + d)];
  return m;
}

TaskReplay::TaskReplay(int obs_dim, int action_dim, int64_t capacity, std::vector<int> traj_dims,
                       int max_successes)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      capacity_(capacity),
      traj_dims_(std::move(traj_dims)),
      max_successes_(max_successes) {
  if (obs_dim < 1 || action_dim < 1 || capacity < 1 || max_successes < 1)
    throw std::invalid_argument("TaskReplay: obs_dim " + std::to_string(obs_dim) + ", action_dim " +
                                std::to_string(action_dim) + ", capacity " +
                                std::to_string(capacity) + ", max_successes " +
                                std::to_string(max_successes) + ": all must be >= 1");
  for (int d : traj_dims_)
    if (d < 0 || d >= obs_dim)
      throw std::invalid_argument("TaskReplay: trajectory dim " + std::to_string(d) +
                                  " outside the observation [0, " + std::to_string(obs_dim) + ")");
  obs_.resize(static_cast<size_t>(capacity * obs_dim));
  next_obs_.resize(static_cast<size_t>(capacity * obs_dim));
  action_.resize(static_cast<size_t>(capacity * action_dim));
  reward_.resize(static_cast<size_t>(capacity));
  done_.resize(static_cast<size_t>(capacity));
  open_.state_dim = static_cast<int>(traj_dims_.size());
}

void TaskReplay::add(const float* obs, const float* action, float reward, const float* next_obs,
                     bool done) {
  if (capacity_ == 0) throw std::logic_error("TaskReplay::add on a default-constructed buffer");
  const size_t slot = static_cast<size_t>(total_ % capacity_);
  std::memcpy(&obs_[slot * obs_dim_], obs, sizeof(float) * obs_dim_);
  std::memcpy(&next_obs_[slot * obs_dim_], next_obs, sizeof(float) * obs_dim_);
  std::memcpy(&action_[slot * action_dim_], action, sizeof(float) * action_dim_);
  reward_[slot] = reward;
  done_[slot] = done ? 1 : 0;
  if (!trajectoryOpen()) {
    open_.start = open_.end = total_;
    open_.states.clear();
  }
  for (int d : traj_dims_) open_.states.push_back(obs[d]);
  ++total_;
  open_.end = total_;
  size_ = std::min(size_ + 1, capacity_);
  evictTrajectories();
}

void TaskReplay::add(const Transition& t) {
  if (static_cast<int>(t.obs.size()) != obs_dim_ ||
      static_cast<int>(t.next_obs.size()) != obs_dim_ ||
      static_cast<int>(t.action.size()) != action_dim_)
    throw std::invalid_argument(
        "TaskReplay::add: transition sizes obs " + std::to_string(t.obs.size()) + ", action " +
        std::to_string(t.action.size()) + ", next_obs " + std::to_string(t.next_obs.size()) +
        " do not match " + std::to_string(obs_dim_) + "/" + std::to_string(action_dim_));
  add(t.obs.data(), t.action.data(), t.reward, t.next_obs.data(), t.done);
}

void TaskReplay::endTrajectory(bool success) {
  if (!trajectoryOpen()) throw std::logic_error("TaskReplay::endTrajectory: no trajectory is open");
  // The newest transition is always still in the ring: its next_obs is the final state.
  const size_t last = static_cast<size_t>((open_.end - 1) % capacity_);
  for (int d : traj_dims_) open_.states.push_back(next_obs_[last * obs_dim_ + d]);
  open_.success = success;
  ++num_trajectories_;
  if (success) {
    ++num_successes_;
    successes_.push_back(open_);
    while (static_cast<int>(successes_.size()) > max_successes_) successes_.pop_front();
  }
  if (inRing(open_)) trajectories_.push_back(std::move(open_));
  open_ = TrajectoryRecord();
  open_.start = open_.end = total_;
  open_.state_dim = static_cast<int>(traj_dims_.size());
}

void TaskReplay::evictTrajectories() {
  while (!trajectories_.empty() && !inRing(trajectories_.front())) trajectories_.pop_front();
}

void TaskReplay::clear() {
  size_ = 0;
  trajectories_.clear();
  successes_.clear();
  open_ = TrajectoryRecord();
  open_.start = open_.end = total_;
  open_.state_dim = static_cast<int>(traj_dims_.size());
}

void TaskReplay::copyRow(int64_t global, TransitionBatch& out, int row) const {
  const size_t slot = static_cast<size_t>(global % capacity_);
  const size_t r = static_cast<size_t>(row);
  std::memcpy(&out.obs[r * obs_dim_], &obs_[slot * obs_dim_], sizeof(float) * obs_dim_);
  std::memcpy(&out.next_obs[r * obs_dim_], &next_obs_[slot * obs_dim_], sizeof(float) * obs_dim_);
  std::memcpy(&out.action[r * action_dim_], &action_[slot * action_dim_],
              sizeof(float) * action_dim_);
  out.reward[r] = reward_[slot];
  out.done[r] = done_[slot] ? 1.0f : 0.0f;
}

Transition TaskReplay::get(int64_t i) const {
  if (i < 0 || i >= size_)
    throw std::out_of_range("TaskReplay::get(" + std::to_string(i) + ") with size " +
                            std::to_string(size_));
  TransitionBatch b;
  b.resize(1, obs_dim_, action_dim_);
  copyRow(total_ - size_ + i, b, 0);
  return Transition{b.obs, b.action, b.reward[0], b.next_obs, b.done[0] != 0.0f};
}

void TaskReplay::sample(int n, std::mt19937_64& rng, TransitionBatch& out, int row) const {
  if (size_ == 0) throw std::logic_error("TaskReplay::sample from an empty buffer");
  if (out.obs_dim != obs_dim_ || out.action_dim != action_dim_ || row < 0 || row + n > out.rows)
    throw std::invalid_argument("TaskReplay::sample: batch of " + std::to_string(out.rows) +
                                " rows (obs " + std::to_string(out.obs_dim) + ", action " +
                                std::to_string(out.action_dim) + ") cannot take rows [" +
                                std::to_string(row) + ", " + std::to_string(row + n) + ")");
  const int64_t oldest = total_ - size_;
  for (int k = 0; k < n; ++k) copyRow(oldest + uniformIndex(rng, size_), out, row + k);
}

const TrajectoryRecord& TaskReplay::sampleSuccess(std::mt19937_64& rng) const {
  if (successes_.empty()) throw std::logic_error("TaskReplay::sampleSuccess: no success yet");
  return successes_[static_cast<size_t>(
      uniformIndex(rng, static_cast<int64_t>(successes_.size())))];
}

const TrajectoryRecord& TaskReplay::sampleTrajectory(std::mt19937_64& rng) const {
  if (trajectories_.empty()) throw std::logic_error("TaskReplay::sampleTrajectory: none stored");
  return trajectories_[static_cast<size_t>(
      uniformIndex(rng, static_cast<int64_t>(trajectories_.size())))];
}

void TaskReplay::trajectoryTransitions(const TrajectoryRecord& t, TransitionBatch& out) const {
  if (!inRing(t) || t.end > total_)
    throw std::logic_error("TaskReplay::trajectoryTransitions: trajectory [" +
                           std::to_string(t.start) + ", " + std::to_string(t.end) +
                           ") is no longer stored");
  out.resize(static_cast<int>(t.length()), obs_dim_, action_dim_);
  for (int64_t g = t.start; g < t.end; ++g) copyRow(g, out, static_cast<int>(g - t.start));
}

size_t TaskReplay::memoryBytes() const {
  size_t b = sizeof(float) * (obs_.size() + next_obs_.size() + action_.size() + reward_.size()) +
             done_.size();
  auto states = [](const std::deque<TrajectoryRecord>& d) {
    size_t s = 0;
    for (const auto& r : d) s += sizeof(TrajectoryRecord) + sizeof(float) * r.states.size();
    return s;
  };
  return b + states(trajectories_) + states(successes_) + sizeof(float) * open_.states.size();
}

std::string TaskReplay::serialize() const {
  binio::Writer w;
  w.put<int32_t>(obs_dim_);
  w.put<int32_t>(action_dim_);
  w.put<int64_t>(capacity_);
  w.put<int64_t>(size_);
  w.put<int64_t>(total_);
  w.put<int32_t>(max_successes_);
  w.put<uint32_t>(static_cast<uint32_t>(traj_dims_.size()));
  w.putArray(traj_dims_.data(), traj_dims_.size());
  // Stored transitions oldest first; load puts global index g back at slot g % capacity, so the
  // ring layout (and therefore sampling) is identical after a reload.
  for (int64_t g = total_ - size_; g < total_; ++g) {
    const size_t s = static_cast<size_t>(g % capacity_);
    w.putArray(&obs_[s * obs_dim_], obs_dim_);
    w.putArray(&next_obs_[s * obs_dim_], obs_dim_);
    w.putArray(&action_[s * action_dim_], action_dim_);
    w.put<float>(reward_[s]);
    w.put<uint8_t>(done_[s]);
  }
  putRecord(w, open_);
  for (const auto* d : {&trajectories_, &successes_}) {
    w.put<uint64_t>(d->size());
    for (const auto& r : *d) putRecord(w, r);
  }
  w.put<int64_t>(num_successes_);
  w.put<int64_t>(num_trajectories_);
  return std::move(w.bytes());
}

TaskReplay TaskReplay::deserialize(const std::string& bytes, const std::string& what) {
  binio::Reader r(bytes.data(), bytes.size(), what);
  const auto od = r.get<int32_t>("obs_dim");
  const auto ad = r.get<int32_t>("action_dim");
  const auto cap = r.get<int64_t>("capacity");
  const auto size = r.get<int64_t>("size");
  const auto total = r.get<int64_t>("total");
  const auto max_succ = r.get<int32_t>("max_successes");
  const auto nd = r.get<uint32_t>("trajectory dim count");
  if (nd > 1u << 16)
    throw std::runtime_error(what + ": " + std::to_string(nd) + " trajectory dims");
  std::vector<int> dims(nd);
  r.getArray(dims.data(), nd, "trajectory dims");
  if (size < 0 || size > cap || size > total)
    throw std::runtime_error(what + ": size " + std::to_string(size) +
                             " inconsistent with capacity " + std::to_string(cap) + " and total " +
                             std::to_string(total));
  const size_t per = sizeof(float) * (2 * static_cast<size_t>(od) + ad + 1) + 1;
  if (od < 1 || ad < 1 || cap < 1 || static_cast<uint64_t>(size) > r.remaining() / per)
    throw std::runtime_error(what + ": truncated or invalid replay header (obs " +
                             std::to_string(od) + ", action " + std::to_string(ad) + ", size " +
                             std::to_string(size) + ")");
  TaskReplay t;
  try {
    t = TaskReplay(od, ad, cap, dims, max_succ);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
  t.size_ = size;
  t.total_ = total;
  for (int64_t g = total - size; g < total; ++g) {
    const size_t s = static_cast<size_t>(g % cap);
    r.getArray(&t.obs_[s * od], od, "obs");
    r.getArray(&t.next_obs_[s * od], od, "next_obs");
    r.getArray(&t.action_[s * ad], ad, "action");
    t.reward_[s] = r.get<float>("reward");
    t.done_[s] = r.get<uint8_t>("done");
  }
  t.open_ = getRecord(r, true);
  for (auto* d : {&t.trajectories_, &t.successes_}) {
    const auto n = r.get<uint64_t>("trajectory count");
    if (n > r.remaining()) throw std::runtime_error(what + ": truncated trajectory list");
    for (uint64_t i = 0; i < n; ++i) d->push_back(getRecord(r, false));
  }
  t.num_successes_ = r.get<int64_t>("success count");
  t.num_trajectories_ = r.get<int64_t>("trajectory count");
  if (r.remaining() != 0)
    throw std::runtime_error(what + ": " + std::to_string(r.remaining()) + " unexplained bytes");
  return t;
}

bool TaskReplay::operator==(const TaskReplay& o) const { return serialize() == o.serialize(); }

}  // namespace mlps_skills
