// sim_baxter's parameters have one source: config/sim.yaml. With that file alone loaded as this
// node's private parameters (sim_baxter_node_params.test, beside the shared tool.yaml and
// robot.yaml in /pivot), the loader must read every key in it and find every key it reads there,
// carrying the yaml's values; a misspelt key (or one of the keys the world/ section replaced) is
// refused naming it, a missing or invalid one names itself. The world's defaults are the beliefs'
// numbers (the paper's tool, robot.yaml's closed fingers and joint accelerations).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "../../src/nodes/sim_baxter/sim_baxter_settings.h"
#include "baxter_pivoting/ros/params.h"
#include "node_params_test.h"

namespace baxter_pivoting {
namespace {
using namespace test;  // node_params_test.h's checks

auto load = [](ParamReader& r) { return loadSimBaxterSettings(r); };

double shared(const std::string& name) {
  double v = NAN;
  EXPECT_TRUE(ros::NodeHandle().getParam(name, v)) << name;
  return v;
}

/// Each of the tool's fields equals value(<prefix><field>).
template <typename Value>
void expectTool(const ToolParameters& tool, const std::string& prefix, Value value) {
  const std::pair<const char*, double ToolParameters::*> fields[] = {
      {"inertia", &ToolParameters::inertia}, {"mass", &ToolParameters::mass},
      {"radius", &ToolParameters::radius}, {"d0", &ToolParameters::d0}};
  for (const auto& f : fields) EXPECT_DOUBLE_EQ(tool.*f.second, value(prefix + f.first)) << prefix << f.first;
}

TEST(SimBaxterParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  const SimBaxterSettings s = expectYamlIsTheOnlySource(load, 50u);
  EXPECT_DOUBLE_EQ(s.physics_rate, yamlValue("physics_rate"));
  EXPECT_DOUBLE_EQ(s.pivot_lookup_timeout, yamlValue("pivot_lookup_timeout"));
  expectTool(s.tool, "world/tool/", yamlValue);
  EXPECT_DOUBLE_EQ(s.friction.mu, yamlValue("world/friction/mu"));
  EXPECT_DOUBLE_EQ(s.friction.xi, yamlValue("world/friction/xi"));
  EXPECT_EQ(yamlValue("world/friction/static"), 0.0);
  EXPECT_DOUBLE_EQ(s.friction.gamma, s.friction.xi) << "static 0 is equal to xi";
  EXPECT_EQ(yamlParam<std::string>("world/coupling", "unset"), "rigid_body");
  EXPECT_EQ(s.coupling, InertialCoupling::kRigidBody);
  EXPECT_DOUBLE_EQ(s.gripper.finger_offset, yamlValue("world/gripper/finger_offset"));
  EXPECT_DOUBLE_EQ(s.gripper.finger_sigma, yamlValue("world/gripper/finger_sigma"));
  EXPECT_DOUBLE_EQ(s.gripper.closed_distance, yamlValue("world/gripper/closed_distance"));
  EXPECT_DOUBLE_EQ(s.gripper.object_width, s.tool.d0);
  EXPECT_DOUBLE_EQ(s.arm.velocity_error_sigma, yamlValue("world/arm/velocity_error_sigma"));
  EXPECT_EQ(s.arm.max_acceleration, yamlParam<std::vector<double>>("world/arm/max_acceleration", {}));
  EXPECT_DOUBLE_EQ(s.camera.tag_offset, yamlValue("world/tool/tag_offset"));
  EXPECT_DOUBLE_EQ(s.gripper.pad_stiffness, yamlValue("world/gripper/pad_stiffness"));
  EXPECT_DOUBLE_EQ(s.gripper.full_scale_force, yamlValue("world/gripper/full_scale_force"));
  EXPECT_EQ(s.start_positions.at("right"), yamlParam<std::vector<double>>("arm/start_positions/right", {}));
}

TEST(SimBaxterParams, TheWorldsDefaultsAreTheBeliefsNumbers) {
  ParamReader reader{ros::NodeHandle("~")};
  const SimBaxterSettings s = load(reader);
  expectTool(s.tool, "/pivot/tool/", shared);
  EXPECT_DOUBLE_EQ(s.friction.mu, shared("/pivot/initial_friction/mu"));
  EXPECT_DOUBLE_EQ(s.friction.xi, shared("/pivot/initial_friction/xi"));
  EXPECT_DOUBLE_EQ(s.gripper.closed_distance, shared("/pivot/gripper/closed_distance"));
  std::vector<double> limits;
  ASSERT_TRUE(ros::NodeHandle().getParam("/pivot/joint_acceleration_limits", limits));
  EXPECT_EQ(s.arm.max_acceleration, limits);
  EXPECT_DOUBLE_EQ(s.gripper.finger_offset, 0.0);
}

TEST(SimBaxterParams, WithoutNoiseTheRandomErrorsAreZeroTheOffsetStays) {
  ros::NodeHandle own("~");
  own.setParam("noise", false);
  own.setParam("world/gripper/finger_offset", 0.0002);
  ParamReader reader(own);
  const SimBaxterSettings s = load(reader);
  EXPECT_TRUE(reader.unknownKeys().empty()) << "the sigmas are still read without noise";
  EXPECT_EQ(s.gripper.finger_sigma, 0.0);
  EXPECT_EQ(s.arm.velocity_error_sigma, 0.0);
  EXPECT_DOUBLE_EQ(s.gripper.finger_offset, 0.0002);
  own.setParam("noise", true);
  own.setParam("world/gripper/finger_offset", 0.0);
}

TEST(SimBaxterParams, EitherCouplingAndNothingElse) {
  ros::NodeHandle own("~");
  own.setParam("world/coupling", "eq7");
  ParamReader reader(own);
  EXPECT_EQ(load(reader).coupling, InertialCoupling::kEq7);
  own.setParam("world/coupling", "magic");
  expectLoadRefusedNaming(load, "world/coupling");
  own.setParam("world/coupling", "rigid_body");
}

TEST(SimBaxterParams, AMisspeltKeyIsRefusedNamingIt) {
  expectMisspeltKeyRefused(load, "world/tool/radus", 0.094);
  expectMisspeltKeyRefused(load, "world/gripper/finger_ofset", 0.0001);
}

TEST(SimBaxterParams, TheReplacedKeysAreRefused) {
  expectMisspeltKeyRefused(load, "true_friction/mu", 0.1);
  expectMisspeltKeyRefused(load, "inertial_coupling", std::string("eq7"));
  expectMisspeltKeyRefused(load, "arm/velocity_error_sigma", 0.02);
  expectMisspeltKeyRefused(load, "arm/max_acceleration", std::vector<double>(7, 20.0));
  expectMisspeltKeyRefused(load, "gripper/finger_sigma", 0.0001);
  expectMisspeltKeyRefused(load, "tag/offset", 0.05);  // from the pivot; now world/tool/tag_offset
}

TEST(SimBaxterParams, AMissingOrInvalidKeyNamesItself) {
  ros::NodeHandle own("~");
  const double radius = yamlValue("world/tool/radius");
  own.deleteParam("world/tool/radius");
  expectLoadRefusedNaming(load, "world/tool/radius");
  own.setParam("world/tool/radius", -0.01);
  expectLoadRefusedNaming(load, "world/tool/radius");
  own.setParam("world/tool/radius", radius);
  const auto accelerations = yamlParam<std::vector<double>>("world/arm/max_acceleration", {});
  own.setParam("world/arm/max_acceleration", std::vector<double>(6, 20.0));
  expectLoadRefusedNaming(load, "world/arm/max_acceleration");
  own.setParam("world/arm/max_acceleration", accelerations);
}

// config/schema.yaml's ranges are the loader's.
TEST(SimBaxterParams, EverySchemaRangeIsTheLoaders) {
  EXPECT_GE(test::expectSchemaRangesEnforced(load, "/pivot/sim_baxter"), 40u);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  return baxter_pivoting::test::runNodeParamsTests(argc, argv, "sim_baxter_params");
}
