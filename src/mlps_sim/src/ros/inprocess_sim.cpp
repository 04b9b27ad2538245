#include "mlps_sim/ros/inprocess_sim.h"

#include <map>
#include <stdexcept>

namespace mlps_sim {

namespace {
std::mutex registry_mutex;
std::map<std::string, std::weak_ptr<InProcessSim>>& registry() {
  static std::map<std::string, std::weak_ptr<InProcessSim>> r;
  return r;
}
// Set while this thread is inside publishAndRun's publish: it runs what it adds itself.
thread_local bool adding_to_run = false;
}  // namespace

std::shared_ptr<InProcessSim> InProcessSim::find(const std::string& resolved_command_topic) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  auto it = registry().find(resolved_command_topic);
  return it == registry().end() ? nullptr : it->second.lock();
}

std::shared_ptr<void> InProcessSim::enroll(const std::shared_ptr<InProcessSim>& sim,
                                           const std::string& resolved_command_topic) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  auto& slot = registry()[resolved_command_topic];
  if (slot.lock())
    throw std::runtime_error("another sim_node in this process already subscribes to " +
                             resolved_command_topic);
  slot = sim;
  const std::string topic = resolved_command_topic;
  return std::shared_ptr<void>(nullptr, [topic](void*) {
    std::lock_guard<std::mutex> lock(registry_mutex);
    registry().erase(topic);
  });
}

void InProcessSim::addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) {
  queue_.addCallback(callback, owner_id);
  if (adding_to_run) return;
  {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    woken_ = true;
  }
  wake_.notify_one();
}

void InProcessSim::removeByID(uint64_t owner_id) { queue_.removeByID(owner_id); }

void InProcessSim::runPending() {
  std::lock_guard<std::mutex> lock(run_mutex_);
  queue_.callAvailable();  // no wait: returns once the queue is empty
}

void InProcessSim::publishAndRun(const std::function<void()>& publish) {
  adding_to_run = true;
  try {
    publish();
  } catch (...) {
    adding_to_run = false;
    throw;
  }
  adding_to_run = false;
  runPending();
}

void InProcessSim::waitAndRun(double timeout) {
  {
    std::unique_lock<std::mutex> lock(wake_mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(timeout), [this] { return woken_; });
    woken_ = false;
  }
  runPending();
}

void InProcessSim::exclusive(const std::function<void()>& fn) {
  std::lock_guard<std::mutex> lock(run_mutex_);
  fn();
}

}  // namespace mlps_sim
