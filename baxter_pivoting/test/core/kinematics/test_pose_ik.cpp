// Unit tests for the pose IK (pose_ik.h) on Baxter's left arm from the executor's start pose.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/kinematics/pose_ik.h"

#include "../execution/reach_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::reach_test;
namespace bt = baxter_pivoting::testing;

TEST(PoseError, MetresAndRadians) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  b.translation() = Eigen::Vector3d(0.03, 0.04, 0.0);
  b.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const PoseError e = poseError(a, b);
  EXPECT_NEAR(e.position, 0.05, 1e-12);
  EXPECT_NEAR(e.orientation, 0.3, 1e-12);
}

TEST(SolvePoseIk, ReachesAPoseAwayFromTheSeedWithinTheLimits) {
  const Eigen::Isometry3d target = movedGripper(kAway, 0.5);
  const IkSolution s = solvePoseIk(arm(), bt::executorStartPose(), target, IkSettings());
  ASSERT_TRUE(s.converged);
  const PoseError e = poseError(arm().forward(s.q), target);
  EXPECT_LT(e.position, 1e-4);
  EXPECT_LT(e.orientation, 1e-3);
  for (int i = 0; i < arm().dof(); ++i) {
    EXPECT_GE(s.q[i], arm().limits()[static_cast<std::size_t>(i)].lower);
    EXPECT_LE(s.q[i], arm().limits()[static_cast<std::size_t>(i)].upper);
  }
}

TEST(SolvePoseIk, AFarPoseDoesNotConverge) {
  const IkSolution s = solvePoseIk(arm(), bt::executorStartPose(), movedGripper({1.5, 0.0, 0.0}, 0.0), IkSettings());
  EXPECT_FALSE(s.converged);
  EXPECT_GT(s.error.position, 0.3);
}

TEST(SolvePoseIk, RejectsBadInput) {
  EXPECT_THROW(solvePoseIk(arm(), Eigen::VectorXd::Zero(3), movedGripper(kAway, 0.0), IkSettings()),
               std::invalid_argument);
  Eigen::Isometry3d nan = movedGripper(kAway, 0.0);
  nan.translation().x() = std::nan("");
  EXPECT_THROW(solvePoseIk(arm(), bt::executorStartPose(), nan, IkSettings()), std::invalid_argument);
}
