// Unit tests for the pivot session (pivot_session.h): Algorithm 1's attempt loop against fake ports
// on a simulated clock. The fake world turns the tool by k_true * theta_dot_0; the fake planner
// asks for (target - angle) / k_est, and the fake estimator moves k_est halfway to what each
// observation shows, so a wrong guess takes several attempts (the shape of Fig. 9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/pivot_session.h"

using namespace baxter_pivoting;

namespace {
GraspOffsetReading tagReading(double r, double sigma) {
  GraspOffsetReading g;
  g.measured = true;
  g.radius = r;
  g.sigma = sigma;
  return g;
}

struct FakePorts : PivotSessionPorts {
  // The world.
  double t = 0.0;               ///< s, the simulated clock
  double angle = 0.0;           ///< rad, the tool's
  double k_true = 1.0;          ///< rad of turn per rad/s of theta_dot_0
  // The estimator, and what the planner believes.
  double k_est = 2.0;
  unsigned observations = 0;
  bool estimator_up = true;
  double refuse_beyond = 1e9;  ///< rad: the fake estimator refuses a turn larger than this (its range)
  std::vector<FrictionObservation> received;
  // The planner.
  double max_velocity = 10.0;   ///< rad/s; beyond it the target is unreachable under the estimate
  double plan_seconds = 0.02;
  std::vector<PlanRequest> requests;
  /// Called at each 10 ms of a plan call (a cancel arriving meanwhile); the call checks for a cancel
  /// each cycle when `plan_polls`.
  std::function<void(double)> during_plan;
  bool plan_polls = true;
  /// Called between stage 1 and stage 2 of a pivot (which checks for a cancel only in stage 2).
  std::function<void()> during_pivot;
  // The reach.
  bool combine_feasible = true;
  FallbackOption rtp, ptr;
  double pose_error = 0.001;
  // What happened, in order.
  std::vector<std::string> calls;
  std::vector<SessionFeedback> feedback;
  PivotSession* session = nullptr;
  // The grasp: what the tag says of r, the gripper's rests, what the session settled on.
  GraspOffsetReading radius_reading;
  std::vector<ContactSample> rests;
  std::vector<GraspState> grasps_used;
  std::vector<std::string> warnings;

