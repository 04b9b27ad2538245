#include "mlps_sim/ros/xmlrpc_yaml.h"

#include <cstdio>
#include <stdexcept>

namespace mlps_sim {
namespace ros_conv {

YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& v) {
  // The conversion operators of XmlRpcValue are non-const.
  XmlRpc::XmlRpcValue& value = const_cast<XmlRpc::XmlRpcValue&>(v);
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeInvalid:
      return YAML::Node(YAML::NodeType::Null);
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(value) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(value)));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      // %.17g: the text parses back to the same double (yaml-cpp's own printing may round).
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.17g", static_cast<double>(value));
      return YAML::Node(std::string(buf));
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string&>(value));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i) seq.push_back(xmlRpcToYaml(value[i]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = value.begin(); it != value.end(); ++it)
        map[it->first] = xmlRpcToYaml(it->second);
      return map;
    }
    case XmlRpc::XmlRpcValue::TypeDateTime:
    case XmlRpc::XmlRpcValue::TypeBase64:
      break;
  }
  throw std::invalid_argument("rosparam value of XmlRpc type " + std::to_string(value.getType()) +
                              " (date/time or binary) has no YAML equivalent");
}

}  // namespace ros_conv
}  // namespace mlps_sim
