// The MuJoCo world (see mujoco_world.h).
#include "baxter_pivoting/sim/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "baxter_pivoting/util/format.h"
#include "mujoco_detail.h"

namespace baxter_pivoting {
namespace {

constexpr double kGravity = 9.81;

using mujoco_detail::require;
using mujoco_detail::toQuat;

void requireRange(double v, double lo, double hi, const std::string& name) {
  require(std::isfinite(v) && v >= lo && v <= hi,
          name + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " + formatNumber(v) + ")");
}

/// The URDF with MuJoCo's compiler options: keep every link a body (the grippers and their frames
/// must exist by name) and no visual geometry (our URDFs' visuals are shapes for rviz only).
std::string withCompilerOptions(const std::string& urdf) {
  const std::size_t robot = urdf.find("<robot");
  require(robot != std::string::npos, "/robot_description has no <robot> element");
  const std::size_t close = urdf.find('>', robot);
  require(close != std::string::npos, "/robot_description: unterminated <robot> element");
  std::string out = urdf;
  out.insert(close + 1, "<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>");
  return out;
}

}  // namespace

void MujocoWorldConfig::validate() const {
  requireRange(timestep, 1e-5, 0.01, "timestep");
  require(noslip_iterations >= 0 && noslip_iterations <= 1000, "noslip_iterations must be in [0, 1000]");
  require(pad_shape == "sphere" || pad_shape == "box", "pad shape must be sphere or box (got '" + pad_shape + "')");
  requireRange(pad_size, 1e-4, 0.05, "pad size");
  requireRange(pad_mass, 1e-3, 10.0, "pad mass");
  requireRange(finger_stiffness, 1.0, 1e7, "finger stiffness");
  requireRange(finger_damping_ratio, 0.0, 10.0, "finger damping ratio");
  requireRange(grip_force_limit, 0.0, 1e4, "grip force limit");
  requireRange(sliding_friction, 0.0, 10.0, "sliding friction");
  requireRange(torsional_friction, 0.0, 0.1, "torsional friction");
  requireRange(contact_timeconst, 0.0, 1.0, "contact timeconst");
  requireRange(friction_timeconst, 0.0, 1.0, "friction timeconst");
  require(solimp[0] > 0.0 && solimp[0] <= solimp[1] && solimp[1] < 1.0 && solimp[2] > 0.0,
          "solimp must be 0 < d0 <= d_width < 1 and width > 0");
  requireRange(armature, 0.0, 100.0, "armature");
  requireRange(arm_bandwidth, 0.1, 200.0, "arm bandwidth");
  requireRange(tool_length, 1e-3, 5.0, "tool length");
  requireRange(tool_width, 1e-4, 1.0, "tool width");
  // The explicit servos are integrated explicitly: keep them well inside their stability limit.
  require(std::sqrt(finger_stiffness / pad_mass) * timestep < 0.5,
          "finger stiffness / pad mass too stiff for the timestep (sqrt(k/m) dt must be < 0.5)");
  require(2.0 * M_PI * arm_bandwidth * timestep < 0.2, "arm bandwidth too high for the timestep");
}

MujocoWorld::MujocoWorld(const MujocoWorldConfig& config, std::vector<SimLimb> limbs, std::size_t tool_limb,
                         const std::string& urdf, const std::string& base_frame,
                         const Eigen::Isometry3d& gripper_T_pivot, const ToolParameters& tool, double theta0,
                         bool start_enabled)
    : PhysicsWorld(start_enabled),
      config_(config),
      limbs_(std::move(limbs)),
      tool_limb_(tool_limb),
      gripper_T_pivot_(gripper_T_pivot) {
  config_.validate();
  tool.validate();
  require(!limbs_.empty(), "no limbs");
  require(tool_limb_ < limbs_.size(), "tool_limb out of range");
  for (const SimLimb& l : limbs_)
    require(l.kinematics && l.arm && l.gripper, "limb '" + l.side + "' lacks kinematics, arm or gripper");
  require(config_.tool_length / 2.0 > tool.radius + config_.pad_size,
          "the tool (world/mujoco/tool/length " + formatNumber(config_.tool_length) +
              " m, centred on the centre of mass) must reach past the pads at radius " + formatNumber(tool.radius));
  // Torque mode's reference comes from the arm's own dynamics (SimArm), as in the analytic world.
  for (SimLimb& l : limbs_)
    if (l.dynamics) l.arm->attachDynamics(l.dynamics.get(), Eigen::Vector3d(0, 0, -kGravity));
  build(urdf, base_frame, tool);
  // Start: the joints where the controllers are, the pads closed on the tool at theta0.
  for (std::size_t k = 0; k < limbs_.size(); ++k) {
    LimbJoints& j = joints_[k];
    const Eigen::VectorXd& q = limbs_[k].arm->q();
    for (std::size_t i = 0; i < j.qpos.size(); ++i) data_->qpos[j.qpos[i]] = q[static_cast<Eigen::Index>(i)];
    j.q_ref_prev = q;
    j.tau = Eigen::VectorXd::Zero(q.size());
  }
  for (int p = 0; p < 2; ++p) data_->qpos[pad_qpos_[p]] = tool.d0 / 2.0;
  mj_forward(model_, data_);
  theta_ = 0.0;
  setToolAngle(theta0);
}

MujocoWorld::~MujocoWorld() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void MujocoWorld::build(const std::string& urdf, const std::string& base_frame, const ToolParameters& tool) {
  char error[1000] = "";
  mjSpec* spec = mj_parseXMLString(withCompilerOptions(urdf).c_str(), nullptr, error, sizeof(error));
  require(spec != nullptr, std::string("MuJoCo cannot parse /robot_description: ") + error);
  struct SpecGuard {
    mjSpec* s;
    ~SpecGuard() { mj_deleteSpec(s); }
  } guard{spec};

  // Only the arm joints move: the URDF's other joints (head, the URDF's own fingers and their
  // mimic equalities) are welded; the tool's fingers are the pads added below.
  std::vector<std::string> arm_joints;
  for (const SimLimb& l : limbs_)
    for (const std::string& n : l.kinematics->jointNames()) arm_joints.push_back(n);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_EQUALITY); e;) {
    mjsElement* next = mjs_nextElement(spec, e);
    mjs_delete(spec, e);
    e = next;
  }
  std::vector<mjsElement*> doomed;
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_JOINT); e; e = mjs_nextElement(spec, e)) {
    const std::string name = mjs_getString(mjs_getName(e));
    if (std::find(arm_joints.begin(), arm_joints.end(), name) == arm_joints.end()) doomed.push_back(e);
    else mjs_asJoint(e)->armature = config_.armature;
  }
  for (mjsElement* e : doomed) mjs_delete(spec, e);

  mjOption& o = spec->option;
  o.timestep = config_.timestep;
  o.integrator = mjINT_EULER;   // explicit servos, no implicit damping to fight NoSlip
  o.cone = mjCONE_ELLIPTIC;     // the Coulomb cone itself; solreffriction applies only to it
  o.noslip_iterations = config_.noslip_iterations;
  o.gravity[0] = 0.0;
  o.gravity[1] = 0.0;
  o.gravity[2] = -kGravity;

  // The pads: a massless frame at the pivot on the tool's gripper, two finger bodies sliding apart
  // along the pivot axis (z), each pad's surface at its joint's value from the pivot point.
  const SimLimb& tl = limbs_[tool_limb_];
  mjsBody* gripper = mjs_findBody(spec, (tl.side + "_gripper").c_str());
  require(gripper != nullptr, "/robot_description has no link " + tl.side + "_gripper");
  mjsBody* frame = mjs_addBody(gripper, nullptr);
  mjs_setName(frame->element, "pivot_frame");
  const Eigen::Vector3d t = gripper_T_pivot_.translation();
  for (int i = 0; i < 3; ++i) frame->pos[i] = t[i];
  toQuat(gripper_T_pivot_.linear(), frame->quat);
  frame->mass = 0.0;
  frame->explicitinertial = true;
  const char* pad_names[2] = {"pad_pos", "pad_neg"};
  for (int p = 0; p < 2; ++p) {
    const double sign = p == 0 ? 1.0 : -1.0;
    mjsBody* pad = mjs_addBody(frame, nullptr);
    mjs_setName(pad->element, pad_names[p]);
    pad->mass = config_.pad_mass;
    const double i = config_.pad_mass * config_.pad_size * config_.pad_size * 0.4;
    pad->inertia[0] = pad->inertia[1] = pad->inertia[2] = std::max(i, 1e-9);
    pad->explicitinertial = true;
    mjsJoint* slide = mjs_addJoint(pad, nullptr);
    mjs_setName(slide->element, (std::string(pad_names[p]) + "_slide").c_str());
    slide->type = mjJNT_SLIDE;
    slide->axis[0] = slide->axis[1] = 0.0;
    slide->axis[2] = sign;
    mjsGeom* g = mjs_addGeom(pad, nullptr);
    mjs_setName(g->element, (std::string(pad_names[p]) + "_geom").c_str());
    if (config_.pad_shape == "sphere") {
      g->type = mjGEOM_SPHERE;
      g->size[0] = config_.pad_size;
      g->pos[2] = sign * config_.pad_size;
    } else {
      g->type = mjGEOM_BOX;  // a flat pad, 2 mm thick
      g->size[0] = g->size[1] = config_.pad_size;
      g->size[2] = 0.001;
      g->pos[2] = sign * 0.001;
    }
    g->contype = g->conaffinity = 0;  // contacts only through the explicit pairs below
  }

  // The tool: a free body, its frame at the grip point, x towards the centre of mass.
  mjsBody* body = mjs_addBody(mjs_findBody(spec, "world"), nullptr);
  mjs_setName(body->element, "tool");
  mjs_addFreeJoint(body);
  body->mass = tool.mass;
  body->ipos[0] = tool.radius;
  body->ipos[1] = body->ipos[2] = 0.0;
  // About the centre of mass: z (the pivot axis) is the world's inertia; y, in the tool's plane
  // across it, the same (a long flat tool); x, along it, a box of the tool's width and thickness.
  const double ixx = tool.mass * (config_.tool_width * config_.tool_width + tool.d0 * tool.d0) / 12.0;
  body->inertia[0] = std::max(ixx, 1e-9);
  body->inertia[1] = std::max(tool.inertia, 1e-9);
  body->inertia[2] = std::max(tool.inertia, 1e-9);
  body->explicitinertial = true;
  mjsGeom* tg = mjs_addGeom(body, nullptr);
  mjs_setName(tg->element, "tool_geom");
  tg->type = mjGEOM_BOX;
  tg->size[0] = config_.tool_length / 2.0;
  tg->size[1] = config_.tool_width / 2.0;
  tg->size[2] = tool.d0 / 2.0;
  tg->pos[0] = tool.radius;
  tg->contype = tg->conaffinity = 0;

  for (int p = 0; p < 2; ++p) {
    mjsPair* pair = mjs_addPair(spec, nullptr);
    mjs_setString(pair->geomname1, (std::string(pad_names[p]) + "_geom").c_str());
    mjs_setString(pair->geomname2, "tool_geom");
    pair->condim = 4;
    pair->friction[0] = pair->friction[1] = config_.sliding_friction;
    pair->friction[2] = config_.torsional_friction;
    pair->friction[3] = pair->friction[4] = 0.0;
    pair->solref[0] = config_.contact_timeconst;
    pair->solref[1] = 1.0;
    pair->solreffriction[0] = config_.friction_timeconst;
    pair->solreffriction[1] = 1.0;
    pair->solimp[0] = config_.solimp[0];
    pair->solimp[1] = config_.solimp[1];
    pair->solimp[2] = config_.solimp[2];
    pair->solimp[3] = 0.5;
    pair->solimp[4] = 2.0;
  }

  model_ = mj_compile(spec, nullptr);
  require(model_ != nullptr, std::string("MuJoCo cannot compile the world: ") + mjs_getError(spec));
  data_ = mj_makeData(model_);

  base_body_ = mj_name2id(model_, mjOBJ_BODY, base_frame.c_str());
  require(base_body_ >= 0, "/robot_description has no link " + base_frame);
  pivot_body_ = mj_name2id(model_, mjOBJ_BODY, "pivot_frame");
  tool_body_ = mj_name2id(model_, mjOBJ_BODY, "tool");
  tool_geom_ = mj_name2id(model_, mjOBJ_GEOM, "tool_geom");
  const int tool_joint = model_->body_jntadr[tool_body_];
  tool_qpos_ = model_->jnt_qposadr[tool_joint];
  tool_dof_ = model_->jnt_dofadr[tool_joint];
  for (int p = 0; p < 2; ++p) {
    pad_geom_[p] = mj_name2id(model_, mjOBJ_GEOM, (std::string(pad_names[p]) + "_geom").c_str());
    const int j = mj_name2id(model_, mjOBJ_JOINT, (std::string(pad_names[p]) + "_slide").c_str());
    pad_qpos_[p] = model_->jnt_qposadr[j];
    pad_dof_[p] = model_->jnt_dofadr[j];
  }
  joints_.resize(limbs_.size());
  for (std::size_t k = 0; k < limbs_.size(); ++k) {
    const ArmKinematics& kin = *limbs_[k].kinematics;
    for (std::size_t i = 0; i < kin.jointNames().size(); ++i) {
      const std::string& n = kin.jointNames()[i];
      const int j = mj_name2id(model_, mjOBJ_JOINT, n.c_str());
      require(j >= 0 && model_->jnt_type[j] == mjJNT_HINGE, "joint " + n + " is not a hinge in MuJoCo's model");
      joints_[k].qpos.push_back(model_->jnt_qposadr[j]);
      joints_[k].dof.push_back(model_->jnt_dofadr[j]);
      const double e = i < kin.efforts().size() ? kin.efforts()[i] : 0.0;
      require(e > 0.0, "joint " + n + " has no effort limit in /robot_description");
      joints_[k].effort.push_back(e);
    }
  }
}

