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

namespace baxter_pivoting {
namespace {

double yamlValue(const std::string& key) {
  double v = NAN;
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, v)) << key;
  return v;
}

std::string yamlString(const std::string& key) {
  std::string v = "unset";
  EXPECT_TRUE(ros::NodeHandle("~").getParam(key, v)) << key;
  return v;
}

TEST(TagAngleParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  ros::NodeHandle own("~");
  ParamReader reader(own);
  const TagAngleNodeConfig c = loadTagAngleConfig(reader);
  EXPECT_TRUE(reader.unknownKeys().empty()) << "in the yaml, not read: " << reader.unknownKeys().front();
  EXPECT_TRUE(reader.fallbacksUsed().empty()) << "read, not in the yaml: " << *reader.fallbacksUsed().begin();
  EXPECT_GT(reader.keysRead().size(), 25u);
  for (const std::string& key : reader.keysRead()) EXPECT_TRUE(own.hasParam(key)) << key;
  EXPECT_NO_THROW(reader.refuseUnknownKeys());

  EXPECT_EQ(c.pivot_frame, yamlString("pivot_frame"));
  EXPECT_EQ(c.tool_frame, yamlString("tool_frame"));
  EXPECT_EQ(c.tag_frame, yamlString("tag_frame"));
  EXPECT_DOUBLE_EQ(c.transform_timeout, yamlValue("transform_timeout"));
  EXPECT_DOUBLE_EQ(c.measure_timeout, yamlValue("measure_timeout"));
  EXPECT_DOUBLE_EQ(c.camera_info_timeout, yamlValue("camera_info_timeout"));
  EXPECT_DOUBLE_EQ(static_cast<double>(c.max_image_pixels), yamlValue("max_image_pixels"));
  EXPECT_DOUBLE_EQ(c.detector.blur, yamlValue("detector/blur"));
  EXPECT_DOUBLE_EQ(c.stillness.jump_threshold, yamlValue("stillness/jump_threshold"));
}

TEST(TagAngleParams, AMisspeltKeyIsRefusedNamingIt) {
  ros::NodeHandle own("~");
  own.setParam("detector/treads", 2);
  ParamReader reader(own);
  loadTagAngleConfig(reader);
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "detector/treads");
  try {
    reader.refuseUnknownKeys();
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(own.resolveName("detector/treads")), std::string::npos) << e.what();
  }
  own.deleteParam("detector/treads");
}

TEST(TagAngleParams, AMissingKeyNamesItself) {
  ros::NodeHandle own("~");
  const std::string frame = yamlString("tool_frame");
  own.deleteParam("tool_frame");
  ParamReader reader(own);
  try {
    loadTagAngleConfig(reader);
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("tool_frame"), std::string::npos) << e.what();
  }
  own.setParam("tool_frame", frame);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "tag_angle_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
