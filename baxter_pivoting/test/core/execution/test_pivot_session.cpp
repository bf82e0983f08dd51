// Unit tests for the pivot session (pivot_session.h): Algorithm 1's attempt loop against fake ports
// on a simulated clock (session_test_ports.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "session_test_ports.h"

using namespace baxter_pivoting;
using namespace baxter_pivoting::session_test;

TEST_F(SessionTest, Fig9SequenceTakesSeveralAttemptsFromAWrongGuessThenOneBack) {
  // 0 -> 0.79 from k_est 2 (the truth 1): 0.395, 0.658, then 0.764 within 0.1.
  const SessionOutcome up = run(goal(0.79, 10));
  ASSERT_EQ(up.end, SessionOutcome::kSucceeded) << up.message;
  ASSERT_EQ(up.attempts.size(), 3u);
  EXPECT_NEAR(up.attempts[0].observed_angle, 0.395, 1e-9);
  EXPECT_NEAR(up.attempts[1].observed_angle, 0.6583, 1e-4);
  EXPECT_TRUE(up.attempts[2].reached);
  EXPECT_FALSE(up.attempts[1].reached);
  for (unsigned i = 0; i < 3; ++i) {
    EXPECT_EQ(up.attempts[i].attempt, i + 1);
    // Each attempt starts where the last one ended, and records the estimate after its update.
    if (i > 0) {
      EXPECT_DOUBLE_EQ(up.attempts[i].start_angle, up.attempts[i - 1].observed_angle);
    }
  }
  EXPECT_DOUBLE_EQ(up.attempts[0].mu, 1.5);
  EXPECT_DOUBLE_EQ(up.final_angle, up.attempts[2].observed_angle);
  EXPECT_NE(up.message.find("reached 0.7637 rad (target 0.79 +- 0.1) in 3 attempt(s)"), std::string::npos) << up.message;
  // The start pose before the first attempt and between the attempts; the fingers closed after each.
  EXPECT_EQ(ports.count("reset"), 3);
  EXPECT_EQ(ports.count("grip"), 3);
  EXPECT_EQ(ports.count("estimate"), 3);
  EXPECT_EQ(ports.calls.front(), "prepare");
  EXPECT_EQ(ports.calls[1], "reset");
  // The attempts left bound each plan: 10, 9, 8.
  ASSERT_EQ(ports.requests.size(), 3u);
  EXPECT_EQ(ports.requests[0].max_steps, 10);
  EXPECT_EQ(ports.requests[2].max_steps, 8);

  // Back to 0.05 from where the tool is, with what was learnt: one attempt.
  const SessionOutcome down = run(goal(0.05, 10));
  ASSERT_EQ(down.end, SessionOutcome::kSucceeded) << down.message;
  ASSERT_EQ(down.attempts.size(), 1u);
  EXPECT_LT(down.attempts[0].initial_velocity, 0.0);
  EXPECT_DOUBLE_EQ(down.attempts[0].start_angle, up.final_angle);
}

TEST_F(SessionTest, AlreadyThereSucceedsWithoutAPivot) {
  ports.angle = 0.75;
  const SessionOutcome o = run(goal(0.79, 5));
  EXPECT_EQ(o.end, SessionOutcome::kSucceeded);
  EXPECT_TRUE(o.attempts.empty());
  EXPECT_EQ(ports.count("plan"), 0);
  EXPECT_NE(o.message.find("in 0 attempt(s)"), std::string::npos) << o.message;
}

TEST_F(SessionTest, OutOfAttemptsAbortsWithTheFinalAngle) {
  const SessionOutcome o = run(goal(0.79, 2));
  EXPECT_EQ(o.end, SessionOutcome::kAborted);
  ASSERT_EQ(o.attempts.size(), 2u);
  EXPECT_NE(o.message.find("not within 0.1 rad of 0.79 after 2 attempt(s); final angle 0.6583 rad"), std::string::npos)
      << o.message;
  // No return to the start pose after the last attempt.
  EXPECT_EQ(ports.count("reset"), 2);
}

