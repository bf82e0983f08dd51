// Unit tests for Algorithm 1's per-attempt decisions (algorithm1.h): the identification probe
// order, the plan checks, the start-angle clamp, the stage-1 tip twist and its inverse, the rule
// for trusting a measured initial velocity, and the record copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/algorithm1.h"
#include "baxter_pivoting/kinematics/stage1_law.h"  // tipTwistForPivotVelocity, with the Eq. 7 helpers tested here

using namespace baxter_pivoting;

namespace {
PlannedPivot plan(double d, int steps, double probability, double velocity = 10.0, double contact_loss = 0.0) {
  PlannedPivot p;
  p.contact_loss_probability = contact_loss;
  p.success = true;
  p.finger_distance = d;
  p.steps_to_goal = steps;
  p.success_probability = probability;
  p.initial_velocity = velocity;
  p.predicted_stop_time = 0.2;
  return p;
}
const GripperMapping kGripper{0.016, 0.057666};
constexpr double kMaxContactLoss = 0.01;  // /pivot/max_contact_loss (config/tool.yaml)
}  // namespace

TEST(NeedsIdentification, OnlyWhileUnidentifiedAndEnabled) {
  EXPECT_TRUE(needsIdentification(true, false));
  EXPECT_FALSE(needsIdentification(true, true));
  EXPECT_FALSE(needsIdentification(false, false));
  EXPECT_FALSE(needsIdentification(false, true));
}

TEST(IdentificationProbe, FirstAsksAwayFromTheClosedGripperAndTakesAnEquallyGoodWideGrip) {
  IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
  ASSERT_FALSE(probe.finished());
  ASSERT_EQ(probe.awayFrom().size(), 1u);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[0], 0.016);
  EXPECT_TRUE(probe.offer(plan(0.0190, 1, 0.80)));  // 0.15 less likely: within the allowed 0.2
  EXPECT_TRUE(probe.finished());
  EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0190);
}

TEST(IdentificationProbe, TheFirstPivotUnderTheCoulombBoundIsThePlainAnswer) {
  // Nothing tried and the plain answer under the planner's Coulomb bound (the first pivot from a
  // guess): no probe, the plain (firmest, fastest safe) answer stands. Once a distance is tried
  // the probe asks away from it as before, bound or not.
  PlannedPivot bounded = plan(0.0171, -1, 0.0, 5.3);
  bounded.coulomb_bounded = true;
  IdentificationProbe first(bounded, {}, 0.016, 0.2, kMaxContactLoss);
  EXPECT_TRUE(first.finished());
  EXPECT_FALSE(first.offer(plan(0.0183, -1, 0.0, 3.1)));
  EXPECT_DOUBLE_EQ(first.chosen().finger_distance, 0.0171);
  IdentificationProbe second(bounded, {0.0171}, 0.016, 0.2, kMaxContactLoss);
  ASSERT_FALSE(second.finished());
  PlannedPivot wide = plan(0.0183, -1, 0.0, 13.7);
  wide.coulomb_bounded = true;
  EXPECT_TRUE(second.offer(wide));
  EXPECT_DOUBLE_EQ(second.chosen().finger_distance, 0.0183);
  // Without the bound the first probe asks away from the closed gripper, as before.
  IdentificationProbe unbounded(plan(0.0171, -1, 0.0, 21.0), {}, 0.016, 0.2, kMaxContactLoss);
  EXPECT_FALSE(unbounded.finished());
}

TEST(IdentificationProbe, LaterAsksAwayFromEveryDistanceTried) {
  IdentificationProbe probe(plan(0.0180, 2, 0.9), {0.0190, 0.0175}, 0.016, 0.2, kMaxContactLoss);
  ASSERT_EQ(probe.awayFrom().size(), 2u);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[0], 0.0190);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[1], 0.0175);
}

TEST(IdentificationProbe, SetsAsideACostlyCandidateAndAsksForTheNextFarthest) {
  IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
  EXPECT_FALSE(probe.offer(plan(0.0195, 2, 0.95)));  // one step more
  ASSERT_FALSE(probe.finished());
  EXPECT_FALSE(probe.offer(plan(0.0190, 1, 0.70)));  // 0.25 less likely
  ASSERT_FALSE(probe.finished());
  ASSERT_EQ(probe.awayFrom().size(), 3u);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[1], 0.0195);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[2], 0.0190);
  EXPECT_TRUE(probe.offer(plan(0.0185, 1, 0.94)));
  EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0185);
}

