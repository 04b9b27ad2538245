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

void checkRosparamFile(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("rosparam_file", v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw ConfigError("config key 'rosparam_file': value '" + v.toXml() +
                      "' is invalid; expected the path of the YAML file loaded with <rosparam>");
  const std::string file = static_cast<std::string>(v);
  YAML::Node node;
  try {
    node = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError("rosparam_file '" + file + "': " + e.what());
  }
  rejectDuplicateKeys(node, "rosparam_file '" + file + "'");
}

}  // namespace ros_conv
}  // namespace mlps_sim
