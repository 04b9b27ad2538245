// A simulator that a peer in the same process steps by a function call instead of a topic
// round trip per step: sim_node as a nodelet (mlps_sim/SimNodelet) enrolls itself here under its
// namespace, and a skill_server nodelet in the same nodelet manager finds it and steps it
// directly. The sim node still publishes its topics (the observation and tf with /clock, i.e.
// every tick or every ~clock_period, at every episode end and when the peer's call ends), so
// the rest of the graph sees the same nodes, names and topics. ROS-free: the interface is plain
// data, the registry a map of weak handles; the sim node implements it (src/ros/sim_nodelet.cpp)
// and the peer only ever holds a weak handle, so an unloaded sim expires under it (a call then
// ends ABORTED) and a reloaded one is found again by the next call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_sim/observation.h"

namespace mlps_sim {

// What one Observation message of the sim carries, without the layout (ColocatedSim::layout).
struct ColocatedState {
  std::uint64_t episode = 0;
  std::uint32_t step = 0;
  std::vector<double> obs;
  StepResult result;          // of the step that led here
  bool after_reset = true;    // no step yet in this episode: `result` is empty
  std::int64_t stamp_ns = 0;  // sim time of the state (the message's header.stamp)
};

class ColocatedSim {
 public:
  enum class Step {
    Stepped,  // one step taken, as one command on the sim's command topic would take it
    Refused,  // the sim ignores the command (paused, episode ended, bad action): `why` says
    Gone,     // the sim node was unloaded: nothing more will ever step
  };
  virtual ~ColocatedSim() = default;
  // Whether the sim steps once per command (lockstep); a realtime sim steps on its own timer and
  // a peer drives it through its topics.
  virtual bool lockstep() = 0;
  // The current state, its layout and frame; false if the sim is gone.
  virtual bool state(ColocatedState* out, ObsLayout* layout, std::string* frame_id) = 0;
  // One step with `action`, validated like a command; fills `out` with the resulting state.
  // Runs while none of the sim node's own callbacks (services, timers, commands) runs.
  virtual Step step(const std::vector<double>& action, ColocatedState* out, std::string* why) = 0;
  // Publishes the current state on the sim's topics if the last steps were not (a call ends).
  virtual void publish() = 0;
};

// The sim enrolled under `sim_namespace` (its resolved private namespace, e.g. "/sim"); null if
// none in this process. The registry holds weak handles only.
std::shared_ptr<ColocatedSim> findColocatedSim(const std::string& sim_namespace);
// Registers `sim` until the returned handle goes; throws std::runtime_error if another live sim
// holds `sim_namespace`.
std::shared_ptr<void> enrollColocatedSim(const std::string& sim_namespace,
                                         const std::weak_ptr<ColocatedSim>& sim);

}  // namespace mlps_sim
