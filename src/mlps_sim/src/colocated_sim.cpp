#include "mlps_sim/colocated_sim.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace mlps_sim {

namespace {
std::mutex registry_mutex;
std::map<std::string, std::weak_ptr<ColocatedSim>>& registry() {
  static std::map<std::string, std::weak_ptr<ColocatedSim>> r;
  return r;
}
}  // namespace

std::shared_ptr<ColocatedSim> findColocatedSim(const std::string& sim_namespace) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  auto it = registry().find(sim_namespace);
  return it == registry().end() ? nullptr : it->second.lock();
}

std::shared_ptr<void> enrollColocatedSim(const std::string& sim_namespace,
                                         const std::weak_ptr<ColocatedSim>& sim) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  auto& slot = registry()[sim_namespace];
  if (slot.lock())
    throw std::runtime_error("another sim_node in this process is enrolled as " + sim_namespace);
  slot = sim;
  return std::shared_ptr<void>(nullptr, [sim_namespace, sim](void*) {
    std::lock_guard<std::mutex> lock(registry_mutex);
    auto it = registry().find(sim_namespace);
    // Only its own entry (same control block, which `sim` keeps from being reused): a newer sim
    // may hold the name by now.
    if (it != registry().end() && !it->second.owner_before(sim) && !sim.owner_before(it->second))
      registry().erase(it);
  });
}

}  // namespace mlps_sim