TEST(IdentificationProbe, ThePlainAnswerStandsWhenTheCandidatesRunOut) {
  {  // the planner repeats a distance it was told to avoid
    IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
    EXPECT_FALSE(probe.offer(plan(0.0195, 3, 0.95)));
    EXPECT_FALSE(probe.offer(plan(0.0195, 1, 0.95)));
    EXPECT_TRUE(probe.finished());
    EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0180);
  }
  {  // the candidate is the plain answer's distance
    IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
    EXPECT_FALSE(probe.offer(plan(0.0180, 1, 0.95)));
    EXPECT_TRUE(probe.finished());
  }
  {  // the planner has no answer away from those
    IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
    PlannedPivot none = plan(0.0190, 1, 0.95);
    none.success = false;
    EXPECT_FALSE(probe.offer(none));
    EXPECT_TRUE(probe.finished());
    EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0180);
  }
}

TEST(IdentificationProbe, NeverTakesAProbeLikelierThanTheLimitToLoseTheTool) {
  // After a friction reset: the planner's widest grip, 18.7 mm, is 2 sigma of a 0.1 mm finger error
  // from d0 = 18.9 mm (P(loss) = 2.3 %), equally short and nearly as likely to land: set aside.
  IdentificationProbe probe(plan(0.0183, 1, 0.99), {}, 0.016, 0.2, kMaxContactLoss);
  EXPECT_FALSE(probe.offer(plan(0.0187, 1, 0.972, 14.8, 0.0227501)));
  ASSERT_FALSE(probe.finished());
  ASSERT_EQ(probe.awayFrom().size(), 2u);
  EXPECT_DOUBLE_EQ(probe.awayFrom()[1], 0.0187);
  // Not known to keep the tool: set aside too.
  EXPECT_FALSE(probe.offer(plan(0.0185, 1, 0.98, 14.0, std::numeric_limits<double>::quiet_NaN())));
  ASSERT_FALSE(probe.finished());
  // Exactly at the limit is within it.
  EXPECT_TRUE(probe.offer(plan(0.0175, 1, 0.95, 13.0, kMaxContactLoss)));
  EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0175);
  EXPECT_LE(probe.chosen().contact_loss_probability, kMaxContactLoss);
}

TEST(IdentificationProbe, ThePlainAnswerStandsWhenEveryProbeWouldLoseTheToolTooOften) {
  // The planner falls back to every distance when none keeps within its own probe limit.
  IdentificationProbe probe(plan(0.0171, 1, 0.6, 10.0, 0.03), {}, 0.016, 0.2, kMaxContactLoss);
  EXPECT_FALSE(probe.offer(plan(0.0187, 1, 0.5, 14.8, 0.45)));
  EXPECT_FALSE(probe.offer(plan(0.0179, 1, 0.58, 12.0, 0.2)));
  EXPECT_FALSE(probe.offer(plan(0.0171, 1, 0.6, 10.0, 0.03)));  // the plain answer's distance: done
  EXPECT_TRUE(probe.finished());
  EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0171);
}

TEST(IdentificationProbe, AsksAtMostItsBound) {
  IdentificationProbe probe(plan(0.0180, 1, 0.95), {}, 0.016, 0.2, kMaxContactLoss);
  int requests = 0;
  while (!probe.finished()) {
    probe.offer(plan(0.02 + 0.001 * requests, 5, 0.95));  // always a step more: never taken
    ++requests;
  }
  EXPECT_EQ(requests, IdentificationProbe::kMaxRequests);
  EXPECT_DOUBLE_EQ(probe.chosen().finger_distance, 0.0180);
  EXPECT_FALSE(probe.offer(plan(0.05, 1, 1.0)));  // finished: nothing more is taken
}

