// A node's private parameters (the rosparam tree as YAML) read by the same ConfigReader loader
// the CLIs use, so nodes validate like the tools; errors also name the node's namespace.
#pragma once

#include <ros/ros.h>

#include <string>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/ros/xmlrpc_yaml.h"

namespace mlps_hps {

template <class Config>
Config loadNodeConfig(const ros::NodeHandle& pnh, const std::string& node,
                      Config (*read)(const mlps_sim::ConfigReader&)) {
  XmlRpc::XmlRpcValue params;
  YAML::Node root(YAML::NodeType::Map);
  if (ros::param::get(pnh.getNamespace(), params)) root = mlps_sim::ros_conv::xmlRpcToYaml(params);
  try {
    return read(mlps_sim::ConfigReader(root, ""));
  } catch (const mlps_sim::ConfigError& e) {
    throw mlps_sim::ConfigError(node + " parameters under " + pnh.getNamespace() + ": " + e.what());
  }
}

}  // namespace mlps_hps
