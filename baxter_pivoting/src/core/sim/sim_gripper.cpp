// Simulated electric gripper (see sim_gripper.h).
#include "baxter_pivoting/sim/sim_gripper.h"

#include "baxter_pivoting/util/validation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "baxter_pivoting/sim/flat_json.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

void require(bool ok, const std::string& what) { validation::require(ok, what, "gripper"); }

}  // namespace

void SimGripperConfig::validate() const {
  require(std::isfinite(closed_distance) && closed_distance >= 0.0, "closed_distance must be >= 0");
  require(std::isfinite(metres_per_percent) && metres_per_percent > 0.0, "metres_per_percent must be > 0");
  require(std::isfinite(max_speed) && max_speed > 0.0, "max_speed must be > 0");
  require(std::isfinite(latency) && latency >= 0.0, "latency must be >= 0");
  require(std::isfinite(calibration_time) && calibration_time >= 0.0, "calibration_time must be >= 0");
  require(std::isfinite(finger_sigma) && finger_sigma >= 0.0, "finger_sigma must be >= 0");
  require(std::isfinite(finger_offset), "finger_offset must be finite");
  require(std::isfinite(object_width) && object_width >= 0.0, "object_width must be >= 0");
  require(std::isfinite(pad_stiffness) && pad_stiffness > 0.0, "pad_stiffness must be > 0");
  require(std::isfinite(full_scale_force) && full_scale_force > 0.0, "full_scale_force must be > 0");
  require(std::isfinite(start_position) && start_position >= 0.0 && start_position <= 100.0,
          "start_position must be in [0, 100]");
}

double gripForcePercent(double force, double full_scale) {
  return 100.0 * std::clamp(force / full_scale, 0.0, 1.0);
}

SimGripper::SimGripper(const SimGripperConfig& config)
    : config_(config),
      rng_(config.seed),
      position_(config.start_position),
      target_(config.start_position),
      move_start_position_(config.start_position),
      calibrated_(config.start_calibrated) {
  config_.validate();
}

double SimGripper::randomError() const {
  // The error moves in with the fingers: a go that has not started yet still feels the old error.
  const double span = std::abs(target_ - move_start_position_);
  const double progress = span > 0.0 ? std::min(1.0, std::abs(position_ - move_start_position_) / span) : 1.0;
  return error_start_ + (error_end_ - error_start_) * progress;
}

double SimGripper::fingerDistance() const { return distanceAt(position_) + config_.finger_offset + randomError(); }

double SimGripper::padForce() const {
  return config_.pad_stiffness * std::max(0.0, config_.object_width - fingerDistance());
}

bool SimGripper::moving() const {
  return calibration_done_ >= 0.0 || position_ != target_;
}

GripperCommandResult SimGripper::handle(const GripperCommand& cmd, double now) {
  const bool identified = !cmd.sender.empty() || cmd.sequence != 0;
  if (identified && have_last_ && cmd.id == last_.id && cmd.sender == last_.sender && cmd.sequence == last_.sequence &&
      cmd.command == last_.command && cmd.args == last_.args) {
    GripperCommandResult r{GripperCommandStatus::kAccepted, ""};
    r.repeat = true;
    return r;
  }
  const GripperCommandResult r = dispatch(cmd.id, cmd.command, cmd.args, now);
  if (r.status == GripperCommandStatus::kAccepted) {
    last_ = cmd;
    have_last_ = true;
  }
  return r;
}

GripperCommandResult SimGripper::handle(std::uint32_t id, const std::string& command, const std::string& args,
                                        double now) {
  GripperCommand cmd;
  cmd.id = id;
  cmd.command = command;
  cmd.args = args;
  return handle(cmd, now);
}

GripperCommandResult SimGripper::dispatch(std::uint32_t id, const std::string& command, const std::string& args,
                                          double now) {
  if (id != config_.hardware_id)
    return {GripperCommandStatus::kIgnored, "command '" + command + "' for id " + formatNumber(id) +
                                                " ignored: this gripper's id is " + formatNumber(config_.hardware_id)};
  if (command == "no_op") return {GripperCommandStatus::kAccepted, ""};
  if (command == "calibrate") {
    if (!args.empty() && args != "{}") return {GripperCommandStatus::kRejected, "calibrate takes no arguments"};
    calibrated_ = false;
    freeze();  // calibration ends any move where the fingers are
    calibration_done_ = now + config_.calibration_time;
    return {GripperCommandStatus::kAccepted, ""};
  }
  if (command == "clear_calibration" || command == "reboot") {
    calibrated_ = false;
    calibration_done_ = -1.0;
    freeze();
    return {GripperCommandStatus::kAccepted, ""};
  }
  if (command == "reset") return {GripperCommandStatus::kAccepted, ""};
  if (command == "configure") return configure(args);
  if (command == "stop") {
    freeze();
    return {GripperCommandStatus::kAccepted, ""};
  }
  if (command == "go") return go(args, now);
  return {GripperCommandStatus::kIgnored, "command '" + command + "' is not supported by the electric gripper"};
}

