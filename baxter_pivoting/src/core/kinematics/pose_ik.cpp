// Damped least-squares pose IK within the joint limits (see pose_ik.h).
#include "baxter_pivoting/kinematics/pose_ik.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {

void fail(const std::string& what) { throw std::invalid_argument("reach: " + what); }

/// [position; rotation vector] taking `from` to `to`, both in the base frame.
Eigen::Matrix<double, 6, 1> poseDelta(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = to.translation() - from.translation();
  const Eigen::AngleAxisd aa(to.linear() * from.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

double lowerBound(const JointLimits& l, double margin) {
  return std::isfinite(l.lower) ? l.lower + margin : l.lower;
}
double upperBound(const JointLimits& l, double margin) {
  return std::isfinite(l.upper) ? l.upper - margin : l.upper;
}

void checkInputs(const ArmKinematics& arm, const Eigen::VectorXd& seed, const Eigen::Isometry3d& base_T_tip,
                 const IkSettings& s) {
  if (seed.size() != arm.dof()) fail("the seed has " + formatNumber(seed.size()) + " joints, the arm " +
                                     formatNumber(arm.dof()));
  if (!seed.allFinite() || !base_T_tip.matrix().allFinite()) fail("the seed and the target pose must be finite");
  if (!(s.damping >= 0.0) || !(s.max_step > 0.0) || s.max_iterations < 1 || !(s.position_tolerance > 0.0) ||
      !(s.orientation_tolerance > 0.0) || !(s.limit_margin >= 0.0))
    fail("bad IK settings");
}

/// Clamps each joint of `q` into its limits less `margin`.
void clampIntoLimits(const std::vector<JointLimits>& lim, double margin, Eigen::VectorXd* q) {
  for (Eigen::Index i = 0; i < q->size(); ++i) {
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    (*q)[i] = std::min(std::max((*q)[i], lowerBound(l, margin)), upperBound(l, margin));
  }
}

/// The damped least-squares step towards the pose error `e` from `q` (Jacobian `j`). A joint at
/// its limit that the step would push further out is taken out of the solve, so the other joints
/// make up for it instead of the step being wasted on the clamp.
Eigen::VectorXd dampedStep(Eigen::Matrix<double, 6, Eigen::Dynamic> j, const Eigen::Matrix<double, 6, 1>& e,
                           const Eigen::VectorXd& q, const std::vector<JointLimits>& lim, const IkSettings& s) {
  Eigen::VectorXd dq;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
    jjt.diagonal().array() += s.damping * s.damping;
    dq = j.transpose() * jjt.ldlt().solve(e);
    bool changed = false;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const JointLimits& l = lim[static_cast<std::size_t>(i)];
      const bool at_lower = q[i] <= lowerBound(l, s.limit_margin) + 1e-9 && dq[i] < 0.0;
      const bool at_upper = q[i] >= upperBound(l, s.limit_margin) - 1e-9 && dq[i] > 0.0;
      if ((at_lower || at_upper) && j.col(i).squaredNorm() > 0.0) {
        j.col(i).setZero();
        changed = true;
      }
    }
    if (!changed) break;
  }
  return dq;
}

/// The joints of `q` within 1e-6 rad of their limits less `margin`.
std::vector<int> jointsAtLimits(const std::vector<JointLimits>& lim, double margin, const Eigen::VectorXd& q) {
  std::vector<int> at;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointLimits& l = lim[static_cast<std::size_t>(i)];
    if (q[i] <= lowerBound(l, margin) + 1e-6 || q[i] >= upperBound(l, margin) - 1e-6) at.push_back(static_cast<int>(i));
  }
  return at;
}

}  // namespace

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  PoseError e;
  e.position = (a.translation() - b.translation()).norm();
  e.orientation = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return e;
}

IkSolution solvePoseIk(const ArmKinematics& arm, const Eigen::VectorXd& seed, const Eigen::Isometry3d& base_T_tip,
                       const IkSettings& s) {
  checkInputs(arm, seed, base_T_tip, s);
  const std::vector<JointLimits>& lim = arm.limits();
  IkSolution sol;
  sol.q = seed;
  clampIntoLimits(lim, s.limit_margin, &sol.q);
  for (int it = 0; it < s.max_iterations; ++it) {
    const Eigen::Isometry3d now = arm.forward(sol.q);
    sol.error = poseError(now, base_T_tip);
    if (sol.error.position < s.position_tolerance && sol.error.orientation < s.orientation_tolerance) {
      sol.converged = true;
      break;
    }
    const Eigen::Matrix<double, 6, 1> e = poseDelta(now, base_T_tip);
    Eigen::VectorXd dq = dampedStep(arm.jacobian(sol.q), e, sol.q, lim, s);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > s.max_step) dq *= s.max_step / largest;
    sol.q += dq;
    clampIntoLimits(lim, s.limit_margin, &sol.q);
  }
  if (!sol.converged) sol.error = poseError(arm.forward(sol.q), base_T_tip);
  sol.limited_joints = jointsAtLimits(lim, s.limit_margin, sol.q);
  return sol;
}

}  // namespace baxter_pivoting
