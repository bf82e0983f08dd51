#include "baxter_pivoting/execution/arm_motions.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {
Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<double> stdVec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

Eigen::VectorXd trackingVelocity(const Eigen::VectorXd& q_ref, const Eigen::VectorXd& v_ref, const Eigen::VectorXd& q) {
  return v_ref + (kTrackingGain * (q_ref - q)).cwiseMax(-kMaxTrackingPull).cwiseMin(kMaxTrackingPull);
}

ArmMotions::ArmMotions(ArmPort& port, ArmMotionSettings settings) : port_(port), settings_(std::move(settings)) {}

void ArmMotions::follow(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
                        const std::string& what, const OnCycle& on_cycle) {
  const bool settle = hand_over >= move.duration();
  CommandCycle cycle(port_, 1.0 / (velocity ? settings_.command_rate : settings_.position_rate));
  const double start = port_.clock();
  while (true) {
    port_.check();
    const double t = port_.clock() - start;
    const JointReading now = port_.joints();
    const double error = (now.position - to).cwiseAbs().maxCoeff();
    if (on_cycle) on_cycle(now, t);
    const bool settled = error < settings_.arrived_tolerance && now.velocity.cwiseAbs().maxCoeff() < kSettledSpeed;
    if (t >= hand_over && (!settle || settled)) break;
    if (t > settings_.max_duration)
      throw SessionAborted{"the arm did not reach " + what + " within " + formatNumber(settings_.max_duration) +
                           " s (largest joint error " + formatNumber(error) + " rad)"};
    // Position mode gets the trajectory's next waypoint (the last is the target itself), velocity
    // mode its velocity and a pull towards it.
    const double on_move = std::min(t, move.duration());
    if (velocity)
      port_.commandVelocities(trackingVelocity(vec(move.at(on_move)), vec(move.velocityAt(on_move)), now.position));
    else
      port_.commandPositions(vec(move.at(on_move)));
    cycle.sleep();
  }
}

void ArmMotions::moveTo(const Eigen::VectorXd& to, const std::vector<double>& max_velocities, double max_acceleration,
                        const std::string& what, const OnCycle& on_cycle) {
  port_.setPositionSpeedRatio(settings_.position_speed_ratio);
  const Eigen::VectorXd q0 = port_.joints().position;
  const JointMove move(stdVec(q0), stdVec(to), max_velocities, max_acceleration);
  if (move.duration() > settings_.max_duration)
    throw SessionAborted{"the move to " + what + " would take " + formatNumber(move.duration()) +
                         " s, more than timeouts/reset"};
  follow(move, move.duration(), to, settings_.velocity_mode, what, on_cycle);
  port_.commandPositions(to);
}

void ArmMotions::holdFor(const Eigen::VectorXd& hold, double seconds) {
  const double until = port_.clock() + std::max(0.0, seconds);
  CommandCycle cycle(port_, 1.0 / settings_.command_rate);
  // Position mode never times out on Baxter; resending at 20 Hz keeps a late subscriber informed.
  const long resend = std::max(1L, static_cast<long>(settings_.command_rate / 20.0));
  for (long k = 0; port_.clock() < until; ++k) {
    port_.check();
    if (k % resend == 0) port_.commandPositions(hold);
    cycle.sleep(until);
  }
}

void ArmMotions::grip() {
  const double from = port_.fingerDistance();
  const double to = settings_.gripper.distanceFromPercent(settings_.grip_percent);
  port_.gripperGo(settings_.grip_percent);
  // The fingers stop on the tool (not at the commanded percent), so wait the travel time.
  holdFor(port_.joints().position, settings_.gripper_timing.travelTime(from, to) + 0.05);
}

}  // namespace baxter_pivoting