TEST_F(SessionTest, MaxAttemptsOneIsOneShotPlannedAsSuch) {
  const SessionOutcome o = run(goal(0.79, 1));
  EXPECT_EQ(o.end, SessionOutcome::kAborted);
  EXPECT_EQ(o.attempts.size(), 1u);
  EXPECT_EQ(ports.count("pivot"), 1);
  ASSERT_EQ(ports.requests.size(), 1u);
  EXPECT_EQ(ports.requests[0].max_steps, 1);
  EXPECT_NE(o.message.find("after 1 attempt(s)"), std::string::npos) << o.message;
}

TEST_F(SessionTest, AttemptsLeftCountDownToOne) {
  run(goal(0.79, 3));
  ASSERT_EQ(ports.requests.size(), 3u);
  EXPECT_EQ(ports.requests[0].max_steps, 3);
  EXPECT_EQ(ports.requests[1].max_steps, 2);
  EXPECT_EQ(ports.requests[2].max_steps, 1);
}

TEST_F(SessionTest, ClosestLandingIsAskedForOnlyWhileUnidentified) {
  // From k_est 0.05 the target needs 15.8 rad/s, above the planner's 10: unreachable under the
  // guess. The closest landing teaches the estimator; once identified the flag is off.
  ports.k_est = 0.05;
  const SessionOutcome o = run(goal(0.79, 10));
  ASSERT_GE(ports.requests.size(), 3u);
  EXPECT_TRUE(ports.requests[0].closest_if_unreachable);
  EXPECT_TRUE(ports.requests[1].closest_if_unreachable);  // one observation: not yet identified
  EXPECT_FALSE(ports.requests[2].closest_if_unreachable);
  EXPECT_EQ(o.end, SessionOutcome::kSucceeded) << o.message;
  EXPECT_DOUBLE_EQ(o.attempts[0].initial_velocity, 10.0);
}

TEST_F(SessionTest, WithoutTheClosestLandingAnUnreachableTargetAbortsInPlanning) {
  PivotSessionSettings s = settings();
  s.closest_if_unreachable = false;
  PivotSession strict(ports, s);
  ports.session = &strict;
  ports.k_est = 0.05;
  strict.begin(goal(0.79, 10));
  const SessionOutcome o = strict.run();
  EXPECT_EQ(o.end, SessionOutcome::kAborted);
  EXPECT_FALSE(ports.requests.at(0).closest_if_unreachable);
  EXPECT_NE(o.message.find("aborted during planning: the planner found no action: no plan reaches the target"),
            std::string::npos)
      << o.message;
  EXPECT_EQ(ports.count("pivot"), 0);
}

TEST_F(SessionTest, IdentificationAsksAwayFromTheDistancesTried) {
  PivotSessionSettings s = settings();
  s.vary_finger_distance = true;
  PivotSession probing(ports, s);
  ports.session = &probing;
  probing.begin(goal(0.79, 10));
  const SessionOutcome o = probing.run();
  ASSERT_GE(ports.requests.size(), 2u);
  // The plain request, then the probe away from the closed gripper (nothing tried yet).
  EXPECT_TRUE(ports.requests[0].explore_away_from.empty());
  ASSERT_EQ(ports.requests[1].explore_away_from.size(), 1u);
  EXPECT_DOUBLE_EQ(ports.requests[1].explore_away_from[0], 0.016);
  ASSERT_FALSE(o.attempts.empty());
  EXPECT_DOUBLE_EQ(o.attempts[0].finger_distance, 0.0183);  // the probe's
}