void MujocoWorld::step(double dt, double now) {
  const bool moving_allowed = enabled();
  for (SimLimb& l : limbs_) {
    l.arm->step(dt, now, moving_allowed);
    l.gripper->step(now, moving_allowed);
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt / config_.timestep - 1e-9)));
  const double h = dt / n;
  model_->opt.timestep = h;
  for (int s = 1; s <= n; ++s) substep(static_cast<double>(s) / n, h);
  for (std::size_t k = 0; k < limbs_.size(); ++k) joints_[k].q_ref_prev = limbs_[k].arm->q();
  // Keep the tool's angle continuous across +-pi.
  const double wrapped = wrappedAngle();
  theta_ += std::remainder(wrapped - theta_, 2.0 * M_PI);
}

void MujocoWorld::substep(double alpha, double h) {
  (void)h;
  mj_step1(model_, data_);  // positions, velocities, M(q), bias forces
  mju_zero(data_->qfrc_applied, model_->nv);
  // Arms: computed torque towards the controllers' reference, gravity and Coriolis compensated.
  const double w = 2.0 * M_PI * config_.arm_bandwidth;
  std::vector<mjtNum> acc(model_->nv, 0.0), force(model_->nv, 0.0);
  for (std::size_t k = 0; k < limbs_.size(); ++k) {
    const SimArm& arm = *limbs_[k].arm;
    const LimbJoints& j = joints_[k];
    for (std::size_t i = 0; i < j.dof.size(); ++i) {
      const Eigen::Index ii = static_cast<Eigen::Index>(i);
      const double q_ref = j.q_ref_prev[ii] + alpha * (arm.q()[ii] - j.q_ref_prev[ii]);
      const double e = q_ref - data_->qpos[j.qpos[i]];
      const double ed = arm.qd()[ii] - data_->qvel[j.dof[i]];
      acc[j.dof[i]] = arm.qdd()[ii] + w * w * e + 2.0 * w * ed;
    }
  }
  mj_mulM(model_, data_, force.data(), acc.data());
  for (std::size_t k = 0; k < limbs_.size(); ++k) {
    LimbJoints& j = joints_[k];
    for (std::size_t i = 0; i < j.dof.size(); ++i) {
      const int v = j.dof[i];
      const double tau = std::clamp(force[v] + data_->qfrc_bias[v], -j.effort[i], j.effort[i]);
      data_->qfrc_applied[v] = tau;
      j.tau[static_cast<Eigen::Index>(i)] = tau;
    }
  }
  // Fingers: each pad servoed to half the gripper's separation, its weight compensated, clamped.
  const double target = limbs_[tool_limb_].gripper->fingerDistance() / 2.0;
  const double c = 2.0 * config_.finger_damping_ratio * std::sqrt(config_.finger_stiffness * config_.pad_mass);
  for (int p = 0; p < 2; ++p) {
    const int v = pad_dof_[p];
    const double f = config_.finger_stiffness * (target - data_->qpos[pad_qpos_[p]]) - c * data_->qvel[v];
    data_->qfrc_applied[v] =
        std::clamp(f, -config_.grip_force_limit, config_.grip_force_limit) + data_->qfrc_bias[v];
  }
  mj_step2(model_, data_);
}

