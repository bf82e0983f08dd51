// The simulated world stepped as one (see sim_world.h).
#include "baxter_pivoting/sim/sim_world.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);  // base frame: Baxter's base z points up

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("SimWorld: " + what);
}

}  // namespace

WorldPhysics parseWorldPhysics(const std::string& text, const std::string& what) {
  if (text == "analytic") return WorldPhysics::kAnalytic;
  if (text == "mujoco") return WorldPhysics::kMujoco;
  throw std::invalid_argument(what + " must be analytic or mujoco (got '" + text + "')");
}

SimWorld::SimWorld(std::vector<SimLimb> limbs, std::size_t tool_limb, std::unique_ptr<SimTool> tool,
                   const Eigen::Isometry3d& gripper_T_pivot, bool start_enabled)
    : PhysicsWorld(start_enabled),
      limbs_(std::move(limbs)),
      tool_limb_(tool_limb),
      tool_(std::move(tool)),
      gripper_T_pivot_(gripper_T_pivot) {
  require(!limbs_.empty(), "no limbs");
  for (const SimLimb& l : limbs_) {
    require(l.kinematics && l.arm && l.gripper, "limb '" + l.side + "' lacks kinematics, arm or gripper");
    require(static_cast<std::size_t>(l.kinematics->dof()) == l.arm->config().names.size(),
            "limb '" + l.side + "': the arm and its kinematics have different joint counts");
    require(!l.dynamics || l.dynamics->dof() == l.kinematics->dof(),
            "limb '" + l.side + "': the dynamics and the kinematics have different joint counts");
  }
  // Torque mode runs on the limb's own model (the pointee stays put: limbs_ holds it by unique_ptr).
  for (SimLimb& l : limbs_) {
    if (!l.dynamics) continue;
    try {
      l.arm->attachDynamics(l.dynamics.get(), kGravity);
    } catch (const std::invalid_argument& e) {
      require(false, "limb '" + l.side + "': " + e.what());
    }
  }
  require(tool_limb_ < limbs_.size(), "tool_limb out of range");
  require(static_cast<bool>(tool_), "no tool");
}

void SimWorld::step(double dt, double now) {
  const bool moving_allowed = enabled();
  for (SimLimb& limb : limbs_) {
    limb.arm->step(dt, now, moving_allowed);
    limb.gripper->step(now, moving_allowed);
  }
  // The tool feels the pivot frame's motion and the fingers of the moment.
  const SimLimb& limb = limbs_[tool_limb_];
  const Eigen::Isometry3d base_T_pivot = limb.kinematics->forward(limb.arm->q()) * gripper_T_pivot_;
  const Eigen::Matrix<double, 6, 1> twist = limb.kinematics->jacobianAt(limb.arm->q(), gripper_T_pivot_) * limb.arm->qd();
  const PivotMotion motion = tracker_.update(base_T_pivot, twist, dt);
  tool_->step(dt, limb.gripper->fingerDistance(), motion);
}

RegraspResult SimWorld::regrasp(double shift) {
  RegraspResult out;
  const double before = tool_->model().tool.radius;
  out.message = tool_->regrasp(shift);
  out.success = out.message.empty();
  out.radius = tool_->model().tool.radius;
  if (out.success) out.message = "r " + formatNumber(before) + " -> " + formatNumber(out.radius) + " m";
  return out;
}

Eigen::Isometry3d SimWorld::basePivot() const {
  const SimLimb& limb = limbs_[tool_limb_];
  return limb.kinematics->forward(limb.arm->q()) * gripper_T_pivot_;
}

Eigen::Matrix<double, 6, 1> SimWorld::endpointWrench(std::size_t k) const {
  // The held tool's weight, applied at its centre of mass, as a wrench at the tip (base frame).
  // Only the gripper that holds the tool carries a load; the tool's own rotation is too light
  // (24 g) for its inertial forces to matter here.
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  const SimLimb& limb = limbs_.at(k);
  if (!limb.dynamics || !gripping(k)) return w;
  const ToolParameters& tp = tool_->model().tool;
  const Eigen::Vector3d com =
      basePivot() * Eigen::Vector3d(tp.radius * std::cos(tool_->theta()), tp.radius * std::sin(tool_->theta()), 0.0);
  const Eigen::Vector3d tip = limb.kinematics->forward(limb.arm->q()).translation();
  const Eigen::Vector3d force = tp.mass * kGravity;
  w << force, (com - tip).cross(force);
  return w;
}

Eigen::VectorXd SimWorld::jointEfforts(std::size_t k) const {
  const SimLimb& limb = limbs_.at(k);
  if (!limb.dynamics) return Eigen::VectorXd::Zero(limb.kinematics->dof());
  return limb.dynamics->inverseDynamics(limb.arm->q(), limb.arm->qd(), limb.arm->qdd(), kGravity, endpointWrench(k));
}

}  // namespace baxter_pivoting
