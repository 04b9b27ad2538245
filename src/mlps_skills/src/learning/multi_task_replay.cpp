#include <stdexcept>

#include "artifacts/binary_io.h"
#include "mlps_skills/learning/replay_buffer.h"

namespace mlps_skills {
namespace {
constexpr char kMagic[9] = "MLPSRPL";
constexpr uint32_t kVersion = 1;
}  // namespace

MultiTaskReplay::MultiTaskReplay(int num_tasks, int obs_dim, int action_dim, int64_t rl_capacity,
                                 int64_t encoder_capacity, std::vector<int> traj_dims,
                                 int max_successes) {
  if (num_tasks < 1)
    throw std::invalid_argument("MultiTaskReplay: num_tasks " + std::to_string(num_tasks) +
                                " must be >= 1");
  for (int k = 0; k < num_tasks; ++k) {
    rl_.emplace_back(obs_dim, action_dim, rl_capacity, traj_dims, max_successes);
    enc_.emplace_back(obs_dim, action_dim, encoder_capacity, traj_dims, max_successes);
  }
}

void MultiTaskReplay::checkTask(int task) const {
  if (task < 0 || task >= numTasks())
    throw std::out_of_range("MultiTaskReplay: task " + std::to_string(task) + " not in [0, " +
                            std::to_string(numTasks()) + ")");
}

TaskReplay& MultiTaskReplay::rl(int task) {
  checkTask(task);
  return rl_[task];
}
const TaskReplay& MultiTaskReplay::rl(int task) const {
  checkTask(task);
  return rl_[task];
}
TaskReplay& MultiTaskReplay::encoder(int task) {
  checkTask(task);
  return enc_[task];
}
const TaskReplay& MultiTaskReplay::encoder(int task) const {
  checkTask(task);
  return enc_[task];
}
const TaskReplay& MultiTaskReplay::buffer(Buffer which, int task) const {
  return which == Buffer::kRl ? rl(task) : encoder(task);
}

void MultiTaskReplay::add(int task, const float* obs, const float* action, float reward,
                          const float* next_obs, bool done, bool to_encoder) {
  rl(task).add(obs, action, reward, next_obs, done);
  if (to_encoder) enc_[task].add(obs, action, reward, next_obs, done);
}

void MultiTaskReplay::endTrajectory(int task, bool success) {
  if (rl(task).trajectoryOpen()) rl_[task].endTrajectory(success);
  if (enc_[task].trajectoryOpen()) enc_[task].endTrajectory(success);
}

void MultiTaskReplay::sample(const std::vector<int>& tasks, int n, Buffer which,
                             std::mt19937_64& rng, TransitionBatch& out) const {
  if (tasks.empty()) throw std::invalid_argument("MultiTaskReplay::sample: no tasks");
  const auto& first = buffer(which, tasks[0]);
  out.resize(static_cast<int>(tasks.size()) * n, first.obsDim(), first.actionDim());
  for (size_t k = 0; k < tasks.size(); ++k)
    buffer(which, tasks[k]).sample(n, rng, out, static_cast<int>(k) * n);
}

bool MultiTaskReplay::allHaveSuccess(const std::vector<int>& tasks) const {
  for (int t : tasks)
    if (!rl(t).hasSuccess()) return false;
  return true;
}

size_t MultiTaskReplay::memoryBytes() const {
  size_t b = 0;
  for (size_t k = 0; k < rl_.size(); ++k) b += rl_[k].memoryBytes() + enc_[k].memoryBytes();
  return b;
}

std::string MultiTaskReplay::serialize() const {
  binio::Writer w;
  w.put<uint32_t>(static_cast<uint32_t>(rl_.size()));
  for (size_t k = 0; k < rl_.size(); ++k) {
    for (const auto* b : {&rl_[k], &enc_[k]}) {
      const std::string s = b->serialize();
      w.put<uint64_t>(s.size());
      w.bytes() += s;
    }
  }
  return binio::seal(kMagic, kVersion, w.bytes());
}

MultiTaskReplay MultiTaskReplay::deserialize(const std::string& bytes, const std::string& what) {
  const std::string payload = binio::unseal(bytes, kMagic, kVersion, what);
  binio::Reader r(payload.data(), payload.size(), what);
  const auto n = r.get<uint32_t>("task count");
  MultiTaskReplay m;
  for (uint32_t k = 0; k < n; ++k) {
    for (auto* list : {&m.rl_, &m.enc_}) {
      const auto len = r.get<uint64_t>("buffer length");
      const std::string blob = r.getBytes(len, "buffer");
      list->push_back(TaskReplay::deserialize(
          blob, what + " task " + std::to_string(k) + (list == &m.rl_ ? " rl" : " encoder")));
    }
  }
  if (r.remaining() != 0)
    throw std::runtime_error(what + ": " + std::to_string(r.remaining()) + " unexplained bytes");
  return m;
}

void MultiTaskReplay::save(const std::string& path) const {
  binio::atomicWriteFile(path, serialize());
}

MultiTaskReplay MultiTaskReplay::load(const std::string& path) {
  return deserialize(binio::readFile(path), "replay file '" + path + "'");
}

bool MultiTaskReplay::operator==(const MultiTaskReplay& o) const {
  if (rl_.size() != o.rl_.size()) return false;
  for (size_t k = 0; k < rl_.size(); ++k)
    if (!(rl_[k] == o.rl_[k]) || !(enc_[k] == o.enc_[k])) return false;
  return true;
}

}  // namespace mlps_skills
