// The MuJoCo world's tool as tests and the simulator's services move it (see mujoco_world.h): its
// grasp offset as the world holds it, the regrasp along the tool, setting its angle, a kick, and
// how it moves in the grip.
#include "baxter_pivoting/sim/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "baxter_pivoting/util/format.h"
#include "mujoco_detail.h"

namespace baxter_pivoting {
using mujoco_detail::require;
using mujoco_detail::toQuat;

double MujocoWorld::toolRadius() const {
  const int t = tool_body_, p = pivot_body_;
  const Eigen::Vector3d x(data_->xmat[9 * t], data_->xmat[9 * t + 3], data_->xmat[9 * t + 6]);
  const Eigen::Vector3d com(data_->xipos[3 * t], data_->xipos[3 * t + 1], data_->xipos[3 * t + 2]);
  const Eigen::Vector3d pivot(data_->xpos[3 * p], data_->xpos[3 * p + 1], data_->xpos[3 * p + 2]);
  return x.dot(com - pivot);
}

void MujocoWorld::relativeToolVelocity(Eigen::Vector3d* omega, Eigen::Vector3d* slip) const {
  // mj_objectVelocity of a body: [angular; linear] at its centre of mass, world orientation (the
  // pivot frame is massless, so its centre is its origin, the pivot point).
  mjtNum vt[6], vp[6];
  mj_objectVelocity(model_, data_, mjOBJ_BODY, tool_body_, vt, 0);
  mj_objectVelocity(model_, data_, mjOBJ_BODY, pivot_body_, vp, 0);
  const int t = tool_body_, p = pivot_body_;
  const Eigen::Vector3d wt(vt[0], vt[1], vt[2]), wp(vp[0], vp[1], vp[2]);
  const Eigen::Vector3d com(data_->xipos[3 * t], data_->xipos[3 * t + 1], data_->xipos[3 * t + 2]);
  const Eigen::Vector3d pivot(data_->xpos[3 * p], data_->xpos[3 * p + 1], data_->xpos[3 * p + 2]);
  *omega = wt - wp;
  *slip = Eigen::Vector3d(vt[3], vt[4], vt[5]) + wt.cross(pivot - com) - Eigen::Vector3d(vp[3], vp[4], vp[5]);
}

void MujocoWorld::moveToolWithPivot() {
  mj_forward(model_, data_);
  const int t = tool_body_, p = pivot_body_;
  mjtNum vp[6];
  mj_objectVelocity(model_, data_, mjOBJ_BODY, p, vp, 0);
  const Eigen::Vector3d wp(vp[0], vp[1], vp[2]);
  const Eigen::Vector3d origin(data_->xpos[3 * t], data_->xpos[3 * t + 1], data_->xpos[3 * t + 2]);
  const Eigen::Vector3d pivot(data_->xpos[3 * p], data_->xpos[3 * p + 1], data_->xpos[3 * p + 2]);
  // A free joint's velocity: its frame origin's, in the world frame; then its angular velocity in
  // its own frame.
  const Eigen::Vector3d v = Eigen::Vector3d(vp[3], vp[4], vp[5]) + wp.cross(origin - pivot);
  const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * t);
  const Eigen::Vector3d w_local = r.transpose() * wp;
  for (int i = 0; i < 3; ++i) {
    data_->qvel[tool_dof_ + i] = v[i];
    data_->qvel[tool_dof_ + 3 + i] = w_local[i];
  }
  mj_forward(model_, data_);
}

RegraspResult MujocoWorld::regrasp(double shift) {
  RegraspResult out;
  mj_forward(model_, data_);
  out.radius = toolRadius();
  if (!std::isfinite(shift)) {
    out.message = "shift must be finite (got " + formatNumber(shift) + ")";
    return out;
  }
  const double radius = out.radius + shift;
  if (!(radius > 0.0)) {
    out.message = "r would be " + formatNumber(radius) + " m: the grip must stay short of the centre of mass (r > 0)";
    return out;
  }
  // The tool's box is centred on its centre of mass: a pad beyond its end would grip nothing.
  if (radius + config_.pad_size >= config_.tool_length / 2.0) {
    out.message = "r would be " + formatNumber(radius) + " m: the pads (" + formatNumber(config_.pad_size) +
                  " m) would leave the tool (world/mujoco/tool/length " + formatNumber(config_.tool_length) +
                  " m, centred on its centre of mass)";
    return out;
  }
  // At rest: not turning about the pivot axis, not slipping at the pads. The slow sag of a fresh
  // grip about the tool's in-plane axis (its weight against two point pads) does not count.
  Eigen::Vector3d omega, slip;
  relativeToolVelocity(&omega, &slip);
  const double turning = std::abs(pivotAxis().dot(omega));
  if (turning > kRestRate || slip.norm() > kRestSpeed) {
    out.message = "the tool moves in the grip (" + formatNumber(turning) + " rad/s about the pivot axis, " +
                  formatNumber(slip.norm()) + " m/s at the pads): regrasp it at rest";
    return out;
  }
  // Along the tool's own x: the pads' squeeze (across it) and the tool's orientation stay.
  const int t = tool_body_;
  const Eigen::Vector3d x(data_->xmat[9 * t], data_->xmat[9 * t + 3], data_->xmat[9 * t + 6]);
  for (int i = 0; i < 3; ++i) data_->qpos[tool_qpos_ + i] += shift * x[i];
  moveToolWithPivot();
  out.success = true;
  out.message = "r " + formatNumber(out.radius) + " -> " + formatNumber(toolRadius()) + " m";
  out.radius = toolRadius();
  return out;
}

void MujocoWorld::setToolAngle(double theta) {
  require(std::isfinite(theta), "tool angle must be finite (got " + formatNumber(theta) + ")");
  mj_forward(model_, data_);
  const int p = pivot_body_;
  Eigen::Isometry3d world_pivot = Eigen::Isometry3d::Identity();
  world_pivot.translation() = Eigen::Vector3d(data_->xpos[3 * p], data_->xpos[3 * p + 1], data_->xpos[3 * p + 2]);
  world_pivot.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * p);
  const Eigen::Matrix3d r = world_pivot.linear() * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int i = 0; i < 3; ++i) data_->qpos[tool_qpos_ + i] = world_pivot.translation()[i];
  toQuat(r, data_->qpos + tool_qpos_ + 3);
  moveToolWithPivot();  // at rest relative to the fingers
  theta_ = theta;
}

void MujocoWorld::kickTool(double omega) {
  require(std::isfinite(omega), "kick must be finite");
  mj_forward(model_, data_);
  mjtNum vp[6];
  mj_objectVelocity(model_, data_, mjOBJ_BODY, pivot_body_, vp, 0);
  const Eigen::Vector3d z(data_->xmat[9 * pivot_body_ + 2], data_->xmat[9 * pivot_body_ + 5],
                          data_->xmat[9 * pivot_body_ + 8]);
  const Eigen::Vector3d w = Eigen::Vector3d(vp[0], vp[1], vp[2]) + omega * z;
  const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * tool_body_);
  const Eigen::Vector3d w_local = r.transpose() * w;
  for (int i = 0; i < 3; ++i) data_->qvel[tool_dof_ + 3 + i] = w_local[i];
  mj_forward(model_, data_);
}

Eigen::Vector3d MujocoWorld::toolOffset() const {
  return bodyPose(pivot_body_).inverse() * bodyPose(tool_body_).translation();
}

}  // namespace baxter_pivoting
