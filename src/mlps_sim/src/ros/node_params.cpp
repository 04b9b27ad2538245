#include "mlps_sim/ros/node_params.h"

#include <ros/param.h>

#include "mlps_sim/ros/xmlrpc_yaml.h"

namespace mlps_sim {
namespace ros_conv {

YAML::Node privateParams(const ros::NodeHandle& pnh, const std::vector<std::string>& node_keys) {
  XmlRpc::XmlRpcValue params;
  YAML::Node root(YAML::NodeType::Map);
  if (ros::param::get(pnh.getNamespace(), params)) root = xmlRpcToYaml(params);
  if (root.IsMap()) {
    for (const auto& key : node_keys) root.remove(key);
  }
  return root;
}

}  // namespace ros_conv
}  // namespace mlps_sim