Eigen::Isometry3d MujocoWorld::bodyPose(int body) const {
  auto pose = [this](int b) {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = Eigen::Vector3d(data_->xpos[3 * b], data_->xpos[3 * b + 1], data_->xpos[3 * b + 2]);
    x.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * b);
    return x;
  };
  return pose(base_body_).inverse() * pose(body);
}

Eigen::VectorXd MujocoWorld::jointPositions(std::size_t k) const {
  const LimbJoints& j = joints_.at(k);
  Eigen::VectorXd q(j.qpos.size());
  for (std::size_t i = 0; i < j.qpos.size(); ++i) q[static_cast<Eigen::Index>(i)] = data_->qpos[j.qpos[i]];
  return q;
}

Eigen::VectorXd MujocoWorld::jointVelocities(std::size_t k) const {
  const LimbJoints& j = joints_.at(k);
  Eigen::VectorXd qd(j.dof.size());
  for (std::size_t i = 0; i < j.dof.size(); ++i) qd[static_cast<Eigen::Index>(i)] = data_->qvel[j.dof[i]];
  return qd;
}

Eigen::VectorXd MujocoWorld::jointEfforts(std::size_t k) const { return joints_.at(k).tau; }

Eigen::Matrix<double, 6, 1> MujocoWorld::endpointWrench(std::size_t k) const {
  // The held tool's weight at its centre of mass, as a wrench at the tip (base frame), as the
  // analytic world reports it.
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  if (!gripping(k)) return w;
  const SimLimb& l = limbs_.at(k);
  const Eigen::Isometry3d base_T_world = bodyPose(0);
  const Eigen::Vector3d com =
      base_T_world * Eigen::Vector3d(data_->xipos[3 * tool_body_], data_->xipos[3 * tool_body_ + 1],
                                     data_->xipos[3 * tool_body_ + 2]);
  const Eigen::Vector3d tip = l.kinematics->forward(jointPositions(k)).translation();
  const Eigen::Vector3d force = base_T_world.linear() * Eigen::Vector3d(0, 0, -kGravity * model_->body_mass[tool_body_]);
  w << force, (com - tip).cross(force);
  return w;
}