TEST(ExceedsLimit, APlanAtTheLimitIsWithinItBeyondRoundingItIsNot) {
  EXPECT_FALSE(exceedsLimit(21.0, 21.0));
  EXPECT_FALSE(exceedsLimit(std::nextafter(21.0, 100.0), 21.0));  // a grid's 21.000000000000004
  EXPECT_FALSE(exceedsLimit(-21.0 * (1.0 + 1e-12), 21.0));
  EXPECT_TRUE(exceedsLimit(21.001, 21.0));
  EXPECT_TRUE(exceedsLimit(-21.001, 21.0));
  EXPECT_FALSE(exceedsLimit(20.0, 21.0));
}

TEST(PlannedPivotProblem, NamesEachReasonAndAcceptsAPlanAtTheLimit) {
  EXPECT_EQ(plannedPivotProblem(plan(0.02, 1, 0.9, 15.0), 15.0, kGripper), "");
  EXPECT_EQ(plannedPivotProblem(plan(0.02, 1, 0.9, std::nextafter(15.0, 16.0)), 15.0, kGripper), "");
  EXPECT_EQ(plannedPivotProblem(plan(0.02, 1, 0.9, -15.0), 15.0, kGripper), "");
  const std::string fast = plannedPivotProblem(plan(0.02, 1, 0.9, 15.1), 15.0, kGripper);
  EXPECT_NE(fast.find("delivers at most 15"), std::string::npos) << fast;
  PlannedPivot still = plan(0.02, 1, 0.9, 0.0);
  still.message = "already there";
  const std::string zero = plannedPivotProblem(still, 15.0, kGripper);
  EXPECT_NE(zero.find("does not move the tool"), std::string::npos) << zero;
  EXPECT_NE(zero.find("already there"), std::string::npos) << zero;
  PlannedPivot nan = plan(0.02, 1, 0.9);
  nan.predicted_stop_time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(plannedPivotProblem(nan, 15.0, kGripper).find("non-finite"), std::string::npos);
  EXPECT_NE(plannedPivotProblem(plan(0.016, 1, 0.9), 15.0, kGripper).find("outside the gripper's range"),
            std::string::npos);
  EXPECT_NE(plannedPivotProblem(plan(0.06, 1, 0.9), 15.0, kGripper).find("outside the gripper's range"),
            std::string::npos);
}

TEST(PlanningStartAngle, ClampsOnlyTagNoiseJustBelowTheLowestTarget) {
  EXPECT_DOUBLE_EQ(planningStartAngle(-0.01, 0.0, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(planningStartAngle(-0.06, 0.0, 0.05), -0.06);  // further: planned (and refused) as is
  EXPECT_DOUBLE_EQ(planningStartAngle(0.3, 0.0, 0.05), 0.3);
  EXPECT_DOUBLE_EQ(planningStartAngle(0.0, 0.0, 0.05), 0.0);
  // A goal at 0.05 +- 0.05 after an overshoot to -0.03: not "already there", planned from -0.03.
  EXPECT_DOUBLE_EQ(planningStartAngle(-0.03, 0.0, 0.05, 0.05), -0.03);
  // The same noise at rest below a goal far away: clamped as before.
  EXPECT_DOUBLE_EQ(planningStartAngle(-0.01, 0.0, 0.05, 0.79), 0.0);
  EXPECT_DOUBLE_EQ(planningStartAngle(-0.01, 0.0, 0.05, 0.0), 0.0);  // already within: clamped, a hit
}

namespace {
// A non-trivial gripper pose and pivot offset: the pivot frame turned about all three axes.
Eigen::Isometry3d basePose() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0.7, 0.3, 0.2));
  t.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()));
  return t;
}
Eigen::Isometry3d tipToPivot() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0.0, 0.01, 0.045));
  t.rotate(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()));
  return t;
}
// The tip pose after moving with `twist` for `dt` (first order: rotation about the tip origin).
Eigen::Isometry3d advance(const Eigen::Isometry3d& base_T_tip, const Twist& twist, double dt) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w = twist.tail<3>();
  const Eigen::Matrix3d r = w.norm() > 0.0 ? Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
  out.linear() = r * base_T_tip.linear();
  out.translation() = base_T_tip.translation() + dt * twist.head<3>();
  return out;
}
}  // namespace

