// The simulated tag camera: a pinhole camera riding with the gripper that renders the AprilTag on
// the simulated tool at its true angle (core TagRenderer), with optional pixel noise and motion
// blur, published through image_transport at its own rate on its own thread so that rendering
// never delays the physics loop.
#pragma once

#include <image_transport/image_transport.h>
#include <ros/ros.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "baxter_pivoting/sim/sim_world.h"
#include "baxter_pivoting/tag/tag_renderer.h"
#include "sim_baxter_settings.h"

namespace baxter_pivoting {

/// The tool's true state at the moment of a frame, and when the physics had it: a frame is stamped
/// with its state's time, as a camera stamps its exposure, not with the time it was rendered (a
/// thread descheduled between the two would stamp a later state earlier).
struct CameraSnapshot {
  ToolSnapshot tool;
  ros::Time stamp;
};

/// Renders what SimCameraConfig (sim_baxter_settings.h, camera/* and tag/*) describes.
class SimBaxterCamera {
 public:
  SimBaxterCamera(ros::NodeHandle& nh, const SimCameraConfig& config, const Eigen::Isometry3d& gripper_T_pivot,
                  std::function<CameraSnapshot()> snapshot);
  ~SimBaxterCamera();
  void start();

  /// camera_T_tag for the tool at angle theta with its centre of mass `radius` m along it from the
  /// pivot (exposed for tests of the geometry).
  Eigen::Isometry3d cameraTTag(double theta, double radius) const;
  /// One frame (mono8) of the tool in state `s` (its angle, rate and r).
  cv::Mat renderFrame(const ToolSnapshot& s);

 private:
  void loop();

  SimCameraConfig config_;
  Eigen::Isometry3d camera_T_pivot_;
  Eigen::Isometry3d tool_T_tag_;  ///< its rotation; the place along the tool follows r
  TagRenderer renderer_;
  std::function<CameraSnapshot()> snapshot_;
  image_transport::ImageTransport it_;
  image_transport::CameraPublisher pub_;
  cv::RNG rng_;
  static constexpr int kNoiseMargin = 64;  ///< px of random offset into the noise field
  cv::Mat noise_field_;                    ///< CV_16S Gaussian noise, (height + margin) x (width + margin)
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace baxter_pivoting
