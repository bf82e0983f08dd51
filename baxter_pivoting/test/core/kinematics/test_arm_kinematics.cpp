// ArmKinematics against the fact sheet's reference values (shared/reference/baxter_interface.md §3),
// finite differences, and the limits of the damped least-squares map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using baxter_pivoting::ArmKinematics;

namespace {

const std::string& urdf() { return baxter_pivoting::testing::baxterUrdf(); }

Eigen::VectorXd vec7(double a, double b, double c, double d, double e, double f, double g) {
  Eigen::VectorXd q(7);
  q << a, b, c, d, e, f, g;
  return q;
}

void expectPose(const Eigen::Isometry3d& t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q_expected) {
  EXPECT_NEAR((t.translation() - p).norm(), 0.0, 2e-5) << t.translation().transpose();
  const Eigen::Quaterniond q(t.linear());
  EXPECT_NEAR(std::abs(q.dot(q_expected.normalized())), 1.0, 1e-8)
      << q.coeffs().transpose() << " vs " << q_expected.coeffs().transpose();
}

}  // namespace

TEST(ArmKinematics, ChainHasBaxterJointsAndLimits) {
  ASSERT_FALSE(urdf().empty()) << "urdf/baxter_arms.urdf not found";
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const std::vector<std::string> names{"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"};
  EXPECT_EQ(arm.jointNames(), names);
  ASSERT_EQ(arm.limits().size(), 7u);
  EXPECT_NEAR(arm.limits()[1].lower, -2.147, 1e-12);
  EXPECT_NEAR(arm.limits()[1].upper, 1.047, 1e-12);
  EXPECT_NEAR(arm.limits()[3].lower, -0.05, 1e-12);
  EXPECT_NEAR(arm.limits()[5].lower, -1.57079632679, 1e-12);
  EXPECT_DOUBLE_EQ(arm.limits()[0].velocity, 1.5);
  EXPECT_DOUBLE_EQ(arm.limits()[6].velocity, 4.0);
}

TEST(ArmKinematics, ReferenceForwardKinematicsLeft) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  expectPose(arm.forward(Eigen::VectorXd::Zero(7)), {0.90897, 1.10398, 0.32098},
             Eigen::Quaterniond(0.65328, -0.27060, 0.65328, 0.27060));
  expectPose(arm.forward(vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0)), {0.64626, 0.84126, 0.06262},
             Eigen::Quaterniond(0.05116, -0.38210, 0.92246, 0.02119));
}

TEST(ArmKinematics, RightArmMirrorsLeft) {
  const auto right = ArmKinematics::fromUrdf(urdf(), "base", "right_gripper");
  EXPECT_EQ(right.jointNames().front(), "right_s0");
  expectPose(right.forward(vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0)), {0.64626, -0.84126, 0.06262},
             Eigen::Quaterniond(0.05116, 0.38210, 0.92246, -0.02119));
}

TEST(ArmKinematics, JointAxesAtZeroMatchSheet) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const auto jac = arm.jacobian(Eigen::VectorXd::Zero(7));
  const double h = std::sqrt(0.5);
  const Eigen::Vector3d pitch(-h, h, 0), roll(h, h, 0);
  EXPECT_NEAR((jac.block<3, 1>(3, 0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-5);
  for (int i : {1, 3, 5}) EXPECT_NEAR((jac.block<3, 1>(3, i) - pitch).norm(), 0.0, 1e-5) << "joint " << i;
  for (int i : {2, 4, 6}) EXPECT_NEAR((jac.block<3, 1>(3, i) - roll).norm(), 0.0, 1e-5) << "joint " << i;
}

TEST(ArmKinematics, WristRollColumnHasNoLinearPartAtNeutral) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const auto jac = arm.jacobian(vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0));
  EXPECT_LT((jac.block<3, 1>(0, 6).norm()), 1e-12);
}

TEST(ArmKinematics, JacobianMatchesFiniteDifferences) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translate(Eigen::Vector3d(0.01, -0.02, -0.015));
  offset.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = u(rng) * 1.5;
    for (bool at_point : {false, true}) {
      const Eigen::Isometry3d tp = at_point ? offset : Eigen::Isometry3d::Identity();
      const auto jac = at_point ? arm.jacobianAt(q, tp) : arm.jacobian(q);
      for (int i = 0; i < 7; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Isometry3d tp_plus = arm.forward(qp) * tp, tp_minus = arm.forward(qm) * tp;
        const Eigen::Vector3d v = (tp_plus.translation() - tp_minus.translation()) / (2 * h);
        const Eigen::AngleAxisd dr(tp_plus.linear() * tp_minus.linear().transpose());
        const Eigen::Vector3d w = dr.axis() * dr.angle() / (2 * h);
        EXPECT_NEAR((jac.block<3, 1>(0, i) - v).norm(), 0.0, 1e-6) << "trial " << trial << " joint " << i;
        EXPECT_NEAR((jac.block<3, 1>(3, i) - w).norm(), 0.0, 1e-6) << "trial " << trial << " joint " << i;
      }
    }
  }
}