void SimGripper::freeze() {
  error_start_ = error_end_ = randomError();
  target_ = position_;
  move_start_position_ = position_;
}

GripperCommandResult SimGripper::go(const std::string& args, double now) {
  if (!calibrated_) return {GripperCommandStatus::kIgnored, "go ignored: the gripper is not calibrated"};
  std::map<std::string, double> values;
  std::string error;
  if (!parseFlatJsonNumbers(args, &values, &error))
    return {GripperCommandStatus::kRejected, "go: args '" + args + "' are not valid: " + error};
  if (values.size() != 1 || !values.count("position"))
    return {GripperCommandStatus::kRejected, "go: args must be {\"position\": 0..100} (got '" + args + "')"};
  const double p = values["position"];
  if (p < 0.0 || p > 100.0)
    return {GripperCommandStatus::kRejected, "go: position " + formatNumber(p) + " is outside [0, 100]"};
  // As on the robot, a new target updates a moving gripper instead of restarting it: the SDK's
  // gripper action server re-sends go every 50 ms with a new sequence, and a latency restarted on
  // each would never let the fingers start. The latency runs from rest only; a go arriving while
  // one waits out its latency keeps that start.
  const bool under_way = position_ != target_;
  if (under_way && p == target_) return {GripperCommandStatus::kAccepted, ""};  // the same move, continued
  std::normal_distribution<double> noise(0.0, 1.0);
  error_start_ = randomError();
  error_end_ = config_.finger_sigma > 0.0 ? config_.finger_sigma * noise(rng_) : 0.0;
  move_start_position_ = position_;
  if (!under_way) move_start_time_ = now + config_.latency;
  target_ = p;
  return {GripperCommandStatus::kAccepted, ""};
}

GripperCommandResult SimGripper::configure(const std::string& args) {
  std::map<std::string, double> values;
  std::string error;
  if (!parseFlatJsonNumbers(args, &values, &error))
    return {GripperCommandStatus::kRejected, "configure: args '" + args + "' are not valid: " + error};
  for (const auto& kv : values) {
    if (kv.first != "velocity" && kv.first != "moving_force" && kv.first != "holding_force" && kv.first != "dead_zone")
      return {GripperCommandStatus::kRejected, "configure: unknown key \"" + kv.first + "\""};
    if (kv.second < 0.0 || kv.second > 100.0)
      return {GripperCommandStatus::kRejected, "configure: " + kv.first + " = " + formatNumber(kv.second) +
                                                   " is outside [0, 100]"};
  }
  if (values.count("velocity") && values["velocity"] <= 0.0)
    return {GripperCommandStatus::kRejected, "configure: velocity must be > 0"};
  // All checked: apply together, so a bad key changes nothing.
  if (values.count("velocity")) velocity_ = values["velocity"];
  if (values.count("moving_force")) moving_force_ = values["moving_force"];
  if (values.count("holding_force")) holding_force_ = values["holding_force"];
  if (values.count("dead_zone")) dead_zone_ = values["dead_zone"];
  return {GripperCommandStatus::kAccepted, ""};
}

void SimGripper::step(double now, bool enabled) {
  const double dt = stepped_ ? std::max(0.0, now - last_step_) : 0.0;
  last_step_ = now;
  stepped_ = true;
  if (!enabled) {
    // Disabled: the fingers stay; pending motion restarts from here when re-enabled.
    move_start_time_ = std::max(move_start_time_, now);
    if (calibration_done_ >= 0.0) calibration_done_ += dt;
    return;
  }
  if (calibration_done_ >= 0.0 && now >= calibration_done_) {
    calibrated_ = true;
    calibration_done_ = -1.0;
  }
  if (position_ == target_ || now < move_start_time_) return;
  const double moving_time = std::min(dt, now - move_start_time_);
  const double travel = config_.max_speed * velocity_ / 100.0 * moving_time;
  if (std::abs(target_ - position_) <= travel) {
    position_ = target_;
  } else {
    position_ += target_ > position_ ? travel : -travel;
  }
}

}  // namespace baxter_pivoting
