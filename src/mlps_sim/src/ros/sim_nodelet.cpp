// sim_node as a nodelet (mlps_sim/SimNodelet): the same SimNode, the same parameters, topics and
// services, loaded into a nodelet manager next to its peers (launch/skills_inprocess.launch) so
// that roscpp hands messages between them as shared pointers, without serialization or sockets.
//
// Why a callback queue and thread of its own instead of the nodelet's queues: the manager
// services those through a dispatcher thread that hands each queue to a worker thread, i.e. two
// thread wake-ups per message. Here a command wakes this thread directly (one wake-up per
// lockstep step), and all of SimNode's callbacks run on it, one at a time, as under ros::spin().
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>

#include <atomic>
#include <memory>
#include <thread>

#include "sim_node.h"

namespace mlps_sim {

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    node_.reset();  // unsubscribes before queue_ goes
  }

 private:
  void onInit() override {
    ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    nh.setCallbackQueue(&queue_);
    pnh.setCallbackQueue(&queue_);
    try {
      node_ = std::make_unique<SimNode>(nh, pnh, SimNode::loadConfig(pnh));
    } catch (const std::exception& e) {
      NODELET_FATAL("sim_node: %s", e.what());
      throw;  // the manager refuses the load; `nodelet load` exits non-zero
    }
    thread_ = std::thread([this] {
      // The timeout only bounds how long an unload waits for this thread.
      while (!stop_ && ros::ok()) queue_.callAvailable(ros::WallDuration(0.1));
    });
  }

  ros::CallbackQueue queue_;  // declared first: outlives the node's subscriptions and timers
  std::unique_ptr<SimNode> node_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace mlps_sim

PLUGINLIB_EXPORT_CLASS(mlps_sim::SimNodelet, nodelet::Nodelet)
