// Unit tests for the reach's fallbacks (reach_fallback.h) on Baxter's left arm: the choice between
// the orders, and which runs with the wrist at its limits or the pose out of reach.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/reach_fallback.h"

#include "reach_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::reach_test;
namespace bt = baxter_pivoting::testing;

TEST(ChooseFallback, TheShorterOfTheOrdersThatCanRun) {
  FallbackOption rtp, ptr;
  rtp.feasible = ptr.feasible = true;
  rtp.motion_time = 1.0;
  ptr.motion_time = 3.0;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kReachThenPivot);
  rtp.motion_time = 4.0;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kPivotThenReach);
  rtp.motion_time = 3.0;  // a tie: pivot in the plane the tool ends in
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kReachThenPivot);
  // Only one can run: that one, however long.
  rtp.motion_time = 100.0;
  ptr.feasible = false;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kReachThenPivot);
  rtp.feasible = false;
  ptr.feasible = true;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kPivotThenReach);
  ptr.feasible = false;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kNone);
  EXPECT_EQ(toString(ReachFallback::kReachThenPivot), "reach then pivot");
  EXPECT_EQ(toString(ReachFallback::kPivotThenReach), "pivot then reach");
  EXPECT_EQ(toString(ReachFallback::kNone), "");
}

namespace {
/// The start pose with the wrist pitch w1 `margin` rad inside its lower (or upper) limit.
Eigen::VectorXd startPoseWithW1AtLimit(bool upper, double margin = 0.02) {
  Eigen::VectorXd q = bt::executorStartPose();
  const JointLimits& l = arm().limits()[5];
  q[5] = upper ? l.upper - margin : l.lower + margin;
  return q;
}
constexpr double kPlannedVelocity = 16.24;  // 0 -> 0.52 at known friction (e2e_reach_limits)
}  // namespace

TEST(ReachFallbacks, AtTheLowerWristLimitStage1FromThePoseRunsWhereTheReachCannotEndInIt) {
  // Stage 1 towards larger angles turns w1 up: a reach must come into the pose from below, past
  // w1's lower limit, but stage 1 from the pose itself turns away from it.
  const Eigen::VectorXd at_pose = startPoseWithW1AtLimit(false);
  const Eigen::Isometry3d pose = arm().forward(at_pose);
  ReachSettings settings;
  settings.ik_seeds = {bt::executorStartPose()};
  for (const Eigen::VectorXd& from : {at_pose, bt::executorStartPose()}) {
    const ReachPlan combined = planReach(arm(), from, pose, eq7Setup(), kTheta, kPlannedVelocity, settings);
    EXPECT_FALSE(combined.feasible);
    EXPECT_EQ(combined.limit, ReachLimit::kJointPosition) << combined.reason;
    EXPECT_NE(combined.reason.find("left_w1"), std::string::npos) << combined.reason;
  }
  // Already at the pose: pivoting there and settling back costs a fraction of the trip to the start
  // pose and back.
  const FallbackOption rtp = planReachThenPivot(arm(), at_pose, pose, eq7Setup(), kTheta, kPlannedVelocity, settings);
  const FallbackOption ptr =
      planPivotThenReach(arm(), at_pose, pose, eq7Setup(), kTheta, kPlannedVelocity, kResetVelocities, 1.5, settings);
  ASSERT_TRUE(rtp.feasible) << rtp.problem;
  ASSERT_TRUE(ptr.feasible) << ptr.problem;
  EXPECT_LT((rtp.target - at_pose).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(rtp.motion_time, 1.5);
  EXPECT_GT(ptr.motion_time, 2.0 * rtp.motion_time);
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kReachThenPivot);
  // The IK of the last move finds the pose.
  EXPECT_LT(poseError(arm().forward(ptr.target), pose).position, 1e-3);
}

TEST(ReachFallbacks, AtTheUpperWristLimitOnlyPivotThenReachRuns) {
  // Stage 1 from the pose would turn w1 past its upper limit: the pivot must happen elsewhere.
  const Eigen::VectorXd at_pose = startPoseWithW1AtLimit(true);
  const Eigen::Isometry3d pose = arm().forward(at_pose);
  ReachSettings settings;
  settings.ik_seeds = {bt::executorStartPose()};
  const FallbackOption rtp = planReachThenPivot(arm(), at_pose, pose, eq7Setup(), kTheta, kPlannedVelocity, settings);
  EXPECT_FALSE(rtp.feasible);
  EXPECT_NE(rtp.problem.find("stage 1 from the target pose"), std::string::npos) << rtp.problem;
  EXPECT_NE(rtp.problem.find("left_w1"), std::string::npos) << rtp.problem;
  const FallbackOption ptr =
      planPivotThenReach(arm(), at_pose, pose, eq7Setup(), kTheta, kPlannedVelocity, kResetVelocities, 1.5, settings);
  ASSERT_TRUE(ptr.feasible) << ptr.problem;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kPivotThenReach);
}

TEST(ReachFallbacks, APoseOutOfReachLeavesNeither) {
  const Eigen::Isometry3d far = movedGripper({1.5, 0.0, 0.0}, 0.0);
  const FallbackOption rtp =
      planReachThenPivot(arm(), bt::executorStartPose(), far, eq7Setup(), kTheta, kThetaDot0, ReachSettings());
  const FallbackOption ptr = planPivotThenReach(arm(), bt::executorStartPose(), far, eq7Setup(), kTheta, kThetaDot0,
                                                kResetVelocities, 1.5, ReachSettings());
  EXPECT_FALSE(rtp.feasible);
  EXPECT_FALSE(ptr.feasible);
  EXPECT_NE(rtp.problem.find("pose unreachable"), std::string::npos) << rtp.problem;
  EXPECT_NE(ptr.problem.find("pose unreachable"), std::string::npos) << ptr.problem;
  EXPECT_EQ(chooseFallback(rtp, ptr), ReachFallback::kNone);
  EXPECT_THROW(planPivotThenReach(arm(), bt::executorStartPose(), far, eq7Setup(), kTheta, kThetaDot0,
                                  std::vector<double>(7, 0.0), 1.5, ReachSettings()),
               std::invalid_argument);
  EXPECT_THROW(planPivotThenReach(arm(), bt::executorStartPose(), far, eq7Setup(), kTheta, kThetaDot0,
                                  std::vector<double>(6, 0.6), 1.5, ReachSettings()),
               std::invalid_argument)
      << "one velocity per joint";
  EXPECT_THROW(planReachThenPivot(arm(), Eigen::VectorXd::Zero(3), far, eq7Setup(), kTheta, kThetaDot0, ReachSettings()),
               std::invalid_argument);
}
