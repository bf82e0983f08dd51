// tag_angle's parameters have one source: config/camera.yaml. With that file alone loaded as this
// node's private parameters (tag_angle_node_params.test), the loader must read every key in it and
// find every key it reads there, carrying the yaml's values (the frames and timeouts once had code
// defaults beside the yaml's); a misspelt key is refused naming it, a missing one names itself.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <string>

#include "../../src/nodes/tag_angle/tag_angle_config.h"
#include "baxter_pivoting/ros/params.h"
#include "node_params_test.h"

namespace baxter_pivoting {
namespace {
using test::expectMissingKeyRefused;
using test::expectMisspeltKeyRefused;
using test::expectYamlIsTheOnlySource;
using test::yamlParam;
using test::yamlValue;

TEST(TagAngleParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  const TagAngleNodeConfig c = expectYamlIsTheOnlySource([](ParamReader& r) { return loadTagAngleConfig(r, ros::NodeHandle("/pivot")); }, 30u);

  EXPECT_EQ(c.pivot_frame, yamlParam<std::string>("pivot_frame", "unset"));
  EXPECT_EQ(c.tool_frame, yamlParam<std::string>("tool_frame", "unset"));
  EXPECT_EQ(c.tag_frame, yamlParam<std::string>("tag_frame", "unset"));
  EXPECT_DOUBLE_EQ(c.transform_timeout, yamlValue("transform_timeout"));
  EXPECT_DOUBLE_EQ(c.measure_timeout, yamlValue("measure_timeout"));
  EXPECT_DOUBLE_EQ(c.camera_info_timeout, yamlValue("camera_info_timeout"));
  EXPECT_DOUBLE_EQ(static_cast<double>(c.max_image_pixels), yamlValue("max_image_pixels"));
  EXPECT_DOUBLE_EQ(c.detector.blur, yamlValue("detector/blur"));
  EXPECT_DOUBLE_EQ(c.stillness.jump_threshold, yamlValue("stillness/jump_threshold"));
  EXPECT_DOUBLE_EQ(c.grasp.depth_sigma, yamlValue("grasp/depth_sigma"));
  // The tag's place on the tool is the shared tool's (config/tool.yaml), not the camera's.
  double tag_offset = 0.0;
  ASSERT_TRUE(ros::param::get("/pivot/tool/tag_offset", tag_offset));
  EXPECT_DOUBLE_EQ(c.grasp.tag_offset, tag_offset);
}

TEST(TagAngleParams, AMisspeltKeyIsRefusedNamingIt) {
  expectMisspeltKeyRefused([](ParamReader& r) { return loadTagAngleConfig(r, ros::NodeHandle("/pivot")); }, "detector/treads", 2);
}

TEST(TagAngleParams, AMissingKeyNamesItself) {
  expectMissingKeyRefused([](ParamReader& r) { return loadTagAngleConfig(r, ros::NodeHandle("/pivot")); }, "tool_frame");
}

// config/schema.yaml's ranges are the loader's.
TEST(TagAngleParams, EverySchemaRangeIsTheLoaders) {
  EXPECT_GE(test::expectSchemaRangesEnforced([](ParamReader& r) { return loadTagAngleConfig(r, ros::NodeHandle("/pivot")); }, "/pivot/tag_angle"), 20u);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  return baxter_pivoting::test::runNodeParamsTests(argc, argv, "tag_angle_params");
}