TEST_F(SessionTest, AFailingEstimatorKeepsTheObservationAndTheNextGoalDeliversIt) {
  ports.estimator_up = false;
  const SessionOutcome lost = run(goal(0.79, 5));
  EXPECT_EQ(lost.end, SessionOutcome::kAborted);
  EXPECT_NE(lost.message.find("aborted during estimating: the friction estimator (add_observation) is not available"),
            std::string::npos)
      << lost.message;
  EXPECT_NE(lost.message.find("observation is kept"), std::string::npos) << lost.message;
  // The pivot counts: observed, with the plan's estimate.
  ASSERT_EQ(lost.attempts.size(), 1u);
  EXPECT_NEAR(lost.attempts[0].observed_angle, 0.395, 1e-9);
  EXPECT_DOUBLE_EQ(lost.attempts[0].mu, 2.0);
  EXPECT_TRUE(session.hasKeptObservation());
  EXPECT_TRUE(ports.received.empty());

  // The estimator is back: the next goal's start delivers it before anything moves.
  ports.estimator_up = true;
  const SessionOutcome next = run(goal(0.79, 5));
  ASSERT_FALSE(ports.received.empty());
  EXPECT_DOUBLE_EQ(ports.received[0].start_angle, 0.0);
  EXPECT_NEAR(ports.received[0].observed_angle, 0.395, 1e-9);
  EXPECT_DOUBLE_EQ(ports.received[0].initial_velocity, 0.395);
  EXPECT_DOUBLE_EQ(ports.received[0].stop_deceleration, 1000.0);
  EXPECT_EQ(ports.calls[0], "prepare");
  EXPECT_EQ(ports.calls[1], "estimate");
  EXPECT_EQ(ports.calls[2], "reset");
  EXPECT_FALSE(session.hasKeptObservation());
  EXPECT_NE(next.message.find("1 observation(s) of an earlier goal, kept while the estimator was unavailable, was delivered"), std::string::npos)
      << next.message;
  // The planner of the next goal already used it: from 0.395 with k_est 1.5.
  EXPECT_NEAR(ports.requests.at(0).current_angle, 0.395, 1e-9);
  EXPECT_NEAR(next.attempts.at(0).initial_velocity, (0.79 - 0.395) / 1.5, 1e-9);

  // Delivered once only.
  const SessionOutcome third = run(goal(0.05, 5));
  EXPECT_EQ(third.message.find("delivered"), std::string::npos) << third.message;
}

TEST_F(SessionTest, ARefusedObservationDoesNotAbortTheGoal) {
  // The first pivot turns the tool 0.395 rad, beyond what this estimator accepts (0.3): it is
  // refused, the estimate stays (k 2), and the goal goes on from the measured 0.395 rad: a pivot of
  // 0.1975 (accepted, k 1.5), then one into the goal. Before, the goal aborted in attempt 1.
  ports.refuse_beyond = 0.3;
  const SessionOutcome out = run(goal(0.79, 5));
  EXPECT_EQ(out.end, SessionOutcome::kSucceeded) << out.message;
  ASSERT_EQ(out.attempts.size(), 3u) << out.message;
  EXPECT_NEAR(out.attempts[0].observed_angle, 0.395, 1e-9);
  EXPECT_DOUBLE_EQ(out.attempts[0].mu, 2.0);  // the plan's estimate: the refusal changed nothing
  EXPECT_NEAR(out.attempts[1].start_angle, 0.395, 1e-9);
  EXPECT_NEAR(out.attempts[1].initial_velocity, (0.79 - 0.395) / 2.0, 1e-9);
  ASSERT_EQ(ports.received.size(), 2u);  // only the accepted ones
  bool warned = false;
  for (const std::string& w : ports.warnings) warned = warned || w.find("refused the observation of attempt 1") != std::string::npos;
  EXPECT_TRUE(warned);
  // Out of attempts after a refusal: the goal still aborts naming the refusal.
  ports.refuse_beyond = 0.0;
  const SessionOutcome last = run(goal(0.05, 1));
  EXPECT_EQ(last.end, SessionOutcome::kAborted);
  EXPECT_NE(last.message.find("refused the observation"), std::string::npos) << last.message;
}

TEST_F(SessionTest, AKeptObservationStaysKeptWhileTheEstimatorIsStillAway) {
  ports.estimator_up = false;
  run(goal(0.79, 5));
  const SessionOutcome again = run(goal(0.79, 5));  // still away: this goal's own observation fails too
  EXPECT_TRUE(session.hasKeptObservation());
  EXPECT_NE(again.message.find("still kept"), std::string::npos) << again.message;
  ports.estimator_up = true;
  const SessionOutcome back = run(goal(0.79, 5));
  EXPECT_FALSE(session.hasKeptObservation());
  // Both goals' observations, oldest first, before this goal's own.
  ASSERT_GE(ports.received.size(), 3u);
  EXPECT_DOUBLE_EQ(ports.received[0].start_angle, 0.0);
  EXPECT_NEAR(ports.received[1].start_angle, 0.395, 1e-9);
  EXPECT_NE(back.message.find("2 observation(s) of an earlier goal"), std::string::npos) << back.message;
  EXPECT_EQ(ports.calls[1], "estimate");
  EXPECT_EQ(ports.calls[2], "estimate");
  EXPECT_EQ(ports.calls[3], "reset");
}

