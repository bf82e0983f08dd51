// The tag_angle node's wrapper (see tag_angle_ros.h).
#include "tag_angle_ros.h"
#include "baxter_pivoting/util/format.h"

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/PoseStamped.h>
#include <tf2_eigen/tf2_eigen.h>

#include <malloc.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace baxter_pivoting {
namespace {

// Throttle period of the warnings about a missing camera_info, transform or tag (s).
constexpr double kWarnPeriod = 5.0;
// How often measure_angle looks at the latest frame while it waits (s, wall clock).
constexpr double kMeasurePoll = 0.01;

/// The camera_info's calibration, or an explanation why it cannot be used.
std::optional<CameraIntrinsics> intrinsicsFrom(const sensor_msgs::CameraInfo& info, std::string* why) {
  CameraIntrinsics c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.fx = info.K[0];
  c.fy = info.K[4];
  c.cx = info.K[2];
  c.cy = info.K[5];
  bool any_distortion = false;
  for (double d : info.D) any_distortion = any_distortion || d != 0.0;
  if (any_distortion) {
    if (info.distortion_model != "plumb_bob" && info.distortion_model != "rational_polynomial") {
      *why = "distortion model '" + info.distortion_model + "' is not supported (plumb_bob, rational_polynomial)";
      return std::nullopt;
    }
    c.distortion.assign(info.D.begin(), info.D.end());
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    *why = std::string("uncalibrated or invalid: ") + e.what();
    return std::nullopt;
  }
  return c;
}

}  // namespace

TagAngleRos::TagAngleRos(ros::NodeHandle nh, ros::NodeHandle pnh, const TagAngleNodeConfig& config)
    : nh_(nh),
      config_(config),
      detector_(std::make_shared<const TagDetector>(config.detector)),
      stillness_(config.stillness),
      tracker_(config.stillness),
      tf_listener_(tf_buffer_),
      it_(nh),
      reconfigure_(pnh, config) {
  angle_pub_ = nh_.advertise<ToolAngle>("tool_angle", 10);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("tag_pose", 10);
  camera_sub_ = it_.subscribeCamera("camera/image_raw", 2, &TagAngleRos::onFrame, this);
  // Watched separately only to say which half of the camera is missing.
  info_watch_ = nh_.subscribe("camera/camera_info", 1, &TagAngleRos::onCameraInfo, this);
  // measure_angle blocks while it waits: it gets its own queue and thread so frames keep flowing.
  ros::AdvertiseServiceOptions ops = ros::AdvertiseServiceOptions::create<MeasureAngle>(
      "measure_angle",
      [this](MeasureAngle::Request& req, MeasureAngle::Response& res) { return onMeasure(req, res); },
      ros::VoidPtr(), &service_queue_);
  measure_srv_ = nh_.advertiseService(ops);
  service_spinner_.reset(new ros::AsyncSpinner(1, &service_queue_));
  service_spinner_->start();
  health_timer_ = pnh.createWallTimer(ros::WallDuration(1.0), &TagAngleRos::checkCamera, this);
  ROS_INFO("tag_angle: %s id %d (%.4f m) on %s, angle in frame '%s'", config_.detector.family.c_str(),
           config_.detector.id, config_.detector.edge_size, camera_sub_.getTopic().c_str(), config_.pivot_frame.c_str());
}

TagAngleRos::~TagAngleRos() {
  if (service_spinner_) service_spinner_->stop();
}

void TagAngleRos::onCameraInfo(const sensor_msgs::CameraInfoConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_info_ = ros::WallTime::now();
}

void TagAngleRos::checkCamera(const ros::WallTimerEvent&) {
  // An oversized frame's buffers, freed by now, go back to the system instead of staying in the
  // heap for the node's lifetime.
  if (trim_pending_.exchange(false)) malloc_trim(0);
  std::lock_guard<std::mutex> lock(mutex_);
  if (camera_sub_.getNumPublishers() > 0 && infoMissing())
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: images on %s but no camera_info on %s: cannot measure",
                      camera_sub_.getTopic().c_str(), camera_sub_.getInfoTopic().c_str());
}

bool TagAngleRos::infoMissing() const {
  return last_info_.isZero() || (ros::WallTime::now() - last_info_).toSec() > config_.camera_info_timeout;
}

void TagAngleRos::onFrame(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info) {
  const bool oversized =
      static_cast<std::uint64_t>(image->width) * image->height > static_cast<std::uint64_t>(config_.max_image_pixels);
  ToolAngle out;
  out.header = image->header;
  out.angle = std::numeric_limits<double>::quiet_NaN();
  out.detected = false;
  out.stationary = false;
  out.tag_id = -1;
  out.tag_distance = std::numeric_limits<double>::quiet_NaN();
  std::string reason;
  const FrameStatus status = measureFrame(image, *info, &out, &reason);

  std::lock_guard<std::mutex> lock(mutex_);
  // A frame without a trusted angle restarts the stillness window (a flagged jump was already
  // judged by the tracker itself).
  if (status != FrameStatus::kMeasured && status != FrameStatus::kImplausibleJump)
    tracker_.add(image->header.stamp.toSec(), std::nullopt);
  out.spread = tracker_.spread();
  ++frames_;
  last_stamp_ = image->header.stamp;
  last_status_ = status;
  last_reason_ = reason;
  last_stationary_ = out.stationary;
  angle_pub_.publish(out);
  if (oversized) trim_pending_ = true;  // the frame is freed after this callback returns
}

