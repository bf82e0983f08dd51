// Baxter's electric gripper as the simulated robot models it: the EndEffectorCommand protocol
// (id check, calibrate before go, configure, stop, a repeated (sender, sequence) taken as the same
// command, the echo of the last command handled), finite finger speed after a command latency,
// and the finger distance the tool actually feels, which carries a systematic offset (the error the
// paper's Sec. III-D absorbs into xi) and an actuation error drawn once per `go` (the gripper's
// repeatability). A `go` to a new target while the fingers move continues the motion towards it
// without a new latency, as the robot updates a moving gripper; the latency applies from rest.
// ROS-free; the node translates messages.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace baxter_pivoting {

struct SimGripperConfig {
  std::uint32_t hardware_id = 65538;   ///< electric gripper id, as on the robot and in Rethink's emulator
  double closed_distance = 0.016;      ///< m, finger separation at 0 %
  double metres_per_percent = 0.0004167;
  double max_speed = 200.0;            ///< %/s at configure velocity 100 (baxter_interface's 50 halves it)
  double latency = 0.05;               ///< s from a command to the start of finger motion
  double calibration_time = 1.0;       ///< s a calibrate takes
  double finger_sigma = 0.0005;        ///< m, standard deviation of the finger-distance error per go
  double finger_offset = 0.0;          ///< m, systematic error added to every commanded distance
  double object_width = 0.0189;        ///< m, separation below which the fingers squeeze the object (gripping)
  double pad_stiffness = 10000.0;      ///< N/m, the compliant pads' squeeze force per metre below object_width
  double full_scale_force = 35.0;      ///< N, the grip force that reads 100 % (EndEffectorState.force)
  bool start_calibrated = false;
  double start_position = 0.0;         ///< %
  unsigned seed = 1;

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;
};

/// How a command was taken: kIgnored is what the robot does silently (wrong id, not calibrated,
/// unsupported command; the node warns), kRejected is malformed input (the node logs an error).
enum class GripperCommandStatus { kAccepted, kIgnored, kRejected };
struct GripperCommandResult {
  GripperCommandStatus status;
  std::string message;
  bool repeat = false;  ///< a copy of the last accepted command: acknowledged, nothing restarted
};

/// One EndEffectorCommand's fields.
struct GripperCommand {
  std::uint32_t id = 0;
  std::string command, args;
  std::string sender;          ///< optional; echoed back once handled
  std::uint32_t sequence = 0;  ///< optional; echoed back once handled
};

/// EndEffectorState.force for a grip force (N): percent of full_scale (N), 0..100, saturating.
double gripForcePercent(double force, double full_scale);

class SimGripper {
 public:
  explicit SimGripper(const SimGripperConfig& config);

  /// One EndEffectorCommand received at time `now` (s, monotonic). Baxter's SDK re-sends the
  /// identical message (same sender and sequence) at up to 100 Hz while a blocking call waits: a
  /// copy of the last accepted command (same sender, sequence, command and args, with a sender or a
  /// sequence set) is acknowledged without restarting calibration, the latency or the motion.
  GripperCommandResult handle(const GripperCommand& cmd, double now);
  /// The same without sender and sequence: never a repeat.
  GripperCommandResult handle(std::uint32_t id, const std::string& command, const std::string& args, double now);
  /// Advances the fingers to time `now`; nothing moves while `enabled` is false.
  void step(double now, bool enabled);

  double position() const { return position_; }        ///< % (0 closed, 100 open), what the state reports
  double target() const { return target_; }            ///< %
  double nominalDistance() const { return distanceAt(position_); }  ///< m, from the reported position
  /// m, the true separation the tool feels: nominalDistance() + finger_offset + the per-go error.
  double fingerDistance() const;
  bool calibrated() const { return calibrated_; }
  bool moving() const;
  bool ready() const { return !moving(); }
  /// Squeezing the object: the fingers are narrower than it and not opening. An accepted opening
  /// go clears it at once (baxter_interface's open(block=True) would otherwise succeed at once).
  bool gripping() const { return position_ >= target_ && fingerDistance() < config_.object_width; }
  /// N, what the compliant pads press on the object: pad_stiffness times the squeeze below
  /// object_width of the true separation (fingerDistance()), 0 wider. The fingers are position
  /// servoed: the force never moves them.
  double padForce() const;
  double velocity() const { return velocity_; }        ///< configure parameters, %
  double movingForce() const { return moving_force_; }
  double holdingForce() const { return holding_force_; }
  double deadZone() const { return dead_zone_; }
  std::uint32_t id() const { return config_.hardware_id; }
  /// The echo of the last accepted command (EndEffectorState.command, command_sender, command_sequence).
  const std::string& lastCommand() const { return last_.command; }
  const std::string& lastSender() const { return last_.sender; }
  std::uint32_t lastSequence() const { return last_.sequence; }
  const SimGripperConfig& config() const { return config_; }

 private:
  double distanceAt(double percent) const { return config_.closed_distance + percent * config_.metres_per_percent; }
  /// The per-go error of the moment, blended over the move (finger_offset not included).
  double randomError() const;
  GripperCommandResult dispatch(std::uint32_t id, const std::string& command, const std::string& args, double now);
  GripperCommandResult go(const std::string& args, double now);
  GripperCommandResult configure(const std::string& args);
  /// Stops any move where the fingers are now, keeping the current finger error.
  void freeze();

  SimGripperConfig config_;
  std::mt19937 rng_;
  double position_, target_;
  double move_start_time_ = 0.0;   ///< motion begins after the latency
  double move_start_position_;
  double error_start_ = 0.0, error_end_ = 0.0;  ///< finger error, blended over the move
  bool calibrated_;
  double calibration_done_ = -1.0;  ///< time calibration ends, < 0 when not calibrating
  double velocity_ = 50.0, moving_force_ = 40.0, holding_force_ = 30.0, dead_zone_ = 5.0;
  double last_step_ = 0.0;
  bool stepped_ = false;
  GripperCommand last_;  ///< the last accepted command
  bool have_last_ = false;
};

}  // namespace baxter_pivoting
