// Baxter's head as the simulated robot models it: the pan joint, moved towards a commanded angle at
// a fraction of its top speed (HeadPanCommand: target, speed_ratio, enable_pan_request) within its
// URDF limits, and the nod, a fixed-length gesture (command_head_nod) the state reports while it
// lasts (HeadState: pan, isTurning, isNodding, isPanEnabled). Like the arms, the head moves only
// while the robot is enabled. ROS-free; the node translates messages.
#pragma once

#include <string>

namespace baxter_pivoting {

struct SimHeadConfig {
  double lower = -1.3963;       ///< rad, head_pan's lower limit (baxter_description's URDF)
  double upper = 1.3963;        ///< rad
  double max_velocity = 2.0;    ///< rad/s at speed_ratio 1
  double max_acceleration = 8.0;  ///< rad/s^2
  double nod_duration = 1.0;    ///< s one nod lasts
  double start_pan = 0.0;       ///< rad
  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;
};

/// HeadPanCommand's enable_pan_request (tristate).
enum HeadPanRequest { kPanDisable = 0, kPanEnable = 1, kPanVoid = 2 };

class SimHead {
 public:
  explicit SimHead(const SimHeadConfig& config);

  /// One HeadPanCommand. Returns an empty string when taken, else why it was dropped (nothing
  /// changes then): a non-finite target, a speed_ratio outside [0, 1], an unknown request. A target
  /// beyond the joint's range is taken at the nearer limit, as the joint cannot go farther.
  std::string commandPan(double target, double speed_ratio, int enable_pan_request);
  /// command_head_nod: true starts a nod unless one is under way (the SDK re-sends it at 100 Hz
  /// until the state says nodding); false changes nothing (the SDK sends it while the nod ends).
  void commandNod(bool nod, double now);
  /// Advances by dt ending at `now`; disabled, the head holds where it is.
  void step(double dt, double now, bool enabled);

  double pan() const { return pan_; }
  double panVelocity() const { return velocity_; }
  double target() const { return target_; }
  /// Moving, or about to: a target at speed_ratio 0 leaves the head where it is, not turning.
  bool turning() const { return pan_enabled_ && (velocity_ != 0.0 || (pan_ != target_ && speed_ratio_ > 0.0)); }
  bool nodding() const { return nod_end_ >= 0.0; }
  bool panEnabled() const { return pan_enabled_; }
  const SimHeadConfig& config() const { return config_; }

 private:
  SimHeadConfig config_;
  double pan_, velocity_ = 0.0, target_, speed_ratio_ = 1.0;
  bool pan_enabled_ = true;
  bool nod_requested_ = false;
  double nod_end_ = -1.0;  ///< time the nod under way ends; < 0 when none
};

}  // namespace baxter_pivoting
