// Unit tests for the reach whose final segment is stage 1 (reach_motion.h), on Baxter's left arm
// with the executor's start pose and config/robot.yaml's stage-1 law (eq7) and limits: the
// trajectory's end (pose and velocity), the limits at every sample, and the named limit of an
// infeasible reach.
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/execution/grip_torque.h"
#include "baxter_pivoting/execution/reach_motion.h"
#include "baxter_pivoting/kinematics/stage1_check.h"

#include "reach_test_helpers.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::reach_test;
namespace bt = baxter_pivoting::testing;

class PlannedReach : public ::testing::Test {
 protected:
  void SetUp() override {
    target_ = movedGripper(kAway, 0.5);
    plan_ = planReach(arm(), bt::executorStartPose(), target_, eq7Setup(), kTheta, kThetaDot0, ReachSettings());
    ASSERT_TRUE(plan_.feasible) << plan_.reason;
    samples_ = sampleReach(arm(), plan_, eq7Setup(), ReachSettings(), kTheta, kThetaDot0, 0.002);
    ASSERT_GT(samples_.size(), 10u);
  }
  Eigen::Isometry3d target_;
  ReachPlan plan_;
  std::vector<ReachSample> samples_;
};

TEST_F(PlannedReach, StartsWhereTheArmIsAndComesToRestAtThePose) {
  EXPECT_LT((samples_.front().position - bt::executorStartPose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(samples_.front().velocity.isZero(1e-12));
  // The stop command goes out at the last sample; each joint then brakes at its limit.
  const ReachSample& last = samples_.back();
  EXPECT_TRUE(last.final_segment);
  EXPECT_LT((last.position - plan_.stop).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::VectorXd rest = restAfterStop(last.position, last.velocity, kJointAccelerations);
  const PoseError e = poseError(arm().forward(rest), target_);
  EXPECT_LT(e.position, 0.001);
  EXPECT_LT(e.orientation, 0.01);
  // The stop is not negligible: without the compensation the arm would overshoot the pose.
  const PoseError uncompensated =
      poseError(arm().forward(restAfterStop(plan_.target, last.velocity, kJointAccelerations)), target_);
  EXPECT_GT(uncompensated.position + uncompensated.orientation, 0.002);
}

TEST_F(PlannedReach, EndsWithTheStage1VelocityThatGivesThetaDot0) {
  const ReachSample& last = samples_.back();
  EXPECT_LT((last.velocity - plan_.end_velocity).cwiseAbs().maxCoeff(), 1e-6);
  // Eq. 7 from the joints' velocity at the stop command, through the pivot frame (algorithm1.h).
  const Eigen::Isometry3d tip_T_pivot = bt::baxterTipToPivot();
  const Twist pivot_twist = arm().jacobianAt(last.position, tip_T_pivot) * last.velocity;
  const Eigen::Matrix3d base_R_pivot = (arm().forward(last.position) * tip_T_pivot).linear();
  const double delivered =
      initialVelocityFromPivotTwist(base_R_pivot, pivot_twist, kTheta, eq7Setup().couplingLength());
  EXPECT_NEAR(delivered, kThetaDot0, 0.02 * kThetaDot0);
}

TEST_F(PlannedReach, RespectsTheLimitsAtEverySampleAndHoldsTheToolBeforeTheFinalSegment) {
  const ReachSettings settings;
  const std::vector<JointLimits>& lim = arm().limits();
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    const ReachSample& s = samples_[k];
    for (int i = 0; i < arm().dof(); ++i) {
      const JointLimits& l = lim[static_cast<std::size_t>(i)];
      ASSERT_GE(s.position[i], l.lower) << "joint " << i << " at " << s.t << " s";
      ASSERT_LE(s.position[i], l.upper) << "joint " << i << " at " << s.t << " s";
      ASSERT_LE(std::abs(s.velocity[i]), l.velocity * (1.0 + 1e-9)) << "joint " << i << " at " << s.t << " s";
      if (!s.final_segment) {
        ASSERT_LE(std::abs(s.velocity[i]), settings.max_velocity * (1.0 + 1e-6));
      }
    }
    if (k == 0) continue;
    const ReachSample& p = samples_[k - 1];
    const double dt = s.t - p.t;
    if (dt <= 1e-9) continue;
    const Eigen::VectorXd a = (s.velocity - p.velocity) / dt;
    for (int i = 0; i < arm().dof(); ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      // The approach: gentle (the tool held by friction only); stage 1: the joints' own limits.
      const double bound = p.final_segment && s.final_segment ? kJointAccelerations[u] : settings.max_acceleration;
      if (p.final_segment != s.final_segment) continue;  // both segments start and end at rest
      ASSERT_LE(std::abs(a[i]), bound * 1.05) << "joint " << i << " at " << s.t << " s";
    }
  }
  // Before the final segment the arm is at rest at the via point.
  EXPECT_LT((plan_.via - samples_[0].position).norm(), 2.0);
  EXPECT_GT(plan_.approach_duration, 0.5);
}

namespace {

/// The largest torque the grip passes to the tool over samples [from, to) of a reach, from the pivot
/// frame's motion alone (forward kinematics, second differences of its position and of its angle
/// about the pivot axis): J alpha + m r (a - g) . r_perp, as approachGripTorque sums its parts.
double gripTorqueByDifferences(const std::vector<ReachSample>& s, std::size_t from, std::size_t to) {
  const Stage1Setup setup = eq7Setup();
  const double r = setup.tool_radius, m = setup.tool_mass;
  const double j = setup.tool_inertia + m * r * r;
  const Eigen::Vector3d r_perp(-std::sin(kTheta), std::cos(kTheta), 0.0);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  double largest = 0.0;
  for (std::size_t k = std::max<std::size_t>(from, 1); k + 1 < to && k + 1 < s.size(); ++k) {
    const double h0 = s[k].t - s[k - 1].t, h1 = s[k + 1].t - s[k].t;
    if (h0 <= 1e-9 || h1 <= 1e-9) continue;
    const Eigen::Isometry3d p0 = arm().forward(s[k - 1].position) * setup.tip_T_pivot;
    const Eigen::Isometry3d p1 = arm().forward(s[k].position) * setup.tip_T_pivot;
    const Eigen::Isometry3d p2 = arm().forward(s[k + 1].position) * setup.tip_T_pivot;
    const Eigen::Vector3d v0 = (p1.translation() - p0.translation()) / h0;
    const Eigen::Vector3d v1 = (p2.translation() - p1.translation()) / h1;
    const Eigen::Vector3d a = p1.linear().transpose() * ((v1 - v0) / (0.5 * (h0 + h1)));
    const auto yaw = [](const Eigen::Isometry3d& from_pose, const Eigen::Isometry3d& to_pose) {
      const Eigen::AngleAxisd d(from_pose.linear().transpose() * to_pose.linear());
      return d.angle() * d.axis().z();
    };
    const double alpha = (yaw(p1, p2) / h1 - yaw(p0, p1) / h0) / (0.5 * (h0 + h1));
    const Eigen::Vector3d g_pivot = p1.linear().transpose() * g;
    largest = std::max(largest, std::abs(j * alpha + m * r * a.dot(r_perp)) + std::abs(m * r * g_pivot.dot(r_perp)));
  }
  return largest;
}

}  // namespace

TEST_F(PlannedReach, TheApproachRunsIntoStage1WithoutStoppingAtTheViaPoint) {
  // Stage 1's ramp starts while the approach still decelerates: the arm never stops on the way.
  EXPECT_GE(plan_.blend_time, 0.25 * plan_.final_segment.ramp_time - 1e-12);
  EXPECT_LE(plan_.blend_time, plan_.final_segment.ramp_time + 1e-12);
  for (const ReachSample& s : samples_)
    if (s.t > 0.05 && s.t < samples_.back().t) {
      ASSERT_GT(s.velocity.cwiseAbs().maxCoeff(), 1e-3) << "at " << s.t << " s";
    }
  // Without the blend the same reach stops at the via point, and takes blend_time longer.
  ReachSettings stopping;
  stopping.max_blend = 0.0;
  const ReachPlan stopped = planReach(arm(), bt::executorStartPose(), target_, eq7Setup(), kTheta, kThetaDot0, stopping);
  ASSERT_TRUE(stopped.feasible) << stopped.reason;
  EXPECT_EQ(stopped.blend_time, 0.0);
  EXPECT_NEAR(stopped.duration() - plan_.duration(), plan_.blend_time, 0.02);
  const std::vector<ReachSample> s0 = sampleReach(arm(), stopped, eq7Setup(), stopping, kTheta, kThetaDot0, 0.002);
  bool rested = false;
  for (const ReachSample& s : s0)
    if (s.t > 0.05 && s.final_segment && s.velocity.isZero(1e-9)) rested = true;
  EXPECT_TRUE(rested);
  // Both end at the same stop command, with the same velocity.
  EXPECT_LT((s0.back().position - samples_.back().position).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((s0.back().velocity - samples_.back().velocity).cwiseAbs().maxCoeff(), 1e-5);
  // The grip passes no more torque to the tool where the two overlap than the limit, or than stage 1
  // alone needs there (its ramp is timed by the limit).
  std::size_t first = 0;
  while (first < samples_.size() && !samples_[first].final_segment) ++first;
  std::size_t last = first;
  while (last < samples_.size() && samples_[last].t - samples_[first].t <= plan_.blend_time + 0.004) ++last;
  std::size_t first0 = 0;
  while (first0 < s0.size() && !s0[first0].final_segment) ++first0;
  const double alone = gripTorqueByDifferences(s0, first0, first0 + (last - first));
  const double blended = gripTorqueByDifferences(samples_, first, last);
  EXPECT_GT(blended, 0.0);
  EXPECT_LE(blended, std::max(eq7Setup().stage1.max_grip_torque, alone) * 1.05);
  EXPECT_THROW(
      {
        ReachSettings bad;
        bad.max_blend = 1.5;
        planReach(arm(), bt::executorStartPose(), target_, eq7Setup(), kTheta, kThetaDot0, bad);
      },
      std::invalid_argument);
}

TEST(PlanReach, ATighterGripShortensTheBlend) {
  // The approach's deceleration adds to stage 1's ramp: with a grip that passes only what stage 1's
  // ramp needs alone, and an approach that brakes hard, less of them may overlap.
  const Eigen::Isometry3d target = movedGripper(kAway, 0.5);
  ReachSettings quick;
  quick.max_acceleration = 20.0;
  quick.max_velocity = 3.0;
  const ReachPlan loose = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, ReachSettings());
  const ReachPlan hard = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, quick);
  ASSERT_TRUE(loose.feasible) << loose.reason;
  ASSERT_TRUE(hard.feasible) << hard.reason;
  EXPECT_LT(hard.blend_time, loose.blend_time);
}

TEST(PlanReach, ATargetAtTheWristLimitNamesTheJointAndTheLimit) {
  // Stage 1 at theta = 0 swings the wrist pitch w1; with w1 at its limit in the direction stage 1
  // turns it, the stop would pass the limit.
  // 16.24 rad/s: what the planner asks for 0 -> 0.52 at known friction (e2e_reach_limits uses this pose).
  const Stage1Setup setup = eq7Setup();
  for (const double theta_dot0 : {kThetaDot0, 16.24}) {
    Eigen::VectorXd q = bt::executorStartPose();
    double scale = 1.0;
    const Eigen::VectorXd qd = stage1JointVelocities(arm(), q, setup, kTheta, theta_dot0, 1.0, &scale);
    const int w1 = 5;
    const JointLimits& l = arm().limits()[w1];
    ASSERT_GT(qd[w1], 0.0);
    q[w1] = l.upper - 0.02;
    const ReachPlan plan = planReach(arm(), bt::executorStartPose(), arm().forward(q), setup, kTheta, theta_dot0,
                                     ReachSettings());
    EXPECT_FALSE(plan.feasible);
    EXPECT_EQ(plan.limit, ReachLimit::kJointPosition) << plan.reason;
    EXPECT_EQ(plan.joint, w1) << plan.reason;
    EXPECT_NE(plan.reason.find("left_w1"), std::string::npos) << plan.reason;
    EXPECT_NE(plan.reason.find("position"), std::string::npos) << plan.reason;
    // The pose itself is reachable (the fallback moves there after pivoting elsewhere).
    EXPECT_TRUE(solvePoseIk(arm(), bt::executorStartPose(), arm().forward(q), IkSettings()).converged);
  }
}

TEST(PlanReach, APoseOutOfReachIsUnreachable) {
  const ReachPlan plan = planReach(arm(), bt::executorStartPose(), movedGripper({1.5, 0.0, 0.0}, 0.0), eq7Setup(),
                                   kTheta, kThetaDot0, ReachSettings());
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.limit, ReachLimit::kUnreachable);
  EXPECT_NE(plan.reason.find("pose unreachable"), std::string::npos) << plan.reason;
}

