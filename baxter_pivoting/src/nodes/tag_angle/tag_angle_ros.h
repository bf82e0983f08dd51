// The tag_angle node's wrapper: the tool's angle from an AprilTag on it, through tf2 into the
// pivot frame.
//
// A thin translator around the core (tag_detector.h, tag_geometry.h): camera frames in (an
// image_transport CameraSubscriber on camera/image_raw + camera/camera_info), ToolAngle out
// (tool_angle), the measured tag pose (tag_pose, tf camera -> tool_tag) and tool frame (tf pivot ->
// tool) for rviz, and the measure_angle service that waits for a still tool. See
// docs/tag_angle.md.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <geometry_msgs/TransformStamped.h>
#include <image_transport/image_transport.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "baxter_pivoting/MeasureAngle.h"
#include "baxter_pivoting/ToolAngle.h"
#include "baxter_pivoting/tag/grasp_offset.h"
#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_geometry.h"
#include "tag_angle_config.h"
#include "tag_angle_reconfigure.h"

namespace baxter_pivoting {

class TagAngleRos {
 public:
  TagAngleRos(ros::NodeHandle nh, ros::NodeHandle pnh, const TagAngleNodeConfig& config);
  ~TagAngleRos();

 private:
  /// What became of the latest frame (the reason measure_angle gives when it cannot answer).
  enum class FrameStatus { kMeasured, kBadCameraInfo, kBadImage, kNoTransform, kNotDetected, kRejected, kImplausibleJump };

  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr&);
  void checkCamera(const ros::WallTimerEvent&);
  bool infoMissing() const;
  void onFrame(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info);
  /// Runs detection and geometry on one frame and fills `out`; returns what became of it.
  FrameStatus measureFrame(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfo& info, ToolAngle* out,
                           std::string* reason);
  void publishPoses(const std_msgs::Header& header, const Eigen::Isometry3d& camera_T_tag, double angle);
  bool onMeasure(MeasureAngle::Request& req, MeasureAngle::Response& res);
  /// The grasp offset from the still window's tag places (called with mutex_ held).
  void fillGrasp(MeasureAngle::Response& res) const;
  /// Why measure_angle could not answer within `timeout` (called with mutex_ held).
  std::string failureReason(bool frames_arrived, double timeout) const;
  /// What dynamic_reconfigure changed since the last request, in force from this one (a new
  /// stillness restarts the window); called at a measure_angle request's start.
  void applyReconfigured();

  ros::NodeHandle nh_;
  const TagAngleNodeConfig config_;  ///< as loaded; the tunable ones in force are below

  std::mutex mutex_;  // guards everything below it that both threads touch
  /// Each frame detects with the one in force when it arrived (replaced by applyReconfigured).
  std::shared_ptr<const TagDetector> detector_;
  StillnessConfig stillness_;  ///< tracker_'s
  AngleTracker tracker_;
  uint64_t frames_ = 0;
  ros::Time last_stamp_;
  FrameStatus last_status_ = FrameStatus::kNotDetected;
  std::string last_reason_;
  bool last_stationary_ = false;
  double depth_sensitivity_ = 0.0;  // of the latest measured frame (tag/grasp_offset.h)
  ros::WallTime last_info_;
  std::atomic<bool> trim_pending_{false};  // an oversized frame was refused: release its memory

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  image_transport::ImageTransport it_;
  image_transport::CameraSubscriber camera_sub_;
  ros::Subscriber info_watch_;
  ros::Publisher angle_pub_, pose_pub_;
  ros::CallbackQueue service_queue_;
  ros::ServiceServer measure_srv_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;
  ros::WallTimer health_timer_;
  TagAngleReconfigure reconfigure_;
};

}  // namespace baxter_pivoting