TEST_F(SessionTest, CancelWhilePlanningEndsPreemptedNamingPlanningWithoutMoving) {
  // A 0.3 s plan call; the cancel arrives 0.05 s into it.
  ports.plan_seconds = 0.3;
  ports.during_plan = [&](double s) {
    if (std::abs(s - 0.05) < 1e-9) session.cancel();
  };
  const SessionOutcome o = run(goal(0.79, 5));
  EXPECT_EQ(o.end, SessionOutcome::kPreempted);
  EXPECT_NE(o.message.find("cancelled during planning; arm stopped, tool gripped"), std::string::npos) << o.message;
  EXPECT_EQ(ports.count("pivot"), 0);
  EXPECT_TRUE(o.attempts.empty());
  // Seen within the call's next cycle, not at its end.
  EXPECT_LT(ports.t, 1.0 + 0.05 + 0.08);
}

TEST_F(SessionTest, CancelArrivingAsAPlanReturnsStopsBeforeThePivot) {
  // The plan call does not poll (it answered as the cancel came): the session sees it before stage 1.
  ports.plan_polls = false;
  ports.during_plan = [&](double) { session.cancel(); };
  const SessionOutcome o = run(goal(0.79, 5));
  EXPECT_EQ(o.end, SessionOutcome::kPreempted);
  EXPECT_NE(o.message.find("cancelled during planning"), std::string::npos) << o.message;
  EXPECT_EQ(ports.count("pivot"), 0);
}

TEST_F(SessionTest, ACancelNamesTheStageItArrivedInNotTheOneThatSawIt) {
  ports.during_pivot = [&] { session.cancel(); };
  const SessionOutcome o = run(goal(0.79, 5));
  EXPECT_EQ(o.end, SessionOutcome::kPreempted);
  EXPECT_NE(o.message.find("cancelled during stage 1 accelerating"), std::string::npos) << o.message;
  EXPECT_TRUE(o.attempts.empty());  // stopped before the pivot was executed: not an attempt
}

TEST_F(SessionTest, CombinedReachPivotsIntoThePoseWithoutTheStartPose) {
  const SessionOutcome o = run(goal(0.79, 10, ReachStrategy::kMustCombine));
  ASSERT_EQ(o.end, SessionOutcome::kSucceeded) << o.message;
  EXPECT_TRUE(o.combined);
  EXPECT_EQ(ports.count("reset"), 0);
  EXPECT_EQ(ports.count("pivot@target"), 3);
  EXPECT_EQ(ports.count("gravity@target"), 3);
  EXPECT_EQ(ports.count("ik"), 0);  // the reach plan's joints
  EXPECT_EQ(o.fallback, "");
  EXPECT_DOUBLE_EQ(o.pose_position_error, 0.001);
}

TEST_F(SessionTest, MustCombineAbortsWhenCombiningIsInfeasible) {
  ports.combine_feasible = false;
  const SessionOutcome o = run(goal(0.79, 10, ReachStrategy::kMustCombine));
  EXPECT_EQ(o.end, SessionOutcome::kAborted);
  EXPECT_NE(o.message.find("cannot pivot while reaching the target pose: joint position limit of left_w1 binds"),
            std::string::npos)
      << o.message;
  EXPECT_EQ(ports.count("fallbacks"), 0);
  EXPECT_FALSE(o.combined);
  EXPECT_EQ(o.reach_limit, "joint position limit of left_w1 binds");
}

