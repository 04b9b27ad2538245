// The callback queue of a sim_node nodelet (mlps_sim/SimNodelet), which a peer in the same
// process can run itself: a lockstep step without any thread hand-over.
//
// Why: with sim_node and skill_server as nodelets in one manager, roscpp passes each command
// and observation by pointer, but still as a callback on the receiver's queue, i.e. a thread
// wake-up per message. On a loaded 2-core machine a wake-up costs 5-60 us against the ~15 us
// of a whole in-process step (policy + physics), so two per step keep a skill call several
// times slower than the same steps in-process. Here the thread that publishes a command runs
// sim_node's pending callbacks right after the publish (publishAndRun): the step, and the
// observation it publishes back, happen on the caller's thread. Everything still goes through
// roscpp (topics, remapping, other subscribers); only the thread that runs sim_node's callbacks
// changes, and sim_node's callbacks still run one at a time. Callbacks from anyone else (service
// calls, timers, commands from other threads or processes) wake sim_node's own thread as usual.
#pragma once

#include <ros/callback_queue.h>
#include <ros/callback_queue_interface.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace mlps_sim {

class InProcessSim : public ros::CallbackQueueInterface {
 public:
  // The sim_node (if any) in this process whose command topic is `resolved_command_topic`
  // (a publisher's getTopic()); null if there is none.
  static std::shared_ptr<InProcessSim> find(const std::string& resolved_command_topic);
  // Registered until the returned handle goes; one sim per command topic (throws otherwise).
  static std::shared_ptr<void> enroll(const std::shared_ptr<InProcessSim>& sim,
                                      const std::string& resolved_command_topic);

  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override;
  void removeByID(uint64_t owner_id) override;

  // Calls `publish` (e.g. a command publish); the callbacks it adds to this queue do not wake
  // sim_node's thread: they run right after, on the calling thread, with any others pending.
  void publishAndRun(const std::function<void()>& publish);
  // sim_node's thread: waits up to `timeout` for a callback from elsewhere, runs the pending ones.
  void waitAndRun(double timeout);
  // Runs `fn` while no sim_node callback runs (to destroy the node).
  void exclusive(const std::function<void()>& fn);

 private:
  void runPending();

  ros::CallbackQueue queue_;
  std::mutex run_mutex_;  // one thread at a time runs sim_node's callbacks
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool woken_ = false;
};

}  // namespace mlps_sim
