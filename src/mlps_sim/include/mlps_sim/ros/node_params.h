// The one way a node reads its configuration: its private parameters (the rosparam tree under
// ~, as YAML) handed to the same ConfigReader loader the command-line tools use, so that nodes
// validate exactly like the tools. Every node's loadConfig goes through loadNodeConfig.
#pragma once

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"

namespace mlps_sim {
namespace ros_conv {

// The parameters under pnh's namespace as a YAML map (an empty map if there are none), without
// the keys in `node_keys`: parameters the node reads itself, outside its config struct.
YAML::Node privateParams(const ros::NodeHandle& pnh,
                         const std::vector<std::string>& node_keys = {});

// The private parameter `rosparam_file`: the YAML file a launch file loads into the node's
// namespace with <rosparam command="load" file=...> (and names again in this parameter).
// rosparam parses it with PyYAML, which keeps the last of two equal keys without a word, so
// the node reads the file once more and refuses a key given twice, naming it and both lines,
// as the command-line tools do. Absent: nothing to check. Throws ConfigError.
void checkRosparamFile(const ros::NodeHandle& pnh);

// checkRosparamFile(pnh), then read(ConfigReader(privateParams(pnh, node_keys +
// rosparam_file))). A ConfigError comes back as "<node> parameters under <namespace>: <what>",
// so that the message names where to look.
template <class Read>
auto loadNodeConfig(const ros::NodeHandle& pnh, const std::string& node, Read read,
                    std::vector<std::string> node_keys = {}) {
  node_keys.push_back("rosparam_file");
  const YAML::Node root = privateParams(pnh, node_keys);
  try {
    checkRosparamFile(pnh);
    return read(ConfigReader(root, ""));
  } catch (const ConfigError& e) {
    throw ConfigError(node + " parameters under " + pnh.getNamespace() + ": " + e.what());
  }
}

}  // namespace ros_conv
}  // namespace mlps_sim