TEST_F(SessionTest, FallbackReachThenPivotWhenItsMovesAreShorter) {
  ports.combine_feasible = false;
  ports.rtp.feasible = true;
  ports.rtp.motion_time = 2.0;
  ports.rtp.target = Eigen::VectorXd::Constant(7, 0.2);
  ports.ptr.feasible = true;
  ports.ptr.motion_time = 3.0;
  const SessionOutcome o = run(goal(0.79, 10, ReachStrategy::kCombineOrFallBack));
  ASSERT_EQ(o.end, SessionOutcome::kSucceeded) << o.message;
  EXPECT_EQ(o.fallback, "reach then pivot");
  EXPECT_FALSE(o.combined);
  EXPECT_EQ(o.reach_limit, "joint position limit of left_w1 binds");
  const std::vector<std::string> first = {"prepare", "locate", "measure", "gravity@target", "plan", "pivot@target",
                                          "fallbacks", "reach", "measure", "gravity", "plan", "pivot"};
  ASSERT_GE(ports.calls.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(ports.calls.begin(), ports.calls.begin() + first.size()), first);
  // The attempt that fell back is not an attempt; each later one starts on the pose again.
  EXPECT_EQ(o.attempts.size(), 3u);
  EXPECT_EQ(o.attempts[0].attempt, 1u);
  EXPECT_EQ(ports.count("reach"), 3);
  EXPECT_EQ(ports.count("reset"), 0);
  EXPECT_EQ(ports.count("ik"), 0);
}

TEST_F(SessionTest, FallbackPivotThenReachPivotsAtTheStartPoseThenMovesOntoThePose) {
  ports.combine_feasible = false;
  ports.rtp.feasible = false;
  ports.rtp.problem = "joint position limit of left_w1 binds from the pose";
  ports.ptr.feasible = true;
  ports.ptr.motion_time = 3.0;
  ports.pose_error = 0.3;  // at the start pose, far from the target
  const SessionOutcome o = run(goal(0.79, 10, ReachStrategy::kCombineOrFallBack));
  ASSERT_EQ(o.end, SessionOutcome::kSucceeded) << o.message;
  EXPECT_EQ(o.fallback, "pivot then reach");
  EXPECT_EQ(ports.count("reset"), 3);  // the fallback's, then between the attempts
  EXPECT_EQ(ports.count("reach"), 0);
  // Then IK of the pose and the move onto it; the error after it is the result's.
  EXPECT_EQ(ports.count("ik"), 1);
  EXPECT_EQ(ports.count("correct"), 1);
  EXPECT_DOUBLE_EQ(o.pose_position_error, 0.0001);
}

TEST_F(SessionTest, NeitherFallbackAbortsNamingAllThree) {
  ports.combine_feasible = false;
  ports.rtp.problem = "A";
  ports.ptr.problem = "B";
  const SessionOutcome o = run(goal(0.79, 10, ReachStrategy::kCombineOrFallBack));
  EXPECT_EQ(o.end, SessionOutcome::kAborted);
  EXPECT_NE(o.message.find("(joint position limit of left_w1 binds), nor reach it and pivot there (A), nor pivot at the "
                           "start pose and reach it then (B)"),
            std::string::npos)
      << o.message;
  EXPECT_EQ(o.fallback, "");
  EXPECT_EQ(ports.count("pivot"), 0);
}

TEST_F(SessionTest, StageTimesFollowTheSimulatedClock) {
  ports.plan_seconds = 0.3;
  run(goal(0.79, 1));
  const std::string times = session.stageTimes();
  EXPECT_NE(times.find("planning 0.3 s"), std::string::npos) << times;
  EXPECT_NE(times.find("resetting 1 s"), std::string::npos) << times;
}

TEST_F(SessionTest, FeedbackNamesTheAttemptOfEachStage) {
  run(goal(0.79, 3));
  // The reset between attempts 1 and 2 still reports attempt 1; attempt 2's measuring reports 2.
  bool saw_second = false;
  unsigned resets = 0;
  for (const SessionFeedback& f : ports.feedback) {
    if (f.stage == PivotStage::kResetting && ++resets == 2) {
      EXPECT_EQ(f.attempt, 1u);
    }
    if (f.stage == PivotStage::kMeasuring && f.attempt == 2) saw_second = true;
  }
  EXPECT_TRUE(saw_second);
  EXPECT_EQ(session.status(), "attempt 3, estimating");
}