  double now() override { return t; }
  void log(LogLevel level, const std::string& line) override {
    if (level == LogLevel::kWarn) warnings.push_back(line);
  }
  std::vector<ContactSample> takeContactSamples() override {
    std::vector<ContactSample> out;
    out.swap(rests);
    return out;
  }
  VelocityEnvelope useGrasp(const GraspState& g) override {
    grasps_used.push_back(g);
    return VelocityEnvelope();
  }
  void publish(const SessionFeedback& f) override { feedback.push_back(f); }
  void prepare() override { calls.push_back("prepare"); }
  Eigen::Isometry3d locateTarget() override {
    calls.push_back("locate");
    return Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.3, 0.1));
  }
  AngleMeasurement measure() override {
    calls.push_back("measure");
    t += 0.05;
    return {true, angle, "", radius_reading};
  }
  InPlaneGravity gravity(const Eigen::Isometry3d* target) override {
    calls.push_back(target ? "gravity@target" : "gravity");
    return InPlaneGravity{};
  }
  PlanAnswer plan(const PlanRequest& r) override {
    calls.push_back("plan");
    requests.push_back(r);
    const int cycles = static_cast<int>(std::lround(plan_seconds / 0.01));
    for (int i = 1; i <= cycles; ++i) {
      t += 0.01;
      if (during_plan) during_plan(0.01 * i);
      if (plan_polls) session->throwIfCancelled();
    }
    PlanAnswer a;
    a.initial_velocity = (r.target_angle - r.current_angle) / k_est;
    a.finger_distance = r.explore_away_from.empty() ? 0.0175 : 0.0183;
    a.predicted_angle = r.target_angle;
    a.predicted_stop_time = 0.2;
    a.steps_to_goal = 1;
    a.success_probability = 0.9;
    a.mu = k_est;
    a.xi = 1.0;
    a.success = true;
    if (std::abs(a.initial_velocity) > max_velocity) {
      if (!r.closest_if_unreachable) {
        a.success = false;
        a.message = "no plan reaches the target";
        return a;
      }
      a.initial_velocity = std::copysign(max_velocity, a.initial_velocity);
      a.predicted_angle = r.current_angle + k_est * a.initial_velocity;
      a.steps_to_goal = kUnreachable;
      a.message = "closest landing";
    }
    return a;
  }
  ExecutedPivot executePivot(double from, const PlanAnswer& a, const Eigen::Isometry3d* target) override {
    calls.push_back(target ? "pivot@target" : "pivot");
    if (target && !combine_feasible) throw CombineInfeasible{"joint position limit of left_w1 binds"};
    session->enterStage(PivotStage::kAccelerating);  // as the node names stages 1-3
    if (during_pivot) during_pivot();
    session->enterStage(PivotStage::kReleasing);
    session->throwIfCancelled();
    t += 0.5;
    angle = from + k_true * a.initial_velocity;
    ExecutedPivot e;
    e.initial_velocity = a.initial_velocity;
    e.stop.deceleration = 1000.0;
    if (target) e.reach_target = Eigen::VectorXd::Constant(7, 0.1);
    return e;
  }
  std::pair<FallbackOption, FallbackOption> planFallbacks(double, const PlanAnswer&, const Eigen::Isometry3d&) override {
    calls.push_back("fallbacks");
    return {rtp, ptr};
  }
  void grip() override { calls.push_back("grip"); }
  void resetToStart() override {
    calls.push_back("reset");
    t += 1.0;
  }
  void moveToJoints(const Eigen::VectorXd&, bool regrip) override {
    calls.push_back(regrip ? "reach" : "correct");
    t += 1.0;
  }
  PoseError poseError(const Eigen::Isometry3d&) override {
    calls.push_back("pose");
    PoseError e;
    e.position = pose_error;
    pose_error = 0.0001;  // after a correction
    return e;
  }
  IkSolution solveIk(const Eigen::Isometry3d&) override {
    calls.push_back("ik");
    IkSolution s;
    s.converged = true;
    s.q = Eigen::VectorXd::Zero(7);
    return s;
  }
  EstimateAnswer addObservation(const FrictionObservation& o) override {
    calls.push_back("estimate");
    EstimateAnswer a;
    if (!estimator_up) {
      a.status = EstimateAnswer::kUnavailable;
      a.message = "the friction estimator (add_observation) is not available (/pivot/add_observation)";
      return a;
    }
    if (std::abs(o.observed_angle - o.start_angle) > refuse_beyond) {
      a.status = EstimateAnswer::kRefused;
      a.message = "invalid observation: observed_angle outside the measurable range; estimate unchanged";
      return a;
    }
    received.push_back(o);
    const double k_seen = (o.observed_angle - o.start_angle) / o.initial_velocity;
    k_est += 0.5 * (k_seen - k_est);
    ++observations;
    a.status = EstimateAnswer::kAccepted;
    a.mu = k_est;
    a.xi = 1.0;
    a.identified = observations >= 2;
    a.observations_used = observations;
    return a;
  }

  int count(const std::string& what) const { return static_cast<int>(std::count(calls.begin(), calls.end(), what)); }
};

PivotSessionSettings settings() {
  PivotSessionSettings s;
  s.min_target = 0.0;
  s.plan_method = "dp";
  s.vary_finger_distance = false;
  s.closest_if_unreachable = true;
  s.max_probability_loss = 0.2;
  s.max_contact_loss = 0.01;
  s.gripper = GripperMapping{0.016, 0.057666};
  s.max_initial_velocity = 21.0;  // no envelope
  s.reach_correct_position = 0.002;
  s.reach_correct_orientation = 0.02;
  s.reach_position_tolerance = 0.01;
  s.reach_orientation_tolerance = 0.05;
  return s;
}

SessionGoal goal(double target, unsigned attempts, ReachStrategy reach = ReachStrategy::kNone) {
  SessionGoal g;
  g.goal.valid = true;
  g.goal.target_angle = target;
  g.goal.tolerance = 0.1;
  g.goal.max_attempts = attempts;
  g.goal.side = "left";
  g.reach = reach;
  return g;
}

