// The friction_estimator's parameters have one source: config/estimator.yaml. With that file alone
// loaded as this node's private parameters (estimator_node_params.test), the loader must read every
// key in it and find every key it reads there, and the configuration must carry the yaml's numbers;
// the documented-but-absent `prior` is read when set; a misspelt key is refused naming it, a
// missing one names itself.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

#include "../../src/nodes/friction_estimator/friction_estimator_settings.h"
#include "baxter_pivoting/ros/params.h"
#include "node_params_test.h"

namespace baxter_pivoting {
namespace {
using test::expectMissingKeyRefused;
using test::expectMisspeltKeyRefused;
using test::expectYamlIsTheOnlySource;
using test::yamlValue;

TEST(EstimatorParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  ros::NodeHandle shared("/pivot"), own("~");
  const FrictionEstimatorSettings s =
      expectYamlIsTheOnlySource([&](ParamReader& r) { return loadFrictionEstimatorSettings(shared, r); }, 19u);

  // identifiability_log_sigma and observations_file once had code defaults beside the yaml's.
  EXPECT_DOUBLE_EQ(s.config.identifiability_log_sigma, yamlValue("identifiability_log_sigma"));
  std::string file = "unset";
  own.getParam("observations_file", file);
  EXPECT_EQ(s.observations_file, file);
  EXPECT_DOUBLE_EQ(s.config.prior_weight, yamlValue("prior_weight"));
  std::string tails;
  own.getParam("prior_loss", tails);
  EXPECT_EQ(toString(s.config.prior_loss), tails);
  EXPECT_DOUBLE_EQ(s.config.xi_max, yamlValue("bounds/xi_max"));
  EXPECT_DOUBLE_EQ(s.config.min_release_slip, yamlValue("stage1_slip/min_measured"));
  EXPECT_DOUBLE_EQ(s.config.finger_sigma, test::sharedValue("finger_sigma"));
  // The planner's grid (shared) bounds the observations.
  EXPECT_DOUBLE_EQ(s.config.limits.max_initial_velocity,
                   test::sharedValue("grid/velocities/max") * (1.0 + yamlValue("limits/velocity_margin")));
  EXPECT_DOUBLE_EQ(s.config.limits.min_angle, test::sharedValue("grid/states/min") - yamlValue("limits/angle_margin"));
  // Absent prior = the shared initial guess.
  double mu = NAN;
  shared.getParam("initial_friction/mu", mu);
  EXPECT_DOUBLE_EQ(s.config.prior_mu, mu);
}

TEST(EstimatorParams, ASetPriorIsReadAndAMisspeltKeyIsRefusedNamingIt) {
  ros::NodeHandle shared("/pivot"), own("~");
  own.setParam("prior/mu", 0.2);
  own.setParam("prior/xi", 2.0);
  own.setParam("loss/scal", 0.1);
  ParamReader reader(own);
  const FrictionEstimatorSettings s = loadFrictionEstimatorSettings(shared, reader);
  EXPECT_DOUBLE_EQ(s.config.prior_mu, 0.2);
  EXPECT_DOUBLE_EQ(s.config.prior_xi, 2.0);
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "loss/scal");
  try {
    reader.refuseUnknownKeys();
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(own.resolveName("loss/scal")), std::string::npos) << e.what();
  }
  own.deleteParam("loss/scal");
  own.deleteParam("prior");
}

TEST(EstimatorParams, TheSharedFingerErrorIsTheOneTheFitAssumes) {
  // One value, /pivot/finger_sigma, for the planner's noise model and the fit (bench_e2e sets it).
  ros::NodeHandle shared("/pivot");
  const double before = test::sharedValue("finger_sigma");
  shared.setParam("finger_sigma", 0.0005);
  ParamReader reader{ros::NodeHandle("~")};
  const FrictionEstimatorSettings s = loadFrictionEstimatorSettings(shared, reader);
  EXPECT_DOUBLE_EQ(s.config.finger_sigma, 0.0005);
  shared.setParam("finger_sigma", -1.0);
  test::expectLoadRefusedNaming([&](ParamReader& r) { return loadFrictionEstimatorSettings(shared, r); }, "finger_sigma");
  shared.setParam("finger_sigma", before);
}

TEST(EstimatorParams, EveryKeyIsReadWithTheRampSlipOffToo) {
  // stage1_slip/model_unmeasured only matters with /pivot/release/ramp_slip on, but is read either
  // way: an unread key stops the node at start-up (release_ramp_slip:=false once did).
  ros::NodeHandle shared("/pivot");
  bool before = true;
  ASSERT_TRUE(shared.getParam("release/ramp_slip", before));
  for (const bool on : {false, true}) {
    shared.setParam("release/ramp_slip", on);
    ParamReader reader{ros::NodeHandle("~")};
    const FrictionEstimatorSettings s = loadFrictionEstimatorSettings(shared, reader);
    EXPECT_TRUE(reader.unknownKeys().empty()) << on << ": " << reader.unknownKeys().front();
    EXPECT_FALSE(s.config.ramp_slip) << "the yaml's model_unmeasured is false";
  }
  shared.setParam("release/ramp_slip", before);
}

TEST(EstimatorParams, AMissingKeyNamesItself) {
  ros::NodeHandle shared("/pivot");
  expectMissingKeyRefused([&](ParamReader& r) { return loadFrictionEstimatorSettings(shared, r); },
                          "identifiability_log_sigma");
}

// config/schema.yaml's ranges are the loader's, the shared gripper mapping's too (one range for every
// node: the estimator's once differed from the executor's).
TEST(EstimatorParams, EverySchemaRangeIsTheLoaders) {
  ros::NodeHandle shared("/pivot");
  const std::size_t checked = test::expectSchemaRangesEnforced(
      [&](ParamReader& r) { return loadFrictionEstimatorSettings(shared, r); }, "/pivot/friction_estimator",
      {"release/stop_deceleration", "gripper/closed_distance", "gripper/metres_per_percent", "finger_sigma",
       "grid/velocities/max"});
  EXPECT_GE(checked, 17u);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  return baxter_pivoting::test::runNodeParamsTests(argc, argv, "estimator_params");
}
