// sim_baxter's tag camera: 960x540 mono8 with matching camera_info, and the tag in it is found by
// the libapriltag detector where the tool's true pose projects it, at two tool angles.
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <opencv2/core.hpp>

#include "baxter_pivoting/SetToolAngle.h"
#include "baxter_pivoting/tag/tag_detector.h"
#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

class SimCameraTest : public SimBaxterFixture {
 protected:
  void SetUp() override {
    SimBaxterFixture::SetUp();
    image_sub_ = nh_.subscribe("/pivot/camera/image_raw", 2, &SimCameraTest::onImage, this);
    info_sub_ = nh_.subscribe("/pivot/camera/camera_info", 2, &SimCameraTest::onInfo, this);
  }
  void onImage(const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    image_ = m;
  }
  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    info_ = m;
  }
  // The first image stamped after `after`.
  sensor_msgs::Image::ConstPtr imageAfter(const ros::Time& after) {
    sensor_msgs::Image::ConstPtr out;
    waitFor([&] { return image_ && image_->header.stamp > after && (out = image_); }, 5.0);
    return out;
  }
  double param(const std::string& name) {
    double v = NAN;
    EXPECT_TRUE(nh_.getParam(name, v)) << name;
    return v;
  }
  sensor_msgs::Image::ConstPtr image_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  // Last, so destroyed first: the spinner's threads may still deliver an image while the fixture
  // goes, and one assigned into an already destroyed image_ corrupted the heap ("free(): corrupted
  // unsorted chunks", once in a make test run).
  ros::Subscriber image_sub_, info_sub_;
};

TEST_F(SimCameraTest, TagIsDetectedWhereTheToolsPoseProjectsIt) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitFor([&] { return image_ && info_; }, 10.0)) << "no image / camera_info";
  sensor_msgs::CameraInfo info;
  {
    std::lock_guard<std::mutex> lock(mutex_);  // the spinner's threads replace info_
    info = *info_;
  }
  EXPECT_EQ(info.width, 960u);
  EXPECT_EQ(info.height, 540u);
  EXPECT_EQ(info.header.frame_id, "pivot_camera");
  // The camera's pose comes from tf, as the tag node sees it.
  // A transform that never arrives is a test failure, not an uncaught exception (which would
  // abort the test node and leave no result file).
  geometry_msgs::TransformStamped camera_T_pivot_msg;
  try {
    camera_T_pivot_msg = buffer.lookupTransform("pivot_camera", "pivot", ros::Time(0), ros::Duration(10.0));
  } catch (const tf2::TransformException& e) {
    FAIL() << "no transform pivot_camera <- pivot within 10 s: " << e.what();
  }
  const Eigen::Isometry3d camera_T_pivot = tf2::transformToEigen(camera_T_pivot_msg.transform);

  CameraIntrinsics camera;
  camera.width = info.width;
  camera.height = info.height;
  camera.fx = info.K[0];
  camera.fy = info.K[4];
  camera.cx = info.K[2];
  camera.cy = info.K[5];
  TagDetectorConfig detector_config;
  detector_config.id = static_cast<int>(param("/pivot/sim_baxter/tag/id"));
  detector_config.edge_size = param("/pivot/sim_baxter/tag/edge_size");
  const TagDetector detector(detector_config);
  // The tag sits tag_offset from the centre of mass, r from the pivot.
  const double offset = param("/pivot/sim_baxter/world/tool/radius") + param("/pivot/sim_baxter/world/tool/tag_offset");

  ros::ServiceClient set_angle = nh_.serviceClient<SetToolAngle>("/pivot/sim/set_tool_angle");
  ASSERT_TRUE(set_angle.waitForExistence(ros::Duration(5.0)));
  for (double theta : {0.0, 0.6, -1.1}) {
    SetToolAngle srv;
    srv.request.angle = theta;
    ASSERT_TRUE(set_angle.call(srv) && srv.response.success);
    const sensor_msgs::Image::ConstPtr image = imageAfter(ros::Time::now() + ros::Duration(0.01));
    ASSERT_TRUE(image) << "no image after setting the angle";
    ASSERT_EQ(image->encoding, "mono8");
    ASSERT_EQ(image->width, 960u);
    ASSERT_EQ(image->height, 540u);
    const cv::Mat mono(image->height, image->width, CV_8UC1, const_cast<uint8_t*>(image->data.data()), image->step);
    const TagObservation seen = detector.detect(mono, camera);
    ASSERT_TRUE(seen.found) << "theta " << theta << ": " << seen.reason;
    EXPECT_EQ(seen.id, detector_config.id);
    // Where the tag's corners should be: tag on the tool `offset` from the pivot, its z along -pivot z.
    Eigen::Isometry3d tool_T_tag = Eigen::Isometry3d::Identity();
    tool_T_tag.translation() = Eigen::Vector3d(offset, 0.0, 0.0);
    tool_T_tag.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Isometry3d camera_T_tag = camera_T_pivot * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * tool_T_tag;
    const auto corners = tagCornerPoints(detector_config.edge_size);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = camera_T_tag * corners[k];
      const Eigen::Vector2d expected(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy);
      EXPECT_LT((seen.corners[k] - expected).norm(), 1.5) << "theta " << theta << " corner " << k;
    }
  }
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_camera"); }
