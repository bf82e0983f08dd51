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
#include "node_params_test.h"

namespace baxter_pivoting {
namespace {
using test::expectLoadRefusedNaming;
using test::expectMissingKeyRefused;
using test::expectMisspeltKeyRefused;
using test::expectYamlIsTheOnlySource;
using test::yamlParam;
using test::yamlValue;

TEST(PlannerParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  const PlannerConfig c = expectYamlIsTheOnlySource([](ParamReader& r) { return loadPlannerConfig(ros::NodeHandle("/pivot"), r); }, 20u);

  // The yaml's numbers arrive, including max_cached_models (whose code default once duplicated it).
  EXPECT_NO_THROW(c.validate(loadToolParameters(ros::NodeHandle("/pivot"))));
  EXPECT_EQ(c.method, [] { std::string m; ros::NodeHandle("~").getParam("method", m); return m; }());
  EXPECT_DOUBLE_EQ(c.mdp.velocities.max, test::sharedValue("grid/velocities/max"));
  EXPECT_DOUBLE_EQ(c.mdp.states.step, test::sharedValue("grid/states/step"));
  EXPECT_DOUBLE_EQ(c.mdp.tolerance, yamlValue("tolerance"));
  EXPECT_DOUBLE_EQ(c.noise.max_probe_contact_loss, test::sharedValue("max_contact_loss"));
  EXPECT_DOUBLE_EQ(c.gravity.g_p, yamlValue("gravity/g_p"));
  EXPECT_EQ(static_cast<int>(c.max_cached_models), yamlParam<int>("max_cached_models", -1));
  EXPECT_EQ(static_cast<int>(c.q_learning.seed), yamlParam<int>("q_learning/seed", -1));
}

TEST(PlannerParams, AMisspeltKeyIsRefusedNamingIt) {
  expectMisspeltKeyRefused([](ParamReader& r) { return loadPlannerConfig(ros::NodeHandle("/pivot"), r); }, "noise/velocity_sigmaa", 0.1);
}

TEST(PlannerParams, AMissingKeyNamesItselfAndAnOutOfRangeOneIsRefused) {
  ros::NodeHandle own("~");
  const int cached = yamlParam<int>("max_cached_models", -1);
  expectMissingKeyRefused([](ParamReader& r) { return loadPlannerConfig(ros::NodeHandle("/pivot"), r); }, "max_cached_models");
  own.setParam("max_cached_models", 0);
  expectLoadRefusedNaming([](ParamReader& r) { return loadPlannerConfig(ros::NodeHandle("/pivot"), r); }, "max_cached_models");
  own.setParam("max_cached_models", cached);
}

TEST(PlannerParams, AKeyOfTheWrongTypeIsRefusedNamingWhatItHolds) {
  // YAML 1.1 reads 1e-1 (no decimal point) as a string: refused as such, not as "missing".
  ros::NodeHandle own("~");
  const double tolerance = yamlValue("tolerance");
  own.setParam("tolerance", std::string("1e-1"));
  try {
    ParamReader reader(own);
    loadPlannerConfig(ros::NodeHandle("/pivot"), reader);
    ADD_FAILURE() << "a string tolerance was accepted";
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("tolerance must be a number (got the string \"1e-1\")"), std::string::npos) << what;
    EXPECT_NE(what.find("decimal point"), std::string::npos) << what;
  }
  own.setParam("tolerance", tolerance);
  // The shared tool too: a string inertia names itself.
  ros::NodeHandle shared("/pivot");
  double inertia = 0.0;
  ASSERT_TRUE(shared.getParam("tool/inertia", inertia));
  shared.setParam("tool/inertia", std::string("2e-05"));
  try {
    loadToolParameters(shared);
    ADD_FAILURE() << "a string inertia was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("/pivot/tool/inertia must be a number"), std::string::npos) << e.what();
  }
  shared.setParam("tool/inertia", inertia);
}

// config/schema.yaml's ranges are the loader's (the rest the core checks).
TEST(PlannerParams, EverySchemaRangeIsTheLoaders) {
  EXPECT_GE(test::expectSchemaRangesEnforced([](ParamReader& r) { return loadPlannerConfig(ros::NodeHandle("/pivot"), r); }, "/pivot/planner", {"finger_sigma", "max_contact_loss"}), 4u);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  return baxter_pivoting::test::runNodeParamsTests(argc, argv, "planner_params");
}
