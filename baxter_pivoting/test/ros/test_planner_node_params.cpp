// The planner's parameters have one source: config/planner.yaml. With that file alone loaded as
// this node's private parameters (planner_node_params.test), the planner's loader must read every
// key in it and find every key it reads there; the result must be a valid planner configuration
// carrying the yaml's numbers; a misspelt key is refused naming it, a missing one names itself.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

#include "../../src/nodes/planner/planner_settings.h"
#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {
namespace {

double yamlValue(const std::string& key) {
  double v = NAN;
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, v)) << key;
  return v;
}

int yamlInt(const std::string& key) {
  int v = -1;
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, v)) << key;
  return v;
}

TEST(PlannerParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  ros::NodeHandle own("~");
  ParamReader reader(own);
  const PlannerConfig c = loadPlannerConfig(reader);
  EXPECT_TRUE(reader.unknownKeys().empty()) << "in the yaml, not read: " << reader.unknownKeys().front();
  EXPECT_TRUE(reader.fallbacksUsed().empty()) << "read, not in the yaml: " << *reader.fallbacksUsed().begin();
  EXPECT_GT(reader.keysRead().size(), 25u);
  for (const std::string& key : reader.keysRead()) EXPECT_TRUE(own.hasParam(key)) << key;
  EXPECT_NO_THROW(reader.refuseUnknownKeys());

  // The yaml's numbers arrive, including max_cached_models (whose code default once duplicated it).
  EXPECT_NO_THROW(c.validate(loadToolParameters(ros::NodeHandle("/pivot"))));
  EXPECT_EQ(c.method, [] { std::string m; ros::NodeHandle("~").getParam("method", m); return m; }());
  EXPECT_DOUBLE_EQ(c.mdp.velocities.max, yamlValue("velocities/max"));
  EXPECT_DOUBLE_EQ(c.mdp.states.step, yamlValue("states/step"));
  EXPECT_DOUBLE_EQ(c.mdp.tolerance, yamlValue("tolerance"));
  EXPECT_DOUBLE_EQ(c.noise.max_probe_contact_loss, yamlValue("noise/max_probe_contact_loss"));
  EXPECT_DOUBLE_EQ(c.gravity.g_p, yamlValue("gravity/g_p"));
  EXPECT_EQ(static_cast<int>(c.max_cached_models), yamlInt("max_cached_models"));
  EXPECT_EQ(static_cast<int>(c.q_learning.seed), yamlInt("q_learning/seed"));
}

TEST(PlannerParams, AMisspeltKeyIsRefusedNamingIt) {
  ros::NodeHandle own("~");
  own.setParam("noise/velocity_sigmaa", 0.1);
  ParamReader reader(own);
  loadPlannerConfig(reader);
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "noise/velocity_sigmaa");
  try {
    reader.refuseUnknownKeys();
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(own.resolveName("noise/velocity_sigmaa")), std::string::npos) << e.what();
  }
  own.deleteParam("noise/velocity_sigmaa");
}

TEST(PlannerParams, AMissingKeyNamesItselfAndAnOutOfRangeOneIsRefused) {
  ros::NodeHandle own("~");
  const int cached = yamlInt("max_cached_models");
  own.deleteParam("max_cached_models");
  {
    ParamReader reader(own);
    try {
      loadPlannerConfig(reader);
      ADD_FAILURE() << "no error for a missing max_cached_models";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("max_cached_models"), std::string::npos) << e.what();
    }
  }
  own.setParam("max_cached_models", 0);
  {
    ParamReader reader(own);
    try {
      loadPlannerConfig(reader);
      ADD_FAILURE() << "no error for max_cached_models 0";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("max_cached_models"), std::string::npos) << e.what();
    }
  }
  own.setParam("max_cached_models", cached);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
