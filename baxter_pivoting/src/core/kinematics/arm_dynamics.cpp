// Recursive Newton-Euler inverse dynamics from URDF inertials (see arm_dynamics.h).
#include "baxter_pivoting/kinematics/arm_dynamics.h"

#include <urdf_parser/urdf_parser.h>

#include "urdf_chain.h"

#include <algorithm>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace baxter_pivoting {
namespace {

std::string invalid(const std::string& what) { return "ArmDynamics: " + what; }

}  // namespace

ArmDynamics ArmDynamics::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                  const std::string& tip_link) {
  const UrdfChain parsed = parseUrdfChain(urdf_xml, base_link, tip_link, "ArmDynamics");
  const urdf::ModelInterfaceSharedPtr& model = parsed.model;
  const std::vector<urdf::JointConstSharedPtr>& chain = parsed.joints;

  std::set<std::string> movable;
  for (const auto& joint : chain) {
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS)
      throw std::invalid_argument(invalid("joint '" + joint->name + "' is neither revolute nor fixed"));
    movable.insert(joint->name);
  }

  ArmDynamics dyn;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const auto& joint : chain) {
    pending = pending * poseToEigen(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) continue;
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!(axis.norm() > 0.0)) throw std::invalid_argument(invalid("joint '" + joint->name + "' has a zero axis"));
    Segment seg{pending, axis.normalized(), RigidBodyInertia{}};
    pending = Eigen::Isometry3d::Identity();
    // Everything this joint carries rigidly: its child link and the subtree below it, up to the
    // next movable chain joint. Off-chain joints (the fingers) count at their zero position.
    const std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> collect =
        [&](const urdf::LinkConstSharedPtr& l, const Eigen::Isometry3d& frame_T_link) {
          if (l->inertial && l->inertial->mass > 0.0)
            seg.body = seg.body.combined(linkInertia(*l).transformed(frame_T_link));
          for (const auto& child_joint : l->child_joints) {
            if (movable.count(child_joint->name)) continue;
            const urdf::LinkConstSharedPtr child = model->getLink(child_joint->child_link_name);
            if (child) collect(child, frame_T_link * poseToEigen(child_joint->parent_to_joint_origin_transform));
          }
        };
    collect(model->getLink(joint->child_link_name), Eigen::Isometry3d::Identity());
    dyn.segments_.push_back(seg);
    dyn.joint_names_.push_back(joint->name);
  }
  dyn.tip_offset_ = pending;
  return dyn;
}

double ArmDynamics::carriedMass() const {
  double m = 0.0;
  for (const Segment& s : segments_) m += s.body.mass;
  return m;
}

void ArmDynamics::check(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != dof()) {
    std::ostringstream os;
    os << "ArmDynamics: " << what << " has " << v.size() << " entries, the chain has " << dof() << " joints";
    throw std::invalid_argument(os.str());
  }
  if (!v.allFinite()) throw std::invalid_argument(std::string("ArmDynamics: ") + what + " is not finite");
}

std::vector<Eigen::Isometry3d> ArmDynamics::frames(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> out(segments_.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    t = t * segments_[i].origin;
    t.rotate(Eigen::AngleAxisd(q[i], segments_[i].axis));
    out[i] = t;
  }
  return out;
}

Eigen::Isometry3d ArmDynamics::tipPose(const Eigen::VectorXd& q) const {
  check(q, "q");
  const auto f = frames(q);
  return (f.empty() ? Eigen::Isometry3d::Identity() : f.back()) * tip_offset_;
}

Eigen::VectorXd ArmDynamics::inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity,
                                             const Eigen::Matrix<double, 6, 1>& tip_load) const {
  check(q, "q");
  check(qd, "qd");
  check(qdd, "qdd");
  if (!gravity.allFinite() || !tip_load.allFinite())
    throw std::invalid_argument("ArmDynamics: gravity or tip load is not finite");
  const int n = dof();
  const auto f = frames(q);
  // Forward pass in the base frame. Gravity enters as an upward acceleration of the base, so the
  // torques come out as those that produce the motion against gravity.
  std::vector<Eigen::Vector3d> z(n), p(n), w(n), alpha(n), force(n), moment(n), com(n);
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), alpha_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = -gravity, p_prev = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    z[i] = f[i].linear() * segments_[i].axis;
    p[i] = f[i].translation();
    const Eigen::Vector3d d = p[i] - p_prev;
    const Eigen::Vector3d a_origin = a_prev + alpha_prev.cross(d) + w_prev.cross(w_prev.cross(d));
    w[i] = w_prev + z[i] * qd[i];
    alpha[i] = alpha_prev + z[i] * qdd[i] + w_prev.cross(z[i] * qd[i]);
    const RigidBodyInertia& b = segments_[i].body;
    com[i] = f[i] * b.com;
    const Eigen::Vector3d rc = com[i] - p[i];
    const Eigen::Vector3d a_com = a_origin + alpha[i].cross(rc) + w[i].cross(w[i].cross(rc));
    const Eigen::Matrix3d inertia = f[i].linear() * b.inertia * f[i].linear().transpose();
    force[i] = b.mass * a_com;
    moment[i] = inertia * alpha[i] + w[i].cross(inertia * w[i]);
    w_prev = w[i];
    alpha_prev = alpha[i];
    a_prev = a_origin;
    p_prev = p[i];
  }
  // Backward pass: what joint i transmits to its body and everything beyond, about p_i.
  Eigen::VectorXd tau(n);
  const Eigen::Vector3d p_tip = tipPose(q).translation();
  Eigen::Vector3d f_next = -tip_load.head<3>();  // the arm pushes back on whatever loads its tip
  Eigen::Vector3d n_next = -tip_load.tail<3>();
  Eigen::Vector3d p_next = p_tip;
  for (int i = n - 1; i >= 0; --i) {
    const Eigen::Vector3d f_i = force[i] + f_next;
    const Eigen::Vector3d n_i = moment[i] + (com[i] - p[i]).cross(force[i]) + n_next + (p_next - p[i]).cross(f_next);
    tau[i] = z[i].dot(n_i);
    f_next = f_i;
    n_next = n_i;
    p_next = p[i];
  }
  return tau;
}

Eigen::VectorXd ArmDynamics::gravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
  return inverseDynamics(q, zero, zero, gravity);
}

double ArmDynamics::potentialEnergy(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const {
  check(q, "q");
  const auto f = frames(q);
  double v = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) v -= segments_[i].body.mass * gravity.dot(f[i] * segments_[i].body.com);
  return v;
}

}  // namespace baxter_pivoting
