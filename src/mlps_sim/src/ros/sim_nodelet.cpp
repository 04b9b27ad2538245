// sim_node as a nodelet (mlps_sim/SimNodelet): the same SimNode, the same parameters, topics and
// services, loaded into a nodelet manager next to its peers (src/mlps_bringup/launch/
// skills_inprocess.launch, and solve.launch by default).
//
// A peer in the same manager steps it by a function call (mlps_sim/colocated_sim.h): the nodelet
// enrolls a ColocatedSim under its namespace, which runs SimNode's peer methods under the lock
// that all of SimNode's callbacks run under. Unloading the nodelet detaches it first (under that
// lock, so a step in progress finishes), and a peer that still holds it gets Step::Gone.
//
// Threads: not the nodelet's queues, which the manager services through a dispatcher thread that
// hands each queue to a worker (two thread wake-ups per message), but a queue and thread of its
// own (InProcessSim): a message from elsewhere wakes this thread directly, and a peer in this
// process that publishes a command runs the step it causes itself. Either way SimNode's
// callbacks run one at a time, as under ros::spin().
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <memory>
#include <thread>

#include "mlps_sim/colocated_sim.h"
#include "mlps_sim/ros/inprocess_sim.h"
#include "sim_node.h"

namespace mlps_sim {

namespace {
// The co-located handle: a SimNode (null once detached) and the queue whose lock it runs under.
class Link : public ColocatedSim {
 public:
  Link(std::shared_ptr<InProcessSim> queue, SimNode* node)
      : queue_(std::move(queue)), node_(node) {}
  void detach() {
    queue_->exclusive([this] { node_ = nullptr; });
  }
  bool lockstep() override {
    bool l = false;
    queue_->exclusive([&] { l = node_ && node_->peerLockstep(); });
    return l;
  }
  bool state(ColocatedState* out, ObsLayout* layout, std::string* frame_id) override {
    bool ok = false;
    queue_->exclusive([&] {
      if ((ok = node_ != nullptr)) node_->peerState(out, layout, frame_id);
    });
    return ok;
  }
  Step step(const std::vector<double>& action, ColocatedState* out, std::string* why) override {
    Step s = Step::Gone;
    queue_->exclusive([&] {
      if (node_) s = node_->peerStep(action, out, why);
    });
    return s;
  }
  void publish() override {
    queue_->exclusive([this] {
      if (node_) node_->peerPublish();
    });
  }

 private:
  std::shared_ptr<InProcessSim> queue_;
  SimNode* node_;
};
}  // namespace

class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override {
    enrolled_.reset();  // no new peer finds it
    colocated_.reset();
    if (link_) link_->detach();  // a peer that holds it gets Gone from now on
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    queue_->exclusive([this] { node_.reset(); });  // unsubscribes: nothing of it runs any more
  }

 private:
  void onInit() override {
    ros::NodeHandle nh = getNodeHandle(), pnh = getPrivateNodeHandle();
    nh.setCallbackQueue(queue_.get());
    pnh.setCallbackQueue(queue_.get());
    try {
      node_ = std::make_unique<SimNode>(nh, pnh, SimNode::loadConfig(pnh));
      enrolled_ = InProcessSim::enroll(queue_, pnh.resolveName("command"));
      link_ = std::make_shared<Link>(queue_, node_.get());
      colocated_ = enrollColocatedSim(pnh.getNamespace(), link_);
    } catch (const std::exception& e) {
      NODELET_FATAL("sim_node: %s", e.what());
      throw;  // the manager refuses the load; `nodelet load` exits non-zero
    }
    thread_ = std::thread([this] {
      // The timeout only bounds how long an unload waits for this thread.
      while (!stop_ && ros::ok()) queue_->waitAndRun(0.1);
    });
  }

  // Shared: a peer that found it may still hold it when this nodelet goes.
  std::shared_ptr<InProcessSim> queue_ = std::make_shared<InProcessSim>();
  std::unique_ptr<SimNode> node_;
  std::shared_ptr<Link> link_;
  std::shared_ptr<void> enrolled_, colocated_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace mlps_sim

PLUGINLIB_EXPORT_CLASS(mlps_sim::SimNodelet, nodelet::Nodelet)