TEST(TipTwistForPivotVelocity, MovesThePivotPointAtTheVelocityInItsOwnFrame) {
  const Eigen::Isometry3d base_T_tip = basePose(), tip_T_pivot = tipToPivot();
  const PivotPointVelocity v = stage1Velocity(12.0, 0.4, 0.084, 0.15);
  ASSERT_GT(std::abs(v.omega_z), 0.0);
  for (double scale : {1.0, 0.3}) {
    const Twist twist = tipTwistForPivotVelocity(base_T_tip, tip_T_pivot, v, scale);
    const double dt = 1e-6;
    const Eigen::Isometry3d before = base_T_tip * tip_T_pivot, after = advance(base_T_tip, twist, dt) * tip_T_pivot;
    // The pivot point's velocity, seen in the pivot frame, is the commanded one (z: none).
    const Eigen::Vector3d v_seen = before.linear().transpose() * (after.translation() - before.translation()) / dt;
    EXPECT_NEAR(v_seen.x(), scale * v.v_x, 1e-5);
    EXPECT_NEAR(v_seen.y(), scale * v.v_y, 1e-5);
    EXPECT_NEAR(v_seen.z(), 0.0, 1e-5);
    // The gripper turns about the pivot axis only, at omega_z.
    const Eigen::AngleAxisd turn(before.linear().transpose() * after.linear());
    const Eigen::Vector3d w_seen = turn.angle() * turn.axis() / dt;
    EXPECT_NEAR(w_seen.x(), 0.0, 1e-5);
    EXPECT_NEAR(w_seen.y(), 0.0, 1e-5);
    EXPECT_NEAR(w_seen.z(), scale * v.omega_z, 1e-5);
  }
}

TEST(InitialVelocityFromPivotTwist, GivesBackThePlannedVelocityOfTheStage1Motion) {
  const Eigen::Isometry3d base_T_pivot = basePose() * tipToPivot();
  for (double theta : {0.0, 0.5, 1.3}) {
    for (double fraction : {0.0, 0.15, 1.0}) {
      const PivotPointVelocity v = stage1Velocity(-9.0, theta, 0.084, fraction);
      Twist pivot_twist;
      pivot_twist.head<3>() = base_T_pivot.linear() * Eigen::Vector3d(v.v_x, v.v_y, 0.0);
      pivot_twist.tail<3>() = base_T_pivot.linear() * Eigen::Vector3d(0.0, 0.0, v.omega_z);
      EXPECT_NEAR(initialVelocityFromPivotTwist(base_T_pivot.linear(), pivot_twist, theta, 0.084), -9.0, 1e-9);
    }
  }
  // A motion along the tool (r's own direction) hands it nothing.
  Twist along = Twist::Zero();
  along.head<3>() = base_T_pivot.linear() * Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NEAR(initialVelocityFromPivotTwist(base_T_pivot.linear(), along, 0.0, 0.084), 0.0, 1e-12);
}

TEST(PivotMotionShares, SplitsTheTwistIntoAcrossAlongAndTurnAtTheToolAngle) {
  // A pivot frame turned 0.3 rad about the base z, the tool at 0.5 rad in it.
  const Eigen::Matrix3d base_R_pivot = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double theta = 0.5, r = 0.1;
  const Eigen::Vector3d r_hat(std::cos(theta), std::sin(theta), 0.0), r_perp(-std::sin(theta), std::cos(theta), 0.0);
  Twist twist = Twist::Zero();
  twist.head<3>() = base_R_pivot * (1.2 * r_perp + 0.4 * r_hat);
  twist.tail<3>() = base_R_pivot * Eigen::Vector3d(0.0, 0.0, 3.0);
  const PivotMotionShares s = pivotMotionShares(base_R_pivot, twist, theta, r);
  EXPECT_NEAR(s.across, 12.0, 1e-9);
  EXPECT_NEAR(s.along, 4.0, 1e-9);
  EXPECT_NEAR(s.turn, 3.0, 1e-9);
  // across + turn is the Eq.-7 velocity; along changes nothing in it.
  EXPECT_NEAR(s.across + s.turn, initialVelocityFromPivotTwist(base_R_pivot, twist, theta, r), 1e-9);
  // Read at the wrong tool angle the split differs: the angle matters, not only the twist.
  EXPECT_GT(std::abs(pivotMotionShares(base_R_pivot, twist, 0.0, r).along - 4.0), 1.0);
}

