// Stage 1's law (stage1_law.h) against a one-joint arm and Baxter's kinematics: law kEq7 lets the
// pivot point move along the tool and keeps the pivot plane, the grip torque sets the ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"

#include "stage1_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::stage1_test;

TEST(VelocityEnvelopeLever, LawEq7LetsThePivotPointMoveAlongTheTool) {
  // At theta = 1 a pure rotation still gives Eq. 7 w (L cos theta + r) / r: the pivot point's
  // velocity along the tool does not turn it. Law kEq7 finds that motion; the joint binds at 2 rad/s.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.law = Stage1Law::kEq7;
  for (double theta : {0.0, 1.0}) {
    const double expected = kJointSpeed * (kLever * std::cos(theta) + kRadius) / kRadius;
    for (int dir : {1, -1}) {
      const EnvelopePoint p = maxInitialVelocity(arm, setup, theta, dir, 40.0, 0.001);
      EXPECT_NEAR(p.max_velocity, expected, 0.01) << theta << " " << dir;
      EXPECT_EQ(p.binding.limit, Stage1Limit::kJointVelocity);
      EXPECT_NEAR(p.at_limit.delivered, dir * p.max_velocity, 0.01 * expected);
    }
  }
}

TEST(VelocityEnvelopeLever, GripTorqueSetsTheRampOfTheGrippedTool) {
  // About the accelerating pivot the gripped tool needs J alpha + m r a_perp: at theta = 0 a
  // rotation at w gives alpha = dw/dt and a_perp = L dw/dt, so the cosine ramp to w must last
  // (pi / 2) w (J + m r L) / torque.
  const ArmKinematics arm = ArmKinematics::fromUrdf(lever(3.0), "base", "tip");
  Stage1Setup setup = leverSetup();
  setup.stage1.joint_accelerations.clear();
  setup.stage1.max_grip_torque = 0.02;
  setup.tool_mass = 0.05;
  setup.tool_inertia = 0.0001;
  const double theta_dot0 = 8.0, w = kRadius * theta_dot0 / (kLever + kRadius);
  const double j = 0.0001 + 0.05 * kRadius * kRadius;
  EXPECT_NEAR(stage1RampTime(arm, setup, 0.0, theta_dot0), 0.5 * M_PI * w * (j + 0.05 * kRadius * kLever) / 0.02, 1e-4);
}

TEST(VelocityEnvelopeBaxter, LawEq7GivesEq7AndKeepsThePivotPlane) {
  // The joint velocities law kEq7 commands, mapped through the kinematics' own Jacobian: Eq. 7's
  // theta_dot_0, nothing along the pivot axis, no tilt; and more than the fixed twist delivers.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxterUrdf(), "base", "left_gripper");
  Stage1Setup eq7 = baxterEq7Setup(0.084);
  for (double theta : {0.0, 0.5, 1.0}) {
    for (double v : {12.0, -12.0}) {
      double scale = 0.0;
      const Eigen::VectorXd qd = stage1JointVelocities(arm, eq7.start_pose, eq7, theta, v, 1.0, &scale);
      EXPECT_EQ(scale, 1.0);
      const Eigen::Matrix<double, 6, 1> twist = arm.jacobianAt(eq7.start_pose, eq7.tip_T_pivot) * qd;
      const Eigen::Matrix3d r = (arm.forward(eq7.start_pose) * eq7.tip_T_pivot).linear().transpose();
      const Eigen::Vector3d lin = r * twist.head<3>(), ang = r * twist.tail<3>();
      EXPECT_NEAR(angularVelocityFromGripper(lin.x(), lin.y(), ang.z(), theta, 0.084), v, 1e-3 * std::abs(v));
      EXPECT_NEAR(lin.z(), 0.0, 1e-4);
      EXPECT_NEAR(ang.x(), 0.0, 1e-3);
      EXPECT_NEAR(ang.y(), 0.0, 1e-3);
    }
    for (int dir : {1, -1}) {
      const EnvelopePoint free_law = maxInitialVelocity(arm, eq7, theta, dir);
      const EnvelopePoint fixed = maxInitialVelocity(arm, baxterSetup(0.084), theta, dir);
      EXPECT_GE(free_law.max_velocity, fixed.max_velocity) << theta << " " << dir;
      EXPECT_TRUE(checkStage1(arm, eq7, theta, dir * free_law.max_velocity).feasible);
    }
  }
}