TEST(ArmKinematics, DampedLeastSquaresReproducesFeasibleTwist) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const Eigen::VectorXd q = vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0);
  Eigen::Matrix<double, 6, 1> twist;
  twist << 0.05, -0.03, 0.02, 0.1, 0.0, -0.2;
  double scale = 0.0;
  const Eigen::VectorXd qd = arm.twistToJointVelocities(q, twist, 1e-4, 0.5, &scale);
  EXPECT_DOUBLE_EQ(scale, 1.0);
  EXPECT_NEAR((arm.jacobian(q) * qd - twist).norm(), 0.0, 1e-5);
}

TEST(ArmKinematics, DampedLeastSquaresRespectsVelocityLimits) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  const Eigen::VectorXd q = vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0);
  Eigen::Matrix<double, 6, 1> twist;
  twist << 3.0, -2.0, 1.0, 0.0, 0.0, 0.0;  // far beyond what 1.5 rad/s shoulders give
  double scale = 1.0;
  const Eigen::VectorXd qd = arm.twistToJointVelocities(q, twist, 1e-4, 0.0, &scale);
  EXPECT_LT(scale, 1.0);
  EXPECT_GT(scale, 0.0);
  bool some_at_limit = false;
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE(std::abs(qd[i]), arm.limits()[i].velocity + 1e-12);
    some_at_limit |= std::abs(std::abs(qd[i]) - arm.limits()[i].velocity) < 1e-9;
  }
  EXPECT_TRUE(some_at_limit) << "the scale is the largest feasible one";
  // The direction of the twist is kept.
  const Eigen::Matrix<double, 6, 1> achieved = arm.jacobian(q) * qd;
  EXPECT_NEAR((achieved - scale * twist).norm() / (scale * twist.norm()), 0.0, 1e-4);
}

TEST(ArmKinematics, DampedLeastSquaresStopsBeforePositionLimit) {
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  Eigen::VectorXd q = vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0);
  q[3] = arm.limits()[3].lower + 0.01;  // elbow almost straight
  // Move so the elbow straightens further: the twist of the elbow joint alone, downward.
  const Eigen::Matrix<double, 6, 1> twist = arm.jacobian(q).col(3) * -0.5;
  const double horizon = 0.2;
  double scale = 1.0;
  const Eigen::VectorXd qd = arm.twistToJointVelocities(q, twist, 1e-4, horizon, &scale);
  EXPECT_LT(scale, 1.0);
  for (int i = 0; i < 7; ++i) {
    const double after = q[i] + qd[i] * horizon;
    EXPECT_GE(after, arm.limits()[i].lower - 1e-9) << "joint " << i;
    EXPECT_LE(after, arm.limits()[i].upper + 1e-9) << "joint " << i;
  }
}

TEST(ArmKinematics, BadInputThrows) {
  EXPECT_THROW(ArmKinematics::fromUrdf("", "base", "left_gripper"), std::invalid_argument);
  EXPECT_THROW(ArmKinematics::fromUrdf("<robot", "base", "left_gripper"), std::invalid_argument);
  EXPECT_THROW(ArmKinematics::fromUrdf(urdf(), "base", "no_such_link"), std::invalid_argument);
  EXPECT_THROW(ArmKinematics::fromUrdf(urdf(), "left_gripper", "base"), std::invalid_argument);
  const auto arm = ArmKinematics::fromUrdf(urdf(), "base", "left_gripper");
  EXPECT_THROW(arm.forward(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[2] = NAN;
  EXPECT_THROW(arm.jacobian(q), std::invalid_argument);
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  EXPECT_THROW(arm.twistToJointVelocities(Eigen::VectorXd::Zero(7), twist, -1.0, 0.1, nullptr), std::invalid_argument);
  twist[0] = NAN;
  EXPECT_THROW(arm.twistToJointVelocities(Eigen::VectorXd::Zero(7), twist, 0.01, 0.1, nullptr), std::invalid_argument);
}
