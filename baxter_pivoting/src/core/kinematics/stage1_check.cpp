// Stage 1 and its stop checked on the model (see stage1_check.h).
#include "baxter_pivoting/kinematics/stage1_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/util/format.h"
#include "stage1_law_detail.h"

namespace baxter_pivoting {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("velocity envelope: " + what); }

}  // namespace

using namespace stage1_law_detail;

std::string toString(Stage1Limit limit) {
  switch (limit) {
    case Stage1Limit::kNone: return "none";
    case Stage1Limit::kJointVelocity: return "velocity";
    case Stage1Limit::kJointPosition: return "position";
    case Stage1Limit::kTravel: return "travel";
    case Stage1Limit::kTracking: return "tracking";
    case Stage1Limit::kStopTime: return "stop time";
  }
  return "?";
}

std::string describe(const Stage1Check& check, const ArmKinematics& arm) {
  if (check.feasible) return "deliverable";
  const std::string joint = check.joint >= 0 && check.joint < arm.dof()
                                ? arm.jointNames()[static_cast<std::size_t>(check.joint)]
                                : std::string("?");
  switch (check.limit) {
    case Stage1Limit::kJointVelocity: return "the velocity limit of " + joint + " binds";
    case Stage1Limit::kJointPosition: return "the position limit of " + joint + " binds";
    case Stage1Limit::kTravel:
      return "the pivot point would travel " + formatNumber(check.travel) + " m, more than max_distance";
    case Stage1Limit::kTracking:
      return "the joints deliver only " + formatNumber(check.delivered) + " rad/s (the arm cannot make this motion here)";
    case Stage1Limit::kStopTime:
      return "the stop would take " + formatNumber(check.stop_time) + " s (" + joint + "), more than max_stop_time";
    case Stage1Limit::kNone: break;
  }
  return "not deliverable";
}

namespace {

/// How joint velocities qd at q move the pivot point and turn the gripper, split at the tool angle
/// theta (pivot_dynamics.h): across + turn is the theta_dot_0 an instantaneous stop gives (Eq. 7
/// generalised).
PivotMotionShares motionShares(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Eigen::Isometry3d& tip_T_pivot, double theta, double radius) {
  const Eigen::Matrix<double, 6, 1> t = pivotJacobian(arm, q, tip_T_pivot) * qd;
  return pivotMotionShares(t[0], t[1], t[5], theta, radius);
}

/// Which limit made the scale drop: the joint with the largest velocity ratio when a velocity
/// limit binds, else the one closest (in time) to a position limit.
void bindingJoint(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& raw,
                  const Stage1Settings& s, Stage1Check* check) {
  const std::vector<JointLimits>& lim = arm.limits();
  if (limitScale(arm, q, raw, 0.0) < s.min_twist_scale - 1e-9) {
    check->limit = Stage1Limit::kJointVelocity;
    double worst = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
      const double r = std::abs(raw[i]) / lim[static_cast<std::size_t>(i)].velocity;
      if (r > worst) {
        worst = r;
        check->joint = i;
      }
    }
    return;
  }
  check->limit = Stage1Limit::kJointPosition;
  double worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < arm.dof(); ++i) {
    if (raw[i] == 0.0) continue;
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    const double room = (raw[i] > 0.0 ? l.upper - q[i] : q[i] - l.lower) / std::abs(raw[i]);
    if (room < worst) {
      worst = room;
      check->joint = i;
    }
  }
}

}  // namespace

Eigen::VectorXd restAfterStop(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                              const std::vector<double>& accelerations) {
  Eigen::VectorXd rest = position;
  for (std::size_t i = 0; i < accelerations.size() && static_cast<Eigen::Index>(i) < rest.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    rest[k] += velocity[k] * std::abs(velocity[k]) / (2.0 * accelerations[i]);
  }
  return rest;
}