double MujocoWorld::gripForce() const {
  double n = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const bool pad = con.geom[0] == pad_geom_[0] || con.geom[0] == pad_geom_[1] || con.geom[1] == pad_geom_[0] ||
                     con.geom[1] == pad_geom_[1];
    const bool tool = con.geom[0] == tool_geom_ || con.geom[1] == tool_geom_;
    if (!pad || !tool) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    n += f[0];
  }
  return n;
}

bool MujocoWorld::gripping(std::size_t k) const {
  if (k != tool_limb_) return false;
  const SimGripper& g = *limbs_[k].gripper;
  int touching = 0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const bool tool = con.geom[0] == tool_geom_ || con.geom[1] == tool_geom_;
    const bool pad = con.geom[0] == pad_geom_[0] || con.geom[0] == pad_geom_[1] || con.geom[1] == pad_geom_[0] ||
                     con.geom[1] == pad_geom_[1];
    if (tool && pad && con.dist < 0.0) ++touching;
  }
  // Squeezing: both pads press on the tool and the fingers are not opening.
  return touching >= 2 && g.position() >= g.target();
}

double MujocoWorld::padForce(std::size_t k) const { return k == tool_limb_ ? gripForce() / 2.0 : 0.0; }

double MujocoWorld::fingerDistance() const { return data_->qpos[pad_qpos_[0]] + data_->qpos[pad_qpos_[1]]; }

