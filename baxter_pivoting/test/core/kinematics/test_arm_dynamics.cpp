// ArmDynamics: a pendulum by hand, gravity torques against finite differences of the potential
// energy, the power balance tau . qd = dE/dt (checks the inertial and Coriolis terms), and tip
// loads against ArmKinematics' independent Jacobian.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using baxter_pivoting::ArmDynamics;
using baxter_pivoting::ArmKinematics;

namespace {

const Eigen::Vector3d kG(0.0, 0.0, -9.81);

const std::string& urdf() { return baxter_pivoting::testing::baxterUrdf(); }

// One link turning about the base's y axis, its mass m at x = l (and a fixed child of mass m2 at
// x = l2, to check that fixed children are carried).
std::string pendulum(double m, double l, double iyy, double m2 = 0.0, double l2 = 0.0) {
  std::ostringstream os;
  os << "<robot name='p'><link name='base'/>"
     << "<link name='arm'><inertial><origin xyz='" << l << " 0 0'/><mass value='" << m << "'/>"
     << "<inertia ixx='0.001' ixy='0' ixz='0' iyy='" << iyy << "' iyz='0' izz='0.001'/></inertial></link>"
     << "<joint name='j' type='revolute'><parent link='base'/><child link='arm'/><axis xyz='0 1 0'/>"
     << "<limit lower='-3' upper='3' velocity='1' effort='10'/></joint>"
     << "<link name='tip'/><joint name='t' type='fixed'><parent link='arm'/><child link='tip'/><origin xyz='" << 2 * l
     << " 0 0'/></joint>";
  if (m2 > 0.0)
    os << "<link name='weight'><inertial><origin xyz='0 0 0'/><mass value='" << m2 << "'/>"
       << "<inertia ixx='0' ixy='0' ixz='0' iyy='0' iyz='0' izz='0'/></inertial></link>"
       << "<joint name='w' type='fixed'><parent link='arm'/><child link='weight'/><origin xyz='" << l2
       << " 0 0'/></joint>";
  os << "</robot>";
  return os.str();
}

Eigen::VectorXd v1(double x) { return Eigen::VectorXd::Constant(1, x); }

Eigen::VectorXd randomQ(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) q[i] = u(rng);
  q[3] = std::abs(q[3]) + 0.1;  // e1 lower limit -0.05
  return q;
}

// Kinetic energy 1/2 qd^T M qd, M's columns the inverse dynamics without gravity (massMatrix).
double kinetic(const ArmDynamics& d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return 0.5 * qd.dot(d.massMatrix(q) * qd);
}

}  // namespace

TEST(ArmDynamics, PendulumByHand) {
  const double m = 2.0, l = 0.3, iyy = 0.05;
  const auto d = ArmDynamics::fromUrdf(pendulum(m, l, iyy), "base", "tip");
  ASSERT_EQ(d.dof(), 1);
  EXPECT_DOUBLE_EQ(d.carriedMass(), m);
  // Turning about +y by q takes +x towards -z: the centre of mass sits at (l cos q, 0, -l sin q) and
  // holding it takes tau = -m g l cos q.
  for (const double q : {0.0, 0.4, -1.0, 1.5}) {
    EXPECT_NEAR(d.gravityTorques(v1(q), kG)[0], -m * 9.81 * l * std::cos(q), 1e-9) << q;
  }
  // No gravity: tau = (I_yy + m l^2) qdd, and a steady spin needs no torque.
  EXPECT_NEAR(d.inverseDynamics(v1(0.3), v1(0.0), v1(2.0), Eigen::Vector3d::Zero())[0], (iyy + m * l * l) * 2.0, 1e-9);
  EXPECT_NEAR(d.inverseDynamics(v1(0.3), v1(5.0), v1(0.0), Eigen::Vector3d::Zero())[0], 0.0, 1e-9);
}

TEST(ArmDynamics, FixedChildrenAreCarried) {
  const auto d = ArmDynamics::fromUrdf(pendulum(2.0, 0.3, 0.05, 1.0, 0.5), "base", "tip");
  EXPECT_DOUBLE_EQ(d.carriedMass(), 3.0);
  EXPECT_NEAR(d.gravityTorques(v1(0.0), kG)[0], -9.81 * (2.0 * 0.3 + 1.0 * 0.5), 1e-9);
}

TEST(ArmDynamics, BaxterCarriesTheUrdfMasses) {
  ASSERT_FALSE(urdf().empty()) << "urdf/baxter_arms.urdf not found";
  const auto d = ArmDynamics::fromUrdf(urdf(), "base", "left_gripper");
  ASSERT_EQ(d.dof(), 7);
  // baxter.urdf's seven arm links and hand, the electric gripper's 0.3 kg and its two 0.03 kg fingers
  // (off-chain joints, carried at their zero position).
  const double links = 5.70044 + 3.22698 + 4.31272 + 2.07206 + 2.24665 + 1.60979 + 0.35093 + 0.19125;
  EXPECT_NEAR(d.carriedMass(), links + 0.3 + 2 * 0.03, 1e-9);
  const auto k = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0).finished();
  EXPECT_LT((d.tipPose(q).matrix() - k.forward(q).matrix()).norm(), 1e-12);
}