TEST(DeliveredInitialVelocity, TrustsAMeasurementWithinAQuarterOfTheCommand) {
  auto used = deliveredInitialVelocity(13.0, 15.0, 0.9);  // commanded 13.5
  EXPECT_TRUE(used.measured);
  EXPECT_DOUBLE_EQ(used.value, 13.0);
  EXPECT_DOUBLE_EQ(used.commanded, 13.5);
  used = deliveredInitialVelocity(-11.0, -12.0, 1.0);
  EXPECT_TRUE(used.measured);
  EXPECT_DOUBLE_EQ(used.value, -11.0);
  EXPECT_TRUE(deliveredInitialVelocity(7.5, 10.0, 1.0).measured);  // exactly a quarter off
  for (double glitch : {7.4, 12.6, -10.0, 0.0, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()}) {
    const auto d = deliveredInitialVelocity(glitch, 10.0, 1.0);
    EXPECT_FALSE(d.measured) << glitch;
    EXPECT_DOUBLE_EQ(d.value, 10.0) << glitch;
  }
  // The command the limits scaled down, not the plan, is the fallback.
  EXPECT_DOUBLE_EQ(deliveredInitialVelocity(NAN, 10.0, 0.9).value, 9.0);
}

TEST(FailedObservationMeansLostTool, OnlyWhenTheCameraWorksButTheToolIsGoneOrSpinning) {
  EXPECT_TRUE(failedObservationMeansLostTool("tag not seen: no detection"));
  EXPECT_TRUE(failedObservationMeansLostTool("tool never still within 5 s: spread 3.1 rad over 40 samples"));
  EXPECT_FALSE(failedObservationMeansLostTool("no camera: nothing publishes /cameras/left_hand_camera/image"));
  EXPECT_FALSE(failedObservationMeansLostTool("camera unusable: empty image"));
  EXPECT_FALSE(failedObservationMeansLostTool("no transform: pivot -> camera"));
  EXPECT_FALSE(failedObservationMeansLostTool("a message that mentions tag not seen later"));
  EXPECT_FALSE(failedObservationMeansLostTool(""));
}

TEST(EnvelopeProblem, APlanAtTheEnvelopeEachDirectionPassesBeyondItIsNamed) {
  // 21 rad/s towards larger angles and 12 towards smaller at 0.8 rad; 15 and 18 at 0.9.
  const VelocityEnvelope env({0.8, 0.9}, {21.0, 15.0}, {12.0, 18.0});
  EXPECT_EQ(envelopeProblem(env, 0.8, 21.0), "");  // exactly at the limit
  EXPECT_EQ(envelopeProblem(env, 0.8, std::nextafter(21.0, 22.0)), "");
  EXPECT_EQ(envelopeProblem(env, 0.8, -12.0), "");
  const std::string up = envelopeProblem(env, 0.8, 21.1);
  EXPECT_NE(up.find("at most 21 rad/s at 0.8 rad towards larger"), std::string::npos) << up;
  const std::string down = envelopeProblem(env, 0.8, -13.0);
  EXPECT_NE(down.find("at most 12 rad/s at 0.8 rad towards smaller"), std::string::npos) << down;
  // Between table angles the smaller neighbour binds.
  EXPECT_NE(envelopeProblem(env, 0.85, 16.0), "");
  EXPECT_EQ(envelopeProblem(VelocityEnvelope(), 0.8, 100.0), "");  // no envelope: no limit
}

TEST(StopDeceleration, FitsTheRampThroughTheSamplesOnIt) {
  // 15 rad/s falling at 1200 rad/s^2 after a 2 ms latency, sampled every 4 ms: the line through
  // the ramp's samples is latency-free; the samples at cruise and at rest are left out.
  std::vector<StopSample> samples;
  for (double t = -0.004; t < 0.03; t += 0.004)
    samples.push_back({t, std::clamp(15.0 - 1200.0 * (t - 0.002), 0.0, 15.0)});
  EXPECT_NEAR(measuredStopDeceleration(samples, 15.0), 1200.0, 1e-6);
  // Downward pivots: the same with the signs turned.
  for (auto& s : samples) s.velocity = -s.velocity;
  EXPECT_NEAR(measuredStopDeceleration(samples, -15.0), 1200.0, 1e-6);
}