TEST(PlanReach, AnApproachLongerThanAllowedNamesTheDuration) {
  ReachSettings slow;
  slow.max_velocity = 0.05;
  slow.max_duration = 2.0;
  const ReachPlan plan =
      planReach(arm(), bt::executorStartPose(), movedGripper(kAway, 0.5), eq7Setup(), kTheta, kThetaDot0, slow);
  EXPECT_FALSE(plan.feasible);
  EXPECT_EQ(plan.limit, ReachLimit::kDuration) << plan.reason;
}

TEST(PlanReach, ATooFastPivotNamesTheVelocityOrStopLimit) {
  const ReachPlan plan = planReach(arm(), bt::executorStartPose(), movedGripper(kAway, 0.5), eq7Setup(), kTheta,
                                   80.0, ReachSettings());
  EXPECT_FALSE(plan.feasible);
  EXPECT_TRUE(plan.limit == ReachLimit::kJointVelocity || plan.limit == ReachLimit::kJointAcceleration) << plan.reason;
  EXPECT_GE(plan.joint, 0) << plan.reason;
}

TEST(PlanReach, OfTheSeedsTakesTheConfigurationWithTheShorterApproach) {
  // The arm is redundant: moving along the Jacobian's null space from the nearer configuration
  // (here the wrist, w1 nearly straight: w0 and w2 turning against each other) keeps the gripper at
  // the pose. A seed there finds that configuration, whose approach is longer; the nearer one must
  // be kept, in any order of the candidates.
  const Eigen::Isometry3d target = movedGripper(kAway, 0.5);
  const ReachPlan near = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, ReachSettings());
  ASSERT_TRUE(near.feasible) << near.reason;
  Eigen::VectorXd far_seed = near.target;
  for (int k = 0; k < 80; ++k) {
    const Eigen::MatrixXd j = arm().jacobian(far_seed);
    const Eigen::MatrixXd pinv = j.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::VectorXd n = (Eigen::MatrixXd::Identity(7, 7) - pinv * j) * Eigen::VectorXd::Unit(7, 4);
    far_seed += 0.01 * n.normalized();
    far_seed = solvePoseIk(arm(), far_seed, target, IkSettings()).q;  // undo the drift off the pose
  }
  const IkSolution far_ik = solvePoseIk(arm(), far_seed, target, IkSettings());
  ASSERT_TRUE(far_ik.converged);
  ASSERT_GT((far_ik.q - near.target).cwiseAbs().maxCoeff(), 0.3);
  // Farther from the start pose in the joint that moves most, so its approach would be longer.
  ASSERT_GT((far_ik.q - bt::executorStartPose()).cwiseAbs().maxCoeff(),
            (near.target - bt::executorStartPose()).cwiseAbs().maxCoeff() + 0.1);

  ReachSettings seeded;
  seeded.ik_seeds = {far_seed};
  const ReachPlan chosen = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, seeded);
  ASSERT_TRUE(chosen.feasible) << chosen.reason;
  EXPECT_NEAR(chosen.duration(), near.duration(), 1e-9);
  EXPECT_LT((chosen.target - near.target).cwiseAbs().maxCoeff(), 1e-9);

  // Seeded with the far configuration first and the start pose second, from the start pose: the
  // same nearer plan, whichever order the candidates come in.
  ReachSettings both;
  both.ik_seeds = {far_seed, bt::executorStartPose()};
  const ReachPlan from_both = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, both);
  ASSERT_TRUE(from_both.feasible) << from_both.reason;
  EXPECT_NEAR(from_both.duration(), near.duration(), 1e-9);
  // And a plan from the far side, seeded with the nearer configuration, is no longer than without.
  const ReachPlan far_only = planReach(arm(), far_seed, target, eq7Setup(), kTheta, kThetaDot0, ReachSettings());
  ReachSettings back;
  back.ik_seeds = {near.target};
  const ReachPlan from_far = planReach(arm(), far_seed, target, eq7Setup(), kTheta, kThetaDot0, back);
  ASSERT_TRUE(from_far.feasible) << from_far.reason;
  if (far_only.feasible) {
    EXPECT_LE(from_far.duration(), far_only.duration() + 1e-9);
  }
}

