#include <gtest/gtest.h>

#include "mlps_sim/ros/xmlrpc_yaml.h"
#include "mlps_sim/sim_config.h"

namespace mlps_sim {
namespace {

using ros_conv::xmlRpcToYaml;

TEST(XmlRpcToYaml, ScalarsKeepTheirValues) {
  EXPECT_TRUE(xmlRpcToYaml(XmlRpc::XmlRpcValue(true)).as<bool>());
  EXPECT_FALSE(xmlRpcToYaml(XmlRpc::XmlRpcValue(false)).as<bool>());
  EXPECT_EQ(xmlRpcToYaml(XmlRpc::XmlRpcValue(-42)).as<int>(), -42);
  EXPECT_EQ(xmlRpcToYaml(XmlRpc::XmlRpcValue(std::string("lockstep"))).as<std::string>(),
            "lockstep");
  EXPECT_TRUE(xmlRpcToYaml(XmlRpc::XmlRpcValue()).IsNull());
}

TEST(XmlRpcToYaml, DoublesRoundTripExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-17, 123456789.123456789}) {
    EXPECT_EQ(xmlRpcToYaml(XmlRpc::XmlRpcValue(v)).as<double>(), v);
  }
}

TEST(XmlRpcToYaml, NestedStructsAndArrays) {
  XmlRpc::XmlRpcValue root, robot, params;
  robot["name"] = std::string("point");
  robot["config"]["reset_noise"] = 0.25;
  root["robot"] = robot;
  params.setSize(2);
  params[0] = 4.0;
  params[1] = 3;  // ints in a list of numbers are fine
  root["task"]["hidden_params"] = params;
  YAML::Node y = xmlRpcToYaml(root);
  ASSERT_TRUE(y.IsMap());
  EXPECT_EQ(y["robot"]["name"].as<std::string>(), "point");
  EXPECT_EQ(y["robot"]["config"]["reset_noise"].as<double>(), 0.25);
  ASSERT_TRUE(y["task"]["hidden_params"].IsSequence());
  EXPECT_EQ(y["task"]["hidden_params"].size(), 2u);
  EXPECT_EQ(y["task"]["hidden_params"][1].as<double>(), 3.0);
}

TEST(XmlRpcToYaml, EmptyArrayStaysASequence) {
  XmlRpc::XmlRpcValue a;
  a.setSize(0);
  YAML::Node y = xmlRpcToYaml(a);
  EXPECT_TRUE(y.IsSequence());
  EXPECT_EQ(y.size(), 0u);
}

// The node's path: a rosparam tree goes through the same loader and errors as a YAML file.
TEST(XmlRpcToYaml, FeedsTheSimConfigLoader) {
  XmlRpc::XmlRpcValue root;
  root["robot"]["name"] = std::string("point");
  root["mode"] = std::string("realtime");
  root["realtime_factor"] = 2;  // an int where a double is expected
  root["seed"] = 7;
  SimConfig c = readSimConfig(ConfigReader(xmlRpcToYaml(root), ""));
  EXPECT_EQ(c.mode, SimMode::Realtime);
  EXPECT_DOUBLE_EQ(c.realtime_factor, 2.0);
  EXPECT_EQ(c.seed, 7u);

  root["robot"]["name"] = std::string("tank");
  try {
    readSimConfig(ConfigReader(xmlRpcToYaml(root), ""));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.name"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tank"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mlps_sim
