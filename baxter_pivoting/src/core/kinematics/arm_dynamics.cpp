// Recursive Newton-Euler inverse dynamics from URDF inertials (see arm_dynamics.h).
#include "baxter_pivoting/kinematics/arm_dynamics.h"

#include "urdf_chain.h"

#include <stdexcept>
#include <utility>

namespace baxter_pivoting {

ArmDynamics ArmDynamics::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                  const std::string& tip_link) {
  return ArmDynamics(ArmKinematics::fromUrdf(urdf_xml, base_link, tip_link));
}

ArmDynamics::ArmDynamics(ArmKinematics kinematics, const RigidBodyInertia& tip_payload)
    : kinematics_(std::move(kinematics)), bodies_(kinematics_.segmentInertias()) {
  if (tip_payload.mass > 0.0 && !bodies_.empty())
    bodies_.back() = bodies_.back().combined(tip_payload.transformed(kinematics_.tipOffset()));
}

double ArmDynamics::carriedMass() const {
  double m = 0.0;
  for (const RigidBodyInertia& b : bodies_) m += b.mass;
  return m;
}

void ArmDynamics::check(const Eigen::VectorXd& v, const char* what) const {
  requireJointVector(v, dof(), "ArmDynamics", what);
}

Eigen::Isometry3d ArmDynamics::tipPose(const Eigen::VectorXd& q) const {
  check(q, "q");
  return kinematics_.forward(q);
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
  const auto f = kinematics_.movingFrames(q);
  // Forward pass in the base frame. Gravity enters as an upward acceleration of the base, so the
  // torques come out as those that produce the motion against gravity.
  std::vector<Eigen::Vector3d> z(n), p(n), w(n), alpha(n), force(n), moment(n), com(n);
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), alpha_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = -gravity, p_prev = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    z[i] = f[i].linear() * kinematics_.jointAxis(i);
    p[i] = f[i].translation();
    const Eigen::Vector3d d = p[i] - p_prev;
    Eigen::Vector3d a_origin = a_prev + alpha_prev.cross(d) + w_prev.cross(w_prev.cross(d));
    if (kinematics_.isPrismatic(i)) {  // the frame slides along z: no turn, its own and Coriolis acceleration
      a_origin += z[i] * qdd[i] + 2.0 * w_prev.cross(z[i] * qd[i]);
      w[i] = w_prev;
      alpha[i] = alpha_prev;
    } else {
      w[i] = w_prev + z[i] * qd[i];
      alpha[i] = alpha_prev + z[i] * qdd[i] + w_prev.cross(z[i] * qd[i]);
    }
    const RigidBodyInertia& b = bodies_[static_cast<std::size_t>(i)];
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
  const Eigen::Vector3d p_tip = kinematics_.forward(q).translation();
  Eigen::Vector3d f_next = -tip_load.head<3>();  // the arm pushes back on whatever loads its tip
  Eigen::Vector3d n_next = -tip_load.tail<3>();
  Eigen::Vector3d p_next = p_tip;
  for (int i = n - 1; i >= 0; --i) {
    const Eigen::Vector3d f_i = force[i] + f_next;
    const Eigen::Vector3d n_i = moment[i] + (com[i] - p[i]).cross(force[i]) + n_next + (p_next - p[i]).cross(f_next);
    tau[i] = z[i].dot(kinematics_.isPrismatic(i) ? f_i : n_i);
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

Eigen::MatrixXd ArmDynamics::massMatrix(const Eigen::VectorXd& q) const {
  check(q, "q");
  const int n = dof();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i) m.col(i) = inverseDynamics(q, zero, Eigen::VectorXd::Unit(n, i), Eigen::Vector3d::Zero());
  return m;
}

double ArmDynamics::potentialEnergy(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const {
  check(q, "q");
  const auto f = kinematics_.movingFrames(q);
  double v = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) v -= bodies_[i].mass * gravity.dot(f[i] * bodies_[i].com);
  return v;
}

}  // namespace baxter_pivoting
