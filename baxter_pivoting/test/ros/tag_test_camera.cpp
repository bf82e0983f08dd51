// A stand-in camera for tag_angle's rostests: renders the tool's tag with the core TagRenderer
// (as the simulator's camera does) and publishes camera/image_raw + camera/camera_info, the static
// camera pose in tf and the ground truth sim/true_angle, like the simulated Baxter.
//
// The tool turns towards the angle last sent on ~target_angle (std_msgs/Float64) at ~speed rad/s;
// ~tag_visible (std_msgs/Bool) false moves the tag out of the view. ~publish_tf / ~publish_info
// false leave out the camera transform / camera_info to exercise tag_angle's failure reports.
#include <ros/ros.h>

#include <geometry_msgs/TransformStamped.h>
#include <image_transport/image_transport.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <opencv2/core.hpp>

#include "baxter_pivoting/tag/tag_renderer.h"

namespace {

using baxter_pivoting::PinholeCamera;
using baxter_pivoting::TagAppearance;
using baxter_pivoting::TagRenderer;

template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& name, const T& fallback) {
  T v;
  return pnh.getParam(name, v) ? v : fallback;
}

class TagTestCamera {
 public:
  explicit TagTestCamera(ros::NodeHandle nh, ros::NodeHandle pnh)
      : it_(nh), renderer_(appearance(pnh)) {
    camera_.width = param(pnh, "width", 960);
    camera_.height = param(pnh, "height", 540);
    camera_.fx = param(pnh, "fx", 540.0);
    camera_.fy = param(pnh, "fy", 540.0);
    camera_.cx = param(pnh, "cx", (camera_.width - 1) / 2.0);
    camera_.cy = param(pnh, "cy", (camera_.height - 1) / 2.0);
    frame_id_ = param<std::string>(pnh, "frame_id", "pivot_camera");
    pivot_frame_ = param<std::string>(pnh, "pivot_frame", "pivot");
    speed_ = param(pnh, "speed", 1.0);
    noise_ = param(pnh, "noise", 1.0);
    tag_radius_ = param(pnh, "tag_radius", 0.06);
    angle_ = target_ = param(pnh, "initial_angle", 0.0);
    publish_info_ = param(pnh, "publish_info", true);

    // The camera 0.35 m above the pivot plane (+z), looking down the pivot axis, rolled a little.
    pivot_T_camera_ = Eigen::Isometry3d::Identity();
    pivot_T_camera_.translation() << param(pnh, "camera_x", 0.04), param(pnh, "camera_y", 0.03),
        param(pnh, "camera_z", 0.35);
    pivot_T_camera_.linear() = (Eigen::AngleAxisd(param(pnh, "camera_yaw", -0.3), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    if (param(pnh, "publish_tf", true)) {
      geometry_msgs::TransformStamped t = tf2::eigenToTransform(pivot_T_camera_);
      t.header.stamp = ros::Time::now();
      t.header.frame_id = pivot_frame_;
      t.child_frame_id = frame_id_;
      static_tf_.sendTransform(t);
    }
    image_pub_ = it_.advertise("camera/image_raw", 1);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 1);
    truth_pub_ = nh.advertise<std_msgs::Float64>("sim/true_angle", 10);
    target_sub_ = pnh.subscribe("target_angle", 10, &TagTestCamera::onTarget, this);
    visible_sub_ = pnh.subscribe("tag_visible", 10, &TagTestCamera::onVisible, this);
    const double rate = param(pnh, "rate", 15.0);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &TagTestCamera::onTimer, this);
  }

 private:
  static TagAppearance appearance(const ros::NodeHandle& pnh) {
    TagAppearance a;
    a.family = param<std::string>(pnh, "tag_family", "tag36h11");
    a.id = param(pnh, "tag_id", 0);
    a.edge_size = param(pnh, "tag_edge_size", 0.03);
    return a;
  }

  void onTarget(const std_msgs::Float64ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    target_ = msg->data;
  }
  void onVisible(const std_msgs::BoolConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    visible_ = msg->data;
  }

  void onTimer(const ros::TimerEvent& event) {
    double angle;
    bool visible;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const double dt = last_.isZero() ? 0.0 : (event.current_real - last_).toSec();
      last_ = event.current_real;
      const double step = std::clamp(target_ - angle_, -speed_ * dt, speed_ * dt);
      angle_ += step;
      angle = angle_;
      visible = visible_;
    }
    // The tag on the tool's +z face at tag_radius along the tool (its z into the tool = -z).
    Eigen::Isometry3d pivot_T_tag = Eigen::Isometry3d::Identity();
    pivot_T_tag.linear() = (Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                               .toRotationMatrix();
    pivot_T_tag.translation() = pivot_T_tag.linear() * Eigen::Vector3d(tag_radius_, 0.0, 0.0);
    pivot_T_tag.translation().z() = 0.004;
    if (!visible) pivot_T_tag.translation().x() += 1.0;  // a metre aside: out of the view

    cv::Mat image = renderer_.render(camera_, pivot_T_camera_.inverse() * pivot_T_tag);
    if (noise_ > 0.0) {
      cv::Mat n(image.size(), CV_16SC1);
      cv::randn(n, 0.0, noise_);
      cv::Mat noisy;
      image.convertTo(noisy, CV_16SC1);
      noisy += n;
      noisy.convertTo(image, CV_8UC1);  // saturating
    }

    const ros::Time stamp = ros::Time::now();
    sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
    msg->header.stamp = stamp;
    msg->header.frame_id = frame_id_;
    msg->height = image.rows;
    msg->width = image.cols;
    msg->encoding = sensor_msgs::image_encodings::MONO8;
    msg->step = image.cols;
    msg->data.assign(image.datastart, image.dataend);
    image_pub_.publish(msg);
    if (publish_info_) {
      sensor_msgs::CameraInfo info;
      info.header = msg->header;
      info.width = camera_.width;
      info.height = camera_.height;
      info.distortion_model = "plumb_bob";
      info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
      info.K = {camera_.fx, 0.0, camera_.cx, 0.0, camera_.fy, camera_.cy, 0.0, 0.0, 1.0};
      info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
      info.P = {camera_.fx, 0.0, camera_.cx, 0.0, 0.0, camera_.fy, camera_.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
      info_pub_.publish(info);
    }
    std_msgs::Float64 truth;
    truth.data = angle;
    truth_pub_.publish(truth);
  }

  image_transport::ImageTransport it_;
  image_transport::Publisher image_pub_;
  ros::Publisher info_pub_, truth_pub_;
  ros::Subscriber target_sub_, visible_sub_;
  ros::Timer timer_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  TagRenderer renderer_;
  PinholeCamera camera_;
  Eigen::Isometry3d pivot_T_camera_;
  std::string frame_id_, pivot_frame_;
  double speed_ = 1.0, noise_ = 1.0, tag_radius_ = 0.06;
  bool publish_info_ = true;

  std::mutex mutex_;
  double angle_ = 0.0, target_ = 0.0;
  bool visible_ = true;
  ros::Time last_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "tag_test_camera");
  ros::NodeHandle nh, pnh("~");
  try {
    TagTestCamera camera(nh, pnh);
    ros::spin();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("tag_test_camera: %s", e.what());
    return 1;
  }
  return 0;
}
