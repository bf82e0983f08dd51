// The simulated tag camera (see sim_baxter_camera.h).
#include "sim_baxter_camera.h"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "baxter_pivoting/ros/params.h"

namespace baxter_pivoting {

namespace {
TagRenderer makeRenderer(const TagAppearance& tag) {
  try {
    return TagRenderer(tag);
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("parameter tag: ") + e.what());
  }
}
}  // namespace

SimBaxterCamera::SimBaxterCamera(ros::NodeHandle& nh, const SimCameraConfig& config,
                                 const Eigen::Isometry3d& gripper_T_pivot, std::function<CameraSnapshot()> snapshot)
    : config_(config),
      renderer_(makeRenderer(config.tag)),
      snapshot_(std::move(snapshot)),
      it_(nh),
      rng_(config.seed) {
  camera_T_pivot_ = config_.gripper_T_camera.inverse() * gripper_T_pivot;
  // The tag lies on the tool's face towards +z of the pivot frame, its x along the tool; its z
  // (libapriltag: into the tag) therefore points along -z of the pivot frame. It is fixed on the
  // tool, tag_offset from the centre of mass: its distance from the pivot is r + tag_offset, and
  // a regrasp (r changes) moves it.
  tool_T_tag_ = Eigen::Isometry3d::Identity();
  tool_T_tag_.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (config_.noise_sigma > 0.0) {
    noise_field_.create(config_.camera.height + kNoiseMargin, config_.camera.width + kNoiseMargin, CV_16S);
    rng_.fill(noise_field_, cv::RNG::NORMAL, 0.0, config_.noise_sigma);
  }
  pub_ = it_.advertiseCamera("camera/image_raw", 1);
}

SimBaxterCamera::~SimBaxterCamera() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SimBaxterCamera::start() {
  running_ = true;
  thread_ = std::thread(&SimBaxterCamera::loop, this);
}

Eigen::Isometry3d SimBaxterCamera::cameraTTag(double theta, double radius) const {
  return camera_T_pivot_ * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(radius + config_.tag_offset, 0.0, 0.0) * tool_T_tag_;
}

cv::Mat SimBaxterCamera::renderFrame(const ToolSnapshot& s) {
  const double theta = s.theta, omega = s.omega;
  const auto bg = static_cast<unsigned char>(config_.background);
  // Motion blur: the tag sweeps omega * exposure during the exposure; average sub-frames about
  // 5 mrad apart (at most 4: each costs a full render, 4-5 ms).
  const double sweep = config_.motion_blur ? omega * config_.exposure : 0.0;
  const int n = std::min(4, std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / 0.005))));
  cv::Mat frame;
  if (n == 1) {
    frame = renderer_.render(config_.camera, cameraTTag(theta, s.radius), bg);
  } else {
    cv::Mat acc = cv::Mat::zeros(config_.camera.height, config_.camera.width, CV_32F);
    for (int k = 0; k < n; ++k) {
      const double a = theta - sweep * (1.0 - static_cast<double>(k) / (n - 1));
      cv::Mat sub;
      renderer_.render(config_.camera, cameraTTag(a, s.radius), bg).convertTo(sub, CV_32F);
      acc += sub;
    }
    acc.convertTo(frame, CV_8U, 1.0 / n);
  }
  if (config_.noise_sigma > 0.0) {
    // Drawing 0.5 M Gaussian samples costs 13 ms a frame; a window at a random offset into one
    // larger field drawn at start-up costs 1 ms and still differs from frame to frame.
    const int ox = rng_.uniform(0, kNoiseMargin), oy = rng_.uniform(0, kNoiseMargin);
    cv::Mat noisy;
    frame.convertTo(noisy, CV_16S);
    noisy += noise_field_(cv::Rect(ox, oy, frame.cols, frame.rows));
    noisy.convertTo(frame, CV_8U);  // saturates at 0 and 255
  }
  return frame;
}

void SimBaxterCamera::loop() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / config_.rate));
  auto next = clock::now();
  sensor_msgs::CameraInfo info;
  info.header.frame_id = config_.frame;
  info.width = config_.camera.width;
  info.height = config_.camera.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const double fx = config_.camera.fx, fy = config_.camera.fy, cx = config_.camera.cx, cy = config_.camera.cy;
  info.K = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  while (running_ && ros::ok()) {
    next += period;
    std::this_thread::sleep_until(next);
    if (clock::now() - next > 10 * period) next = clock::now();  // fell far behind: do not burst
    if (pub_.getNumSubscribers() == 0) continue;                 // nobody looks: save the CPU
    const CameraSnapshot s = snapshot_();
    const ros::Time stamp = s.stamp;
    cv_bridge::CvImage image;
    image.header.stamp = stamp;
    image.header.frame_id = config_.frame;
    image.encoding = sensor_msgs::image_encodings::MONO8;
    try {
      image.image = renderFrame(s.tool);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(5.0, "sim_baxter camera: rendering failed: %s", e.what());
      continue;
    }
    info.header.stamp = stamp;
    pub_.publish(*image.toImageMsg(), info);
  }
}

}  // namespace baxter_pivoting