TagAngleRos::FrameStatus TagAngleRos::measureFrame(const sensor_msgs::ImageConstPtr& image,
                                                  const sensor_msgs::CameraInfo& info, ToolAngle* out,
                                                  std::string* reason) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(image->width) * image->height;
  if (pixels > static_cast<std::uint64_t>(config_.max_image_pixels)) {
    // Refused before conversion or detection: nothing the size of the frame is allocated here.
    *reason = "image " + formatNumber(image->width) + "x" + formatNumber(image->height) + " (" +
              formatNumber(pixels) + " pixels) exceeds max_image_pixels " + formatNumber(config_.max_image_pixels) +
              ": frame refused";
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kBadImage;
  }
  std::string why;
  const std::optional<CameraIntrinsics> camera = intrinsicsFrom(info, &why);
  if (!camera) {
    *reason = "camera_info on " + camera_sub_.getInfoTopic() + " " + why;
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kBadCameraInfo;
  }
  if (image->width != info.width || image->height != info.height) {
    *reason = "image " + formatNumber(image->width) + "x" + formatNumber(image->height) + " differs from camera_info " +
              formatNumber(info.width) + "x" + formatNumber(info.height);
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kBadCameraInfo;
  }
  cv_bridge::CvImageConstPtr mono;
  try {
    mono = cv_bridge::toCvShare(image, "mono8");
  } catch (const cv_bridge::Exception& e) {
    *reason = "image encoding '" + image->encoding + "' cannot be converted to mono8: " + e.what();
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kBadImage;
  }

  // The camera in the pivot frame at the image's stamp, looked up whatever the tag does so that
  // a missing transform is reported as such.
  Eigen::Isometry3d pivot_T_camera;
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
        config_.pivot_frame, image->header.frame_id, image->header.stamp, ros::Duration(config_.transform_timeout));
    pivot_T_camera = tf2::transformToEigen(t);
  } catch (const tf2::TransformException& e) {
    *reason = "no transform from '" + image->header.frame_id + "' to '" + config_.pivot_frame + "': " + e.what();
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kNoTransform;
  }

  std::shared_ptr<const TagDetector> detector;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    detector = detector_;
  }
  const TagObservation obs = detector->detect(mono->image, *camera);
  if (!obs.found) {
    *reason = obs.reason;
    ROS_DEBUG_THROTTLE(1.0, "tag_angle: %s", reason->c_str());
    return FrameStatus::kNotDetected;
  }
  std::vector<Eigen::Isometry3d> poses;
  for (const TagPoseHypothesis& h : obs.poses) poses.push_back(h.camera_T_tag);

  std::lock_guard<std::mutex> lock(mutex_);
  const ToolAngleEstimate estimate = toolAngleFromTag(poses, pivot_T_camera, config_.geometry, tracker_.lastAngle());
  if (!estimate.valid) {
    *reason = estimate.reason;
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kRejected;
  }
  if (tracker_.add(image->header.stamp.toSec(), estimate.angle, estimate.tag_distance) ==
      SampleVerdict::kImplausibleJump) {
    *reason = "angle " + formatNumber(estimate.angle) + " jumped more than " +
              formatNumber(stillness_.jump_threshold) + " rad from the still tool's " +
              formatNumber(tracker_.median().value_or(NAN)) + ": frame ignored";
    ROS_WARN_THROTTLE(kWarnPeriod, "tag_angle: %s", reason->c_str());
    return FrameStatus::kImplausibleJump;
  }
  out->detected = true;
  out->angle = estimate.angle;
  out->stationary = tracker_.stationary();
  out->tag_id = obs.id;
  out->tag_distance = estimate.tag_distance;
  depth_sensitivity_ = estimate.depth_sensitivity;
  publishPoses(image->header, poses[estimate.hypothesis], estimate.angle);
  return FrameStatus::kMeasured;
}

void TagAngleRos::publishPoses(const std_msgs::Header& header, const Eigen::Isometry3d& camera_T_tag, double angle) {
  geometry_msgs::PoseStamped pose;
  pose.header = header;
  pose.pose = tf2::toMsg(camera_T_tag);
  pose_pub_.publish(pose);
  geometry_msgs::TransformStamped tag = tf2::eigenToTransform(camera_T_tag);
  tag.header = header;
  tag.child_frame_id = config_.tag_frame;
  geometry_msgs::TransformStamped tool;
  tool.header.stamp = header.stamp;
  tool.header.frame_id = config_.pivot_frame;
  tool.child_frame_id = config_.tool_frame;
  tool.transform.rotation.z = std::sin(angle / 2.0);
  tool.transform.rotation.w = std::cos(angle / 2.0);
  tf_broadcaster_.sendTransform(std::vector<geometry_msgs::TransformStamped>{tag, tool});
}

