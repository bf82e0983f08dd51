// The checks every node's parameter test makes (test_<node>_node_params.cpp): with the node's
// config yaml alone loaded as the test node's private parameters, its loader reads every key in it
// and finds every key it reads there; a misspelt key is refused naming it; a missing or invalid
// key names itself. `load(reader)` runs the node's loader on a ParamReader of the private handle.
#pragma once

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {
namespace test {

/// The value the yaml gave `key` (private), failing the test when it is absent.
template <typename T>
T yamlParam(const std::string& key, T unset) {
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, unset)) << key;
  return unset;
}
inline double yamlValue(const std::string& key) { return yamlParam<double>(key, NAN); }

/// Every yaml key read, every read key in the yaml, at least `min_keys` of them; returns the load.
template <typename Load>
auto expectYamlIsTheOnlySource(Load load, std::size_t min_keys) {
  ros::NodeHandle own("~");
  ParamReader reader(own);
  auto loaded = load(reader);
  EXPECT_TRUE(reader.unknownKeys().empty()) << "in the yaml, not read: " << reader.unknownKeys().front();
  EXPECT_TRUE(reader.fallbacksUsed().empty()) << "read, not in the yaml: " << *reader.fallbacksUsed().begin();
  EXPECT_GE(reader.keysRead().size(), min_keys);
  for (const std::string& key : reader.keysRead()) EXPECT_TRUE(own.hasParam(key)) << key;
  EXPECT_NO_THROW(reader.refuseUnknownKeys());
  return loaded;
}

/// With `key` (not a real key) set, the loader leaves it unread and refuseUnknownKeys names it.
template <typename Load, typename T>
void expectMisspeltKeyRefused(Load load, const std::string& key, const T& value) {
  ros::NodeHandle own("~");
  own.setParam(key, value);
  ParamReader reader(own);
  load(reader);
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], key);
  try {
    reader.refuseUnknownKeys();
    ADD_FAILURE() << "no error for " << key;
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(own.resolveName(key)), std::string::npos) << e.what();
  }
  own.deleteParam(key);
}

/// The loader refuses the private parameters as they are now, naming `key`.
template <typename Load>
void expectLoadRefusedNaming(Load load, const std::string& key) {
  ParamReader reader{ros::NodeHandle("~")};
  try {
    load(reader);
    ADD_FAILURE() << "no error naming " << key;
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

/// With the yaml's `key` (private) removed, the loader refuses the parameters naming it; the key
/// is put back as it was.
template <typename Load>
void expectMissingKeyRefused(Load load, const std::string& key) {
  ros::NodeHandle own("~");
  XmlRpc::XmlRpcValue value;
  ASSERT_TRUE(own.getParam(key, value)) << key << " is not in the yaml";
  own.deleteParam(key);
  expectLoadRefusedNaming(load, key);
  own.setParam(key, value);
}

/// main() of a node's parameter test: the gtests inside a ROS node called `name`.
inline int runNodeParamsTests(int argc, char** argv, const char* name) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

}  // namespace test
}  // namespace baxter_pivoting
