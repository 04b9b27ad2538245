// ros.lockstep_steps_per_s: command -> observation round trips per second through a running
// sim_node in lockstep mode (loopback, TCP_NODELAY), against the same env stepped in-process in
// the same run. Needs a graph: bench/ros_lockstep.sh starts a roscore and sim_node and runs this
// (built as devel/lib/mlps_sim/ros_lockstep_client so that run_all.sh does not run it alone).
//   ros_lockstep_client [sim namespace (/sim_bench)] [steps (20000)] [config yaml]
#include <mlps_msgs/Command.h>
#include <mlps_msgs/Observation.h>
#include <mlps_msgs/ResetEnv.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "mlps_sim/sim_config.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Client {
  ros::Publisher cmd;
  ros::Subscriber obs;
  std::uint32_t last_step = 0;
  std::uint64_t episode = 0;
  bool done = false;
  void onObs(const mlps_msgs::Observation::ConstPtr& m) {
    last_step = m->step;
    episode = m->episode;
    done = m->done;
  }
  // One command and the wait for its observation; false on a 5 s timeout.
  bool roundTrip(double a) {
    const std::uint32_t want = last_step + 1;
    const std::uint64_t ep = episode;
    mlps_msgs::Command c;
    c.data = {a, -a};
    cmd.publish(c);
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    while (!(episode == ep && last_step >= want)) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
      if (Clock::now() > deadline || !ros::ok()) return false;
    }
    return true;
  }
};

double inProcessStepsPerSecond(const std::string& config, int steps) {
  auto cfg = mlps_sim::loadSimConfigFile(config);
  cfg.family_config["horizon"] = 1000000;
  auto env = mlps_sim::makeSimEnv(cfg);
  env->reset(mlps_sim::initialTaskParams(cfg, env->family()), cfg.seed);
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    const double a = (i % 2 ? 0.1 : -0.1);
    env->step({a, -a});
  }
  return steps / std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ros_lockstep_client", ros::init_options::AnonymousName);
  const std::string sim = argc > 1 ? argv[1] : "/sim_bench";
  const int steps = argc > 2 ? std::stoi(argv[2]) : 20000;
  const std::string config = argc > 3 ? argv[3] : "";
  ros::NodeHandle nh;
  Client c;
  c.cmd = nh.advertise<mlps_msgs::Command>(sim + "/command", 10);
  c.obs = nh.subscribe(sim + "/observation", 10, &Client::onObs, &c,
                       ros::TransportHints().tcpNoDelay());
  auto reset = nh.serviceClient<mlps_msgs::ResetEnv>(sim + "/reset");
  const auto wait_until = Clock::now() + std::chrono::seconds(30);
  while (ros::ok() && (c.cmd.getNumSubscribers() == 0 || c.obs.getNumPublishers() == 0)) {
    if (Clock::now() > wait_until) {
      std::fprintf(stderr, "ros_lockstep_client: no sim_node at %s\n", sim.c_str());
      return 1;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  mlps_msgs::ResetEnv srv;
  if (!reset.waitForExistence(ros::Duration(30)) || !reset.call(srv) || !srv.response.success) {
    std::fprintf(stderr, "ros_lockstep_client: reset failed\n");
    return 1;
  }
  c.episode = srv.response.observation.episode;
  c.last_step = 0;
  for (int i = 0; i < 500; ++i) {  // warm-up: connections, caches
    if (!c.roundTrip(0.1)) return 1;
  }
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    if (!c.roundTrip(i % 2 ? 0.1 : -0.1) || c.done) {
      std::fprintf(stderr, "ros_lockstep_client: lost a round trip at %d (done %d)\n", i, c.done);
      return 1;
    }
  }
  const double ros_rate = steps / std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("BENCH ros.lockstep_steps_per_s %.0f steps/s\n", ros_rate);
  std::printf("BENCH ros.lockstep_round_trip_us %.1f us\n", 1e6 / ros_rate);
  if (!config.empty()) {
    const double local = inProcessStepsPerSecond(config, steps);
    std::printf("BENCH ros.lockstep_inprocess_steps_per_s %.0f steps/s\n", local);
    std::printf("BENCH ros.lockstep_overhead_us %.1f us\n", 1e6 / ros_rate - 1e6 / local);
  }
  return 0;
}
