// The checks every node's parameter test makes (test_<node>_node_params.cpp): with the node's
// config yaml alone loaded as the test node's private parameters, its loader reads every key in it
// and finds every key it reads there; a misspelt key is refused naming it; a missing or invalid
// key names itself. `load(reader)` runs the node's loader on a ParamReader of the private handle.
#pragma once

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "baxter_pivoting/param_schema.h"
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
/// The value of the shared `key` under /pivot, failing the test when it is absent.
inline double sharedValue(const std::string& key) {
  double v = NAN;
  EXPECT_TRUE(ros::NodeHandle("/pivot").getParam(key, v)) << key;
  return v;
}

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

namespace detail {
/// Sets `handle`'s `key` just outside config/schema.yaml's range of `e` (below it, or above it) and
/// expects `load` to refuse it naming the key; puts the value back. False when that side cannot be
/// set (an int bound at the edge of XmlRpc's 32-bit integers).
template <typename Load>
bool expectRefusedOutside(Load load, ros::NodeHandle handle, const std::string& key, const ParamSchemaEntry& e,
                          bool above) {
  XmlRpc::XmlRpcValue original;
  if (!handle.getParam(key, original)) return false;
  const double bound = above ? e.max : e.min;
  const std::string type(e.type);
  if (type == "int") {
    const double outside = above ? bound + 1.0 : bound - 1.0;
    if (outside > INT_MAX || outside < INT_MIN) return false;
    handle.setParam(key, static_cast<int>(outside));
  } else if (type == "double") {
    const double step = std::max(1e-9, std::abs(bound) * 1e-6);
    handle.setParam(key, above ? bound + step : bound - step);
  } else {
    return false;  // ranges of lists are checked by their loaders' own tests
  }
  expectLoadRefusedNaming(load, key);
  // At the bound itself the loader's own range check passes (another check, e.g. min < max of a pair,
  // may still refuse it), so the loader's range is the schema's, not a narrower one. A key whose range
  // also depends on another (the schema's `check`) may be refused there.
  if (std::string(e.check) != "") {
    handle.setParam(key, original);
    return true;
  }
  if (type == "int") {
    if (bound > INT_MAX || bound < INT_MIN) return true;
    handle.setParam(key, static_cast<int>(bound));
  } else {
    handle.setParam(key, bound);
  }
  try {
    ParamReader reader{ros::NodeHandle("~")};
    load(reader);
  } catch (const ParameterError& err) {
    const std::string what = err.what();
    EXPECT_EQ(what.find(handle.resolveName(key) + " = "), std::string::npos) << "at its schema bound: " << what;
  }
  handle.setParam(key, original);
  return true;
}
}  // namespace detail

/// config/schema.yaml is the source of every range: for each key under `schema_namespace` (the node's,
/// e.g. "/pivot/executor", which the test node's private parameters stand in for) that has a range
/// and is set, and for each of the `shared` keys (under /pivot), the loader refuses a value just below
/// the range and one just above it, naming the key, and accepts each bound itself as far as that key's
/// range goes; with the values back it loads. Returns how many keys were checked.
template <typename Load>
std::size_t expectSchemaRangesEnforced(Load load, const std::string& schema_namespace,
                                       const std::vector<std::string>& shared = {}) {
  const std::string prefix = schema_namespace + "/";
  std::size_t checked = 0;
  for (const ParamSchemaEntry& e : kParamSchema) {
    const std::string name(e.name);
    if (!e.has_range) continue;
    std::string key;
    ros::NodeHandle handle("~");
    if (name.compare(0, prefix.size(), prefix) == 0) {
      key = name.substr(prefix.size());
    } else {
      for (const std::string& s : shared)
        if (name == "/pivot/" + s) key = s;
      if (key.empty()) continue;
      handle = ros::NodeHandle("/pivot");
    }
    if (!handle.hasParam(key)) continue;
    const bool below = detail::expectRefusedOutside(load, handle, key, e, false);
    const bool above = detail::expectRefusedOutside(load, handle, key, e, true);
    if (below || above) ++checked;
  }
  ParamReader reader{ros::NodeHandle("~")};
  EXPECT_NO_THROW(load(reader));
  return checked;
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
