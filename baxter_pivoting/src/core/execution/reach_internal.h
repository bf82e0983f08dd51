// What the reach's sources share (reach_motion.cpp, reach_fallback.cpp, grip_torque.cpp,
// target_pose.cpp): the error prefix, numbers and joint names in messages, vector conversions, and
// stage 1 integrated on the model from a via point. Private to the core.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/joint_move.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace reach_internal {

inline void fail(const std::string& what) { throw std::invalid_argument("reach: " + what); }


inline std::string jointList(const ArmKinematics& arm, const std::vector<int>& joints) {
  std::string s;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (i > 0) s += ", ";
    s += arm.jointNames()[static_cast<std::size_t>(joints[i])];
  }
  return s;
}

/// The approach's remaining motion that a blended final segment carries: the approach `move`
/// still runs for `blend` s when stage 1 starts, and its velocity adds to stage 1's.
struct Carried {
  const JointMove* move = nullptr;
  double blend = 0.0;
  bool active() const { return move != nullptr && blend > 0.0; }
  /// s into the approach at `t` s into the final segment.
  double approachTime(double t) const { return move->duration() - blend + t; }
};

inline Eigen::VectorXd toEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Stage 1 on the model, as checkStage1 integrates it: `steps` explicit steps ending exactly at the
/// stop command. Blended (`carried` active), it starts where the approach is `blend` s before its
/// end, and the approach's velocity adds to stage 1's until it ends (ReachPlan::blend_time);
/// else it starts at `via`, at rest. The samples (t from the final segment's start, plus t0) in
/// *out when not null.
inline Eigen::VectorXd integrateStage1(const ArmKinematics& arm, const Eigen::VectorXd& via, const Stage1Setup& setup,
                                       double theta, double theta_dot0, const Stage1Profile& profile, double time_step,
                                       double t0, std::vector<ReachSample>* out, const Carried& carried = Carried()) {
  const double end = profile.stopTime();
  const int steps = std::max(1, static_cast<int>(std::ceil(end / time_step)));
  const double dt = end / steps;
  Eigen::VectorXd q = carried.active() ? toEigen(carried.move->at(carried.approachTime(0.0))) : via;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arm.dof());
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const double s = profile.scaleAt(t);
    double scale = 1.0;
    qd = s > 0.0 ? stage1JointVelocities(arm, q, setup, theta, theta_dot0, s, &scale) : Eigen::VectorXd::Zero(arm.dof());
    if (carried.active() && t < carried.blend) qd += toEigen(carried.move->velocityAt(carried.approachTime(t)));
    if (out) out->push_back({t0 + t, q, qd, true});
    if (k < steps) q += qd * dt;
  }
  return q;
}

inline std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

/// JointMove (std::vector based) between two joint vectors.
inline JointMove jointMove(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const std::vector<double>& velocity,
                           double acceleration) {
  return JointMove(toStd(from), toStd(to), velocity, acceleration);
}

}  // namespace reach_internal
}  // namespace baxter_pivoting