Eigen::Isometry3d MujocoWorld::basePivot() const { return bodyPose(pivot_body_); }

double MujocoWorld::wrappedAngle() const {
  const Eigen::Matrix3d r = bodyPose(pivot_body_).linear().transpose() * bodyPose(tool_body_).linear();
  return std::atan2(r(1, 0), r(0, 0));
}

ToolSnapshot MujocoWorld::snapshotTool() const {
  mjtNum vt[6], vp[6];
  mj_objectVelocity(model_, data_, mjOBJ_BODY, tool_body_, vt, 0);
  mj_objectVelocity(model_, data_, mjOBJ_BODY, pivot_body_, vp, 0);
  const Eigen::Vector3d z(data_->xmat[9 * pivot_body_ + 2], data_->xmat[9 * pivot_body_ + 5],
                          data_->xmat[9 * pivot_body_ + 8]);
  const Eigen::Vector3d rel(vt[0] - vp[0], vt[1] - vp[1], vt[2] - vp[2]);
  return {theta_, z.dot(rel), toolRadius()};
}

Eigen::Vector3d MujocoWorld::pivotAxis() const {
  const int p = pivot_body_;
  return Eigen::Vector3d(data_->xmat[9 * p + 2], data_->xmat[9 * p + 5], data_->xmat[9 * p + 8]);
}

double MujocoWorld::simTime() const { return data_->time; }

}  // namespace baxter_pivoting