TEST(StopDeceleration, OneSampleOnTheRampCountsFromTheStopCommand) {
  EXPECT_NEAR(measuredStopDeceleration({{-0.005, 15.0}, {0.005, 9.0}, {0.015, 0.0}}, 15.0), 1200.0, 1e-9);
}

TEST(StopDeceleration, ALateStopIsNotASlowOne) {
  // The joints kept the cruise until 45 ms after the stop command (a stalled command loop), then
  // stopped at 1200 rad/s^2 from 50 ms: one sample on the ramp, at 55 ms. Timed from the command
  // it would read 109 rad/s^2 (a 137 ms stop); from the last cruise sample, 600, within one sample
  // period of the truth, which reportedStopDeceleration then leaves to the expected value.
  const std::vector<StopSample> late = {{-0.005, 15.0}, {0.005, 15.0}, {0.045, 15.0}, {0.055, 9.0}, {0.065, 0.0}};
  const double measured = measuredStopDeceleration(late, 15.0);
  EXPECT_NEAR(measured, 600.0, 1e-6);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(measured, 1250.0, 15.0, stopResolution(late)), 1250.0);
}

TEST(StopDeceleration, NoSampleOnTheRampOrNoCruiseIsNotAMeasurement) {
  EXPECT_TRUE(std::isnan(measuredStopDeceleration({{-0.005, 15.0}, {0.02, 0.0}}, 15.0)));
  EXPECT_TRUE(std::isnan(measuredStopDeceleration({}, 15.0)));
  EXPECT_TRUE(std::isnan(measuredStopDeceleration({{0.005, 1.0}}, 0.0)));
  // Velocities that rise after the stop command are not a stop.
  EXPECT_TRUE(std::isnan(measuredStopDeceleration({{0.002, 5.0}, {0.004, 9.0}}, 10.0)));
}

TEST(StopDeceleration, ResolutionIsTheMedianSampleSpacing) {
  EXPECT_NEAR(stopResolution({{-0.005, 15.0}, {0.005, 9.0}, {0.015, 0.0}, {0.016, 0.0}}), 0.01, 1e-12);
  EXPECT_TRUE(std::isinf(stopResolution({{0.005, 9.0}})));
  EXPECT_TRUE(std::isinf(stopResolution({})));
}

TEST(StopDeceleration, TheMeasuredOneStandsOnlyWhereTheSamplesResolveADifference) {
  // 15 rad/s, expected 1250 rad/s^2 (a 12 ms stop), joint states at 100 Hz.
  // 817 (18 ms) and 1500 (10 ms): within one sample period of 12 ms, the expected one stands.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(817.0, 1250.0, 15.0, 0.01), 1250.0);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(1500.0, 1250.0, -15.0, 0.01), 1250.0);
  // 695 against 1317 at 20.44 rad/s (29 ms against 16 ms): one sample on the ramp, under two periods.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(695.0, 1317.0, 20.44, 0.01), 1317.0);
  // A slow wrist: 150 rad/s^2 is a 100 ms stop, resolved by ten samples: measured.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(150.0, 1250.0, 15.0, 0.01), 150.0);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(150.0, 1250.0, -15.0, 0.01), 150.0);
  // Faster than the samples can see (1e5: 0.15 ms), or no measurement: the expected one.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(1e5, 1250.0, 15.0, 0.01), 1250.0);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(NAN, 1250.0, 15.0, 0.01), 1250.0);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(-3.0, 1250.0, 15.0, 0.01), 1250.0);
  // Samples of unknown spacing, or no speed to time the stop: the expected one.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(150.0, 1250.0, 15.0, std::numeric_limits<double>::infinity()), 1250.0);
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(150.0, 1250.0, 0.0, 0.01), 1250.0);
  // A finer sampling resolves smaller differences: at 1 kHz, 817 against 1250 (6 ms) is measured.
  EXPECT_DOUBLE_EQ(reportedStopDeceleration(817.0, 1250.0, 15.0, 0.001), 817.0);
  // The paper's belief (an instantaneous stop) stays instantaneous.
  EXPECT_TRUE(std::isinf(reportedStopDeceleration(1000.0, std::numeric_limits<double>::infinity(), 15.0, 0.01)));
}