bool TagAngleRos::onMeasure(MeasureAngle::Request& req, MeasureAngle::Response& res) {
  res.success = false;
  res.angle = std::numeric_limits<double>::quiet_NaN();
  res.spread = 0.0;
  res.samples = 0;
  res.tag_distance = res.grasp_radius = std::numeric_limits<double>::quiet_NaN();
  res.grasp_measured = false;
  res.grasp_radius_sigma = 0.0;
  if (!std::isfinite(req.timeout) || req.timeout < 0.0) {
    res.message = "timeout must be >= 0 s (0 = the configured " + formatNumber(config_.measure_timeout) + " s)";
    return true;
  }
  applyReconfigured();
  const double timeout = req.timeout > 0.0 ? req.timeout : config_.measure_timeout;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  const ros::Time requested = ros::Time::now();
  uint64_t start_frame;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start_frame = frames_;
  }
  // Answer only from a frame taken after the request (by its stamp), so neither a camera that
  // has since stopped nor a frame still in flight from before a change answers for the tool.
  while (ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (frames_ > start_frame && last_stamp_ >= requested && last_status_ == FrameStatus::kMeasured &&
          last_stationary_) {
        res.success = true;
        res.angle = *tracker_.median();
        res.spread = tracker_.spread();
        res.samples = static_cast<uint32_t>(tracker_.size());
        res.message = "still";
        fillGrasp(res);
        return true;
      }
      if (ros::WallTime::now() >= deadline) {
        res.message = failureReason(frames_ > start_frame, timeout);
        return true;
      }
    }
    ros::WallDuration(kMeasurePoll).sleep();
  }
  res.message = "shutting down";
  return true;
}

void TagAngleRos::fillGrasp(MeasureAngle::Response& res) const {
  TagDistanceWindow window;
  if (const auto stats = tracker_.distanceStats()) {
    window.median = stats->median;
    window.stddev = stats->stddev;
    window.count = stats->count;
  }
  window.depth_sensitivity = depth_sensitivity_;
  const GraspOffsetReading g = graspOffsetFromTag(window, config_.grasp);
  res.tag_distance = g.tag_distance;
  res.grasp_measured = g.measured;
  res.grasp_radius = g.radius;
  res.grasp_radius_sigma = g.sigma;
  res.grasp_message = g.message;
}

std::string TagAngleRos::failureReason(bool frames_arrived, double timeout) const {
  const std::string waited = " within " + formatNumber(timeout) + " s";
  if (!frames_arrived) {
    if (camera_sub_.getNumPublishers() == 0) return "no camera: nothing publishes " + camera_sub_.getTopic();
    if (infoMissing()) return "no camera_info on " + camera_sub_.getInfoTopic() + waited;
    return "no camera: no synchronised image and camera_info" + waited;
  }
  switch (last_status_) {
    case FrameStatus::kBadCameraInfo:
    case FrameStatus::kBadImage:
      return "camera unusable: " + last_reason_;
    case FrameStatus::kNoTransform:
      return "no transform: " + last_reason_;
    case FrameStatus::kNotDetected:
      return "tag not seen: " + last_reason_;
    case FrameStatus::kRejected:
      return "tag rejected: " + last_reason_;
    case FrameStatus::kImplausibleJump:
    case FrameStatus::kMeasured:
      break;
  }
  return "tool never still" + waited + ": spread " + formatNumber(tracker_.spread()) + " rad over " +
         formatNumber(tracker_.size()) + " samples (threshold " + formatNumber(stillness_.threshold) +
         " rad over " + formatNumber(stillness_.window) + " s, at least " + formatNumber(stillness_.min_samples) +
         " frames)";
}

void TagAngleRos::applyReconfigured() {
  const TagAngleChange change = reconfigure_.take();
  std::shared_ptr<const TagDetector> detector;
  if (change.decimation) {
    TagDetectorConfig d = config_.detector;
    d.decimation = *change.decimation;
    detector = std::make_shared<const TagDetector>(d);  // the frame in flight keeps the one it has
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (detector) {
    detector_ = detector;
    ROS_INFO("tag_angle: applied detector/decimation %s", formatNumber(detector_->config().decimation).c_str());
  }
  if (change.stillness) {
    stillness_ = *change.stillness;
    tracker_ = AngleTracker(stillness_);
    ROS_INFO("tag_angle: applied stillness threshold %s rad, window %s s, min_samples %s, jump_threshold %s rad, "
             "place_jump %s m (the window restarts)",
             formatNumber(stillness_.threshold).c_str(), formatNumber(stillness_.window).c_str(),
             formatNumber(stillness_.min_samples).c_str(), formatNumber(stillness_.jump_threshold).c_str(),
             formatNumber(stillness_.place_jump).c_str());
  }
}

}  // namespace baxter_pivoting
