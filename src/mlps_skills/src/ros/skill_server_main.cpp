// skill_server: see src/mlps_skills/README.md for its actions, services and parameters.
//
// Shutdown: SIGINT (what roslaunch sends), SIGTERM and the master's shutdown request (rosnode
// kill, a node of the same name) only set a flag; the main thread then ends every goal and
// publishes its result (SkillServer::shutdown) while ROS is still up, and only then calls
// ros::shutdown(). roscpp's own handler would shut ROS down first, and a client would never
// see the goal end.
#include <ros/xmlrpc_manager.h>

#include <atomic>
#include <csignal>
#include <string>

#include "skill_server.h"

namespace {

// The signal received, or -1: the master's request. Lock-free, so a signal handler may set it.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

void onSignal(int sig) { g_signal = sig; }

// roscpp's "shutdown" XML-RPC method, without its immediate ros::shutdown.
void onShutdownRequest(XmlRpc::XmlRpcValue& params, XmlRpc::XmlRpcValue& result) {
  if (params.getType() == XmlRpc::XmlRpcValue::TypeArray && params.size() > 1) {
    const std::string reason = params[1];
    ROS_WARN("skill_server: shutdown request: %s", reason.c_str());
  }
  g_signal = -1;
  result = ros::xmlrpc::responseInt(1, "", 0);
}

std::string signalName(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "shutdown request";
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "skill_server", ros::init_options::NoSigintHandler);
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  ros::NodeHandle nh, pnh("~");  // starts ROS, which binds "shutdown": replaced below
  ros::XMLRPCManager::instance()->unbind("shutdown");
  ros::XMLRPCManager::instance()->bind("shutdown", onShutdownRequest);
  try {
    mlps_skills::SkillServer server(nh, pnh, mlps_skills::SkillServer::loadConfig(pnh));
    ros::AsyncSpinner spinner(2);  // observations keep flowing while action callbacks run
    spinner.start();
    while (g_signal == 0 && ros::ok()) ros::WallDuration(0.02).sleep();
    if (g_signal != 0) {
      const std::string why = "skill_server shutting down (" + signalName(g_signal) + ")";
      ROS_INFO("%s", why.c_str());
      server.shutdown(why);  // every goal ends and its result goes out while ROS is up
    }
    ros::shutdown();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL("skill_server: %s", e.what());
    return 1;
  }
  return 0;
}