TEST(PlanReach, SlowsTheApproachWhereTheGripWouldNotHoldTheTool) {
  const Eigen::Isometry3d target = movedGripper(kAway, 0.5);
  const Stage1Setup setup = eq7Setup();  // max_grip_torque 0.028 N m
  ReachSettings quick;                   // limits the grip cannot follow
  quick.max_velocity = 50.0;
  quick.max_acceleration = 1000.0;
  const ReachPlan held = planReach(arm(), bt::executorStartPose(), target, setup, kTheta, kThetaDot0, quick);
  ASSERT_TRUE(held.feasible) << held.reason;
  const auto v = [](const Eigen::VectorXd& q) { return std::vector<double>(q.data(), q.data() + q.size()); };
  const JointMove unchecked(v(bt::executorStartPose()), v(held.via), quick.max_velocity, quick.max_acceleration);
  const GripTorque too_much = approachGripTorque(arm(), unchecked, setup, kTheta, quick.gravity);
  ASSERT_GT(too_much.motion + too_much.weight, 2.0 * setup.stage1.max_grip_torque);
  // The same path, slower, within the grip.
  EXPECT_GT(held.approach_duration, 1.4 * unchecked.duration());
  EXPECT_LE(held.approach_grip_torque, setup.stage1.max_grip_torque);
  EXPECT_GT(held.approach_grip_torque, 0.9 * setup.stage1.max_grip_torque);  // not slower than it must be
  EXPECT_LT(held.approach_acceleration, quick.max_acceleration);
  // The sampled approach is the slowed one.
  const std::vector<ReachSample> s = sampleReach(arm(), held, setup, quick, kTheta, kThetaDot0, 0.002);
  double approach_end = 0.0;
  for (const ReachSample& x : s)
    if (!x.final_segment) approach_end = x.t;
  EXPECT_NEAR(approach_end, held.approach_duration - held.blend_time, 0.003);
  // At the default (gentle) limits the grip does not bind: the settings' limits are used.
  const ReachPlan gentle = planReach(arm(), bt::executorStartPose(), target, setup, kTheta, kThetaDot0, ReachSettings());
  ASSERT_TRUE(gentle.feasible) << gentle.reason;
  EXPECT_EQ(gentle.approach_acceleration, ReachSettings().max_acceleration);
  EXPECT_LT(gentle.approach_grip_torque, setup.stage1.max_grip_torque);
  // A weight the grip cannot hold at this pose (ten times gravity, sideways: in the start pose's pivot
  // plane, m g r = 0.2 N m against 0.028) cannot be carried at any speed: named.
  ReachSettings heavy;
  heavy.gravity = Eigen::Vector3d(98.1, 0.0, 0.0);
  const ReachPlan dropped = planReach(arm(), bt::executorStartPose(), target, setup, kTheta, kThetaDot0, heavy);
  EXPECT_FALSE(dropped.feasible);
  EXPECT_EQ(dropped.limit, ReachLimit::kGripTorque);
  EXPECT_NE(dropped.reason.find("grip torque limit binds"), std::string::npos) << dropped.reason;
}

