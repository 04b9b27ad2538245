// rosparam trees (XmlRpcValue) as YAML nodes, so that sim_node feeds its private parameters to
// the same config loaders as the command-line tools (one validation path).
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

namespace mlps_sim {
namespace ros_conv {

// Structs become maps, arrays sequences, scalars scalars (doubles printed round-trip exact).
// An invalid value becomes a null node. Throws std::invalid_argument for date/time and binary
// values, which no config uses.
YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value);

}  // namespace ros_conv
}  // namespace mlps_sim