namespace {

// Throws std::invalid_argument naming the first bad input of checkStage1.
void checkStage1Inputs(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0) {
  const Stage1Settings& s = setup.stage1;
  s.validate(arm.dof());
  if (setup.start_pose.size() != arm.dof()) fail("the start pose has " + formatNumber(setup.start_pose.size()) + " joints");
  if (!std::isfinite(theta) || !std::isfinite(theta_dot0)) fail("theta and theta_dot_0 must be finite");
  if (!(setup.tool_radius > 0.0) || !(setup.tool_mass >= 0.0) || !(setup.tool_inertia >= 0.0))
    fail("the tool radius must be > 0, its mass and inertia >= 0");
  if (s.law == Stage1Law::kEq7 && !(s.max_grip_torque < std::numeric_limits<double>::infinity()) &&
      !std::isfinite(s.max_linear_acceleration) && s.joint_accelerations.empty())
    fail("law kEq7 needs a ramp limit (joint accelerations, grip torque or pivot acceleration)");
}

// Stage 2: every joint decelerates at its limit from qd at q; the stop must stay inside the
// position limits and be quick enough for Eq. 7. Sets check's stop time, and its limit and joint
// when one binds; true when none does.
bool checkStop(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
               const Stage1Settings& s, Stage1Check* check) {
  int slowest = -1;
  const Eigen::VectorXd rest = restAfterStop(q, qd, s.joint_accelerations);
  for (std::size_t i = 0; i < s.joint_accelerations.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double a = s.joint_accelerations[i];
    if (std::abs(qd[k]) / a > check->stop_time) {
      check->stop_time = std::abs(qd[k]) / a;
      slowest = static_cast<int>(i);
    }
    const JointLimits& l = arm.limits()[i];
    if (rest[k] > l.upper || rest[k] < l.lower) {
      check->limit = Stage1Limit::kJointPosition;
      check->joint = static_cast<int>(i);
      return false;
    }
  }
  if (check->stop_time > s.max_stop_time) {
    check->limit = Stage1Limit::kStopTime;
    check->joint = slowest;
    return false;
  }
  return true;
}

}  // namespace

Stage1Check checkStage1(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0) {
  checkStage1Inputs(arm, setup, theta, theta_dot0);
  const Stage1Settings& s = setup.stage1;
  Stage1Check check;
  Stage1Profile profile;
  profile.ramp_time = stage1RampTime(arm, setup, theta, theta_dot0);
  profile.cruise_time = s.cruise_time;
  check.ramp_time = profile.ramp_time;

  Eigen::VectorXd q = setup.start_pose;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arm.dof());
  const double end = profile.stopTime();
  // Steps of at most time_step, ending exactly at the stop command.
  const int steps = std::max(1, static_cast<int>(std::ceil(end / s.time_step)));
  const double dt = end / steps;
  for (int k = 0; k <= steps; ++k) {
    const double ramp_scale = profile.scaleAt(k * dt);
    if (ramp_scale <= 0.0) continue;
    double scale = 1.0;
    qd = stage1JointVelocities(arm, q, setup, theta, theta_dot0, ramp_scale, &scale);
    check.min_scale = std::min(check.min_scale, scale);
    if (scale < s.min_twist_scale - 1e-9) {
      bindingJoint(arm, q, rawJointVelocities(arm, q, setup, theta, theta_dot0, ramp_scale), s, &check);
      return check;
    }
    if (k < steps) {
      // The pivot point's whole speed (along the tool too, with law kEq7) uses up the room.
      check.travel += (pivotJacobian(arm, q, setup.tip_T_pivot).topRows<3>() * qd).norm() * dt;
      q += qd * dt;
    }
  }
  check.peak_velocity = qd;
  check.stop_pose = q;
  if (check.travel > s.max_distance) {
    check.limit = Stage1Limit::kTravel;
    return check;
  }
  // The same split the executor measures from joint states (execution/algorithm1.h).
  const PivotMotionShares shares = motionShares(arm, q, qd, setup.tip_T_pivot, theta, setup.couplingLength());
  check.delivered = shares.across + shares.turn;
  if (check.delivered != 0.0) {
    check.turn_share = shares.turn / check.delivered;
    check.along_share = shares.along / check.delivered;
  }
  if (std::abs(check.delivered - theta_dot0) > s.max_tracking_error * std::abs(theta_dot0) + 1e-9) {
    check.limit = Stage1Limit::kTracking;
    return check;
  }
  check.feasible = checkStop(arm, q, qd, s, &check);
  return check;
}

}  // namespace baxter_pivoting
