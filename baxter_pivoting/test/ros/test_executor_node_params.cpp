// The executor's parameters have one source: config/executor.yaml. With that file alone loaded as
// this node's private parameters (executor_node_params.test), the executor's loader must read every
// key in it and find every key it reads there; a misspelt key is refused naming it, and a missing
// one names itself. Also checks that the settings carry the yaml's numbers, for the keys whose
// code defaults once disagreed with it (default_tolerance, the plan/estimate/reset timeouts).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

#include "../../src/nodes/executor/executor_settings.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {
namespace {

double yamlValue(const std::string& key) {
  double v = NAN;
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, v)) << key;
  return v;
}

TEST(ExecutorParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  ros::NodeHandle shared("/pivot"), own("~");
  ParamReader reader(own);
  const ExecutorSettings s = loadExecutorSettings(shared, reader);
  EXPECT_TRUE(reader.unknownKeys().empty()) << "in the yaml, not read: " << reader.unknownKeys().front();
  EXPECT_TRUE(reader.fallbacksUsed().empty()) << "read, not in the yaml: " << *reader.fallbacksUsed().begin();
  EXPECT_GT(reader.keysRead().size(), 40u);
  for (const std::string& key : reader.keysRead()) EXPECT_TRUE(own.hasParam(key)) << key;
  EXPECT_NO_THROW(reader.refuseUnknownKeys());

  EXPECT_DOUBLE_EQ(s.default_tolerance, yamlValue("default_tolerance"));
  EXPECT_DOUBLE_EQ(s.timeouts.plan, yamlValue("timeouts/plan"));
  EXPECT_DOUBLE_EQ(s.timeouts.estimate, yamlValue("timeouts/estimate"));
  EXPECT_DOUBLE_EQ(s.timeouts.reset, yamlValue("timeouts/reset"));
  EXPECT_DOUBLE_EQ(s.max_initial_velocity, yamlValue("stage1/max_initial_velocity"));
  EXPECT_DOUBLE_EQ(s.gripper_timing.speed, yamlValue("gripper/speed"));
  EXPECT_DOUBLE_EQ(s.limits.max_target, yamlValue("limits/max_target"));
}

TEST(ExecutorParams, AMisspeltKeyIsRefusedNamingIt) {
  ros::NodeHandle shared("/pivot"), own("~");
  own.setParam("stage1/max_inital_velocity", 21.0);
  ParamReader reader(own);
  loadExecutorSettings(shared, reader);
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "stage1/max_inital_velocity");
  try {
    reader.refuseUnknownKeys();
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(own.resolveName("stage1/max_inital_velocity")), std::string::npos) << e.what();
  }
  own.deleteParam("stage1/max_inital_velocity");
}

TEST(ExecutorParams, AMissingKeyNamesItself) {
  ros::NodeHandle shared("/pivot"), own("~");
  const double plan = yamlValue("timeouts/plan");
  own.deleteParam("timeouts/plan");
  ParamReader reader(own);
  try {
    loadExecutorSettings(shared, reader);
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("timeouts/plan"), std::string::npos) << e.what();
  }
  own.setParam("timeouts/plan", plan);
}

TEST(ParamReader, AReadKeyCoversTheKeysBelowItAndAllowedKeysAreKnown) {
  ros::NodeHandle own("/reader_check");  // outside the executor keys' namespace
  own.setParam("group/a", 1.0);
  own.setParam("group/b", 2.0);
  own.setParam("other", 3.0);
  own.setParam("grouping", 4.0);  // shares a prefix with "group", is not below it
  ParamReader reader(own);
  reader.require<XmlRpc::XmlRpcValue>("group");
  reader.allow("other");
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "grouping");
  EXPECT_DOUBLE_EQ(reader.optional<double>("missing", 7.0), 7.0);
  EXPECT_EQ(reader.fallbacksUsed().count("missing"), 1u);
  ros::NodeHandle("/").deleteParam("reader_check");
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