TEST(PlanReach, TheWristsOwnVelocityLimitShortensAWristBoundApproach) {
  // Stage 1 is a wrist flick: the approach winds w1 back by its travel, so a faster wrist shortens it.
  const Eigen::Isometry3d target = movedGripper(kAway, 0.5);
  ReachSettings uniform;
  ReachSettings wrist = uniform;
  wrist.joint_velocities = {0.6, 0.6, 0.6, 0.6, 2.0, 2.0, 2.0};
  const ReachPlan a = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, uniform);
  const ReachPlan b = planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, wrist);
  ASSERT_TRUE(a.feasible && b.feasible) << a.reason << b.reason;
  EXPECT_LE(b.approach_duration, a.approach_duration + 1e-9);
  // Every joint of the sampled approach within its own limit.
  for (const ReachSample& s : sampleReach(arm(), b, eq7Setup(), wrist, kTheta, kThetaDot0, 0.002)) {
    if (s.final_segment) continue;
    for (int i = 0; i < 7; ++i)
      ASSERT_LE(std::abs(s.velocity[i]), wrist.joint_velocities[static_cast<std::size_t>(i)] * (1.0 + 1e-6)) << i;
  }
  ReachSettings bad = uniform;
  bad.joint_velocities = {1.0, 1.0};
  EXPECT_THROW(planReach(arm(), bt::executorStartPose(), target, eq7Setup(), kTheta, kThetaDot0, bad),
               std::invalid_argument);
}