// ---- EstimateDistances: what the identification probe varies away from across goals ----------

TEST(EstimateDistances, KeepsTheDistancesTheEstimateRestsOnAcrossGoals) {
  EstimateDistances kept;
  kept.accepted(0.0183, 1);  // the first observation after a reset
  EXPECT_EQ(kept.together({}), std::vector<double>({0.0183})) << "the next goal must vary away from 18.3 mm";
  kept.accepted(0.0183, 2);  // the next goal pivoted at the same distance: kept once
  kept.accepted(0.0171, 3);
  EXPECT_EQ(kept.distances(), std::vector<double>({0.0183, 0.0171}));
  // This goal's own attempts first, then the estimate's not already among them.
  EXPECT_EQ(kept.together({0.0175, 0.01710000001}), std::vector<double>({0.0175, 0.01710000001, 0.0183}));
}

TEST(EstimateDistances, AnObservationTheEstimatorDidNotUseIsNotKept) {
  EstimateDistances kept;
  kept.accepted(0.0183, 1);
  kept.accepted(0.0187, 1);  // count unchanged: rejected as an outlier, the estimate does not rest on it
  EXPECT_EQ(kept.distances(), std::vector<double>({0.0183}));
  kept.accepted(0.0175, 2);
  kept.accepted(0.0171, 1);  // fewer than before: reset in between (its message missed), this one alone
  EXPECT_EQ(kept.distances(), std::vector<double>({0.0171}));
}

TEST(EstimateDistances, AResetForgetsAndObservationsFromElsewhereKeep) {
  EstimateDistances kept;
  kept.accepted(0.0183, 1);
  kept.accepted(0.0171, 2);
  kept.estimateChanged(2);  // our own update, published: nothing changes
  EXPECT_EQ(kept.distances().size(), 2u);
  kept.estimateChanged(5);  // another client added three: the estimate still rests on ours
  EXPECT_EQ(kept.distances().size(), 2u);
  kept.estimateChanged(0);  // reset_friction
  EXPECT_TRUE(kept.distances().empty());
  EXPECT_TRUE(kept.together({}).empty()) << "after a reset the probe starts from nothing tried";
  kept.accepted(0.0179, 1);
  EXPECT_EQ(kept.distances(), std::vector<double>({0.0179}));
}

TEST(CruiseAngle, TheLatestDetectedSampleInTheCruiseWindow) {
  const std::vector<AngleSample> samples{{0.90, 0.10}, {1.00, 0.08}, {1.03, 0.07}, {1.07, NAN}, {1.12, 0.30}};
  EXPECT_DOUBLE_EQ(cruiseAngle(samples, 0.95, 1.10, 1.10), 0.07);  // not the NaN, not the one after the window
  EXPECT_DOUBLE_EQ(cruiseAngle(samples, 1.00, 1.00, 1.00), 0.08);  // inclusive ends
  EXPECT_TRUE(std::isnan(cruiseAngle(samples, 1.04, 1.10, 1.10)));  // none detected in it
  EXPECT_TRUE(std::isnan(cruiseAngle({}, 0.0, 10.0, 10.0)));
  // None before the fingers move: the earliest while they open, up to the stop command.
  EXPECT_DOUBLE_EQ(cruiseAngle(samples, 1.04, 1.06, 1.20), 0.30);
  EXPECT_DOUBLE_EQ(cruiseAngle(samples, 0.95, 0.99, 1.20), 0.08);
  EXPECT_DOUBLE_EQ(cruiseAngle(samples, 0.95, 1.00, 1.20), 0.08) << "one before the fingers move wins";
  // Order does not matter (the callback's queue may interleave).
  EXPECT_DOUBLE_EQ(cruiseAngle({{1.03, 0.07}, {0.90, 0.10}, {1.00, 0.08}}, 0.0, 2.0, 2.0), 0.07);
  EXPECT_DOUBLE_EQ(cruiseAngle({{1.03, 0.07}, {1.01, 0.06}, {0.90, 0.10}}, 0.0, 0.95, 2.0), 0.10);
  EXPECT_DOUBLE_EQ(cruiseAngle({{1.03, 0.07}, {1.01, 0.06}}, 0.0, 0.95, 2.0), 0.06);
}