TEST(ArmDynamics, GravityTorquesAreThePotentialEnergysGradient) {
  const auto d = ArmDynamics::fromUrdf(urdf(), "base", "left_gripper");
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomQ(rng);
    const Eigen::VectorXd tau = d.gravityTorques(q, kG);
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double fd = (d.potentialEnergy(qp, kG) - d.potentialEnergy(qm, kG)) / (2 * h);
      EXPECT_NEAR(tau[i], fd, 1e-6) << "joint " << i << " trial " << trial;
    }
    // s0 turns about the vertical: gravity never loads it.
    EXPECT_NEAR(tau[0], 0.0, 1e-9);
  }
  // Not a trivially zero model: the shoulder holds several N m at neutral.
  const Eigen::VectorXd neutral = (Eigen::VectorXd(7) << 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0).finished();
  EXPECT_GT(std::abs(d.gravityTorques(neutral, kG)[1]), 5.0);
}

TEST(ArmDynamics, PowerEqualsTheRateOfEnergy) {
  // tau . qd = d/dt (kinetic + potential) along q(t) = q0 + qd t + qdd t^2 / 2: checks M, the
  // Coriolis terms and gravity together.
  const auto d = ArmDynamics::fromUrdf(urdf(), "base", "left_gripper");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q0 = randomQ(rng);
    Eigen::VectorXd qd(7), qdd(7);
    for (int i = 0; i < 7; ++i) {
      qd[i] = u(rng);
      qdd[i] = u(rng);
    }
    const double h = 1e-5;
    auto energy = [&](double t) {
      const Eigen::VectorXd q = q0 + qd * t + 0.5 * qdd * t * t;
      return kinetic(d, q, qd + qdd * t) + d.potentialEnergy(q, kG);
    };
    const double rate = (energy(h) - energy(-h)) / (2 * h);
    const double power = d.inverseDynamics(q0, qd, qdd, kG).dot(qd);
    EXPECT_NEAR(power, rate, 1e-5 * (1.0 + std::abs(power))) << "trial " << trial;
  }
}

TEST(ArmDynamics, TipLoadIsJacobianTransposed) {
  const auto d = ArmDynamics::fromUrdf(urdf(), "base", "left_gripper");
  const auto k = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  std::mt19937 rng(7);
  const Eigen::VectorXd q = randomQ(rng);
  Eigen::Matrix<double, 6, 1> load;
  load << 1.0, -2.0, -9.0, 0.3, 0.1, -0.2;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd with = d.inverseDynamics(q, zero, zero, kG, load);
  const Eigen::VectorXd without = d.gravityTorques(q, kG);
  EXPECT_LT((with - without + k.jacobian(q).transpose() * load).norm(), 1e-9);
}

TEST(ArmDynamics, PrismaticJointsPushAlongTheirAxis) {
  // A turntable about z carrying a 1 kg point mass on a radial slider (prismatic along x) at r = q2:
  // tau1 = m (r^2 qdd1 + 2 r qd2 qd1) and the slider's force m (qdd2 - r qd1^2); gravity loads neither.
  const std::string urdf =
      "<robot name='s'><link name='base'/><link name='turn'/>"
      "<link name='slider'><inertial><origin xyz='0 0 0'/><mass value='1'/>"
      "<inertia ixx='0' ixy='0' ixz='0' iyy='0' iyz='0' izz='0'/></inertial></link>"
      "<joint name='a' type='continuous'><parent link='base'/><child link='turn'/><axis xyz='0 0 1'/></joint>"
      "<joint name='b' type='prismatic'><parent link='turn'/><child link='slider'/><axis xyz='1 0 0'/>"
      "<limit lower='0' upper='1' velocity='1' effort='10'/></joint></robot>";
  const auto d = ArmDynamics::fromUrdf(urdf, "base", "slider");
  ASSERT_EQ(d.dof(), 2);
  const Eigen::Vector2d q(0.3, 0.4), qd(2.0, 0.3), qdd(1.5, -0.7);
  const Eigen::VectorXd tau = d.inverseDynamics(q, qd, qdd, kG);
  EXPECT_NEAR(tau[0], 0.16 * 1.5 + 2 * 0.4 * 0.3 * 2.0, 1e-12);
  EXPECT_NEAR(tau[1], -0.7 - 0.4 * 4.0, 1e-12);
  // Gravity along the slider (+x at q1 = 0): the slider holds m g against it, the turntable nothing.
  const Eigen::VectorXd hold = d.gravityTorques(Eigen::Vector2d(0.0, 0.2), Eigen::Vector3d(9.81, 0.0, 0.0));
  EXPECT_NEAR(hold[1], -9.81, 1e-12);
  EXPECT_NEAR(hold[0], 0.0, 1e-12);
}

TEST(ArmDynamics, BadInputThrows) {
  EXPECT_THROW(ArmDynamics::fromUrdf("", "base", "left_gripper"), std::invalid_argument);
  EXPECT_THROW(ArmDynamics::fromUrdf("<robot", "base", "left_gripper"), std::invalid_argument);
  EXPECT_THROW(ArmDynamics::fromUrdf(urdf(), "base", "nowhere"), std::invalid_argument);
  EXPECT_THROW(ArmDynamics::fromUrdf(urdf(), "left_gripper", "base"), std::invalid_argument);
  const auto d = ArmDynamics::fromUrdf(urdf(), "base", "left_gripper");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  EXPECT_THROW(d.gravityTorques(Eigen::VectorXd::Zero(6), kG), std::invalid_argument);
  Eigen::VectorXd bad = zero;
  bad[2] = std::nan("");
  EXPECT_THROW(d.inverseDynamics(zero, bad, zero, kG), std::invalid_argument);
  EXPECT_THROW(d.gravityTorques(zero, Eigen::Vector3d(0, 0, INFINITY)), std::invalid_argument);
}