struct SessionTest : ::testing::Test {
  FakePorts ports;
  PivotSession session{ports, settings()};
  SessionTest() { ports.session = &session; }
  SessionOutcome run(const SessionGoal& g) {
    ports.calls.clear();
    ports.requests.clear();
    session.begin(g);
    return session.run();
  }
};
}  // namespace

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

// ---- The measured grasp ----------------------------------------------------------------------------
TEST_F(SessionTest, AMeasuredGraspOffTheConfigurationIsPlannedWithAndCarriedByEachObservation) {
  ports.radius_reading = tagReading(0.104, 0.0015);  // configured 0.084
  // Six rests on the tool, as three attempts' grips and releases give: the force rises at 18.6 mm
  // (10 % per 0.25 mm); with the finger error of 0.1 mm per go, six fix d0 within 0.1 mm.
  ports.rests = {{0.0171, 60.0}, {0.0181, 20.0}, {0.0171, 60.0}, {0.0181, 20.0}, {0.0171, 60.0}, {0.0181, 20.0}};
  const SessionOutcome out = run(goal(0.79, 8));
  ASSERT_EQ(out.end, SessionOutcome::kSucceeded) << out.message;
  ASSERT_FALSE(ports.grasps_used.empty());
  EXPECT_TRUE(ports.grasps_used.back().radius_measured);
  EXPECT_DOUBLE_EQ(ports.grasps_used.back().radius, 0.104);
  EXPECT_TRUE(ports.grasps_used.back().d0_measured);
  EXPECT_NEAR(ports.grasps_used.back().d0, 0.0186, 1e-9);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, 0.104);
  EXPECT_NEAR(ports.requests.front().grasp_d0, 0.0186, 1e-9);
  ASSERT_FALSE(ports.received.empty());
  for (const FrictionObservation& o : ports.received) {
    EXPECT_DOUBLE_EQ(o.grasp_radius, 0.104);
    EXPECT_NEAR(o.grasp_d0, 0.0186, 1e-9);
  }
}

TEST_F(SessionTest, WithoutAGraspMeasurementTheConfiguredToolIsUsedWithAWarningNamingIt) {
  ports.radius_reading = GraspOffsetReading{};
  ports.radius_reading.message = "the tag's centre lies 0.005 m from the pivot axis";
  const SessionOutcome out = run(goal(0.79, 8));
  ASSERT_EQ(out.end, SessionOutcome::kSucceeded) << out.message;
  for (const GraspState& g : ports.grasps_used) EXPECT_FALSE(g.radius_measured);  // the news, not a change
  ASSERT_FALSE(ports.grasps_used.empty());
  EXPECT_NE(ports.grasps_used.back().message.find("0.005 m from the pivot axis"), std::string::npos);
  EXPECT_DOUBLE_EQ(session.grasp().radius, settings().grasp.radius);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, settings().grasp.radius);
  ASSERT_FALSE(ports.warnings.empty());
  EXPECT_NE(ports.warnings.front().find("0.005 m from the pivot axis"), std::string::npos) << ports.warnings.front();
  EXPECT_NE(ports.warnings.front().find("tool/radius"), std::string::npos) << ports.warnings.front();
}

TEST_F(SessionTest, AGraspMeasurementSwitchedOffLeavesTheConfiguredTool) {
  PivotSessionSettings s = settings();
  s.measure_grasp = false;
  PivotSession off(ports, s);
  ports.session = &off;
  ports.radius_reading = tagReading(0.104, 0.0015);
  off.begin(goal(0.79, 8));
  ASSERT_EQ(off.run().end, SessionOutcome::kSucceeded);
  // The node hears the configured grasp at the goal's start (its envelope), and nothing else.
  ASSERT_EQ(ports.grasps_used.size(), 1u);
  EXPECT_FALSE(ports.grasps_used.front().radius_measured);
  EXPECT_DOUBLE_EQ(ports.grasps_used.front().radius, s.grasp.radius);
  ASSERT_FALSE(ports.requests.empty());
  EXPECT_DOUBLE_EQ(ports.requests.front().grasp_radius, s.grasp.radius);
}
