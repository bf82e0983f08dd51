// The fake ports and fixture the pivot session's unit tests share (test_pivot_session.cpp,
// test_pivot_session_grasp.cpp): Algorithm 1's attempt loop on a simulated clock. The fake world
// turns the tool by k_true * theta_dot_0; the fake planner asks for (target - angle) / k_est, and
// the fake estimator moves k_est halfway to what each observation shows, so a wrong guess takes
// several attempts (the shape of Fig. 9).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/pivot_session.h"

namespace baxter_pivoting {
namespace session_test {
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
  std::vector<std::string> warnings, infos;

  double now() override { return t; }
  void log(LogLevel level, const std::string& line) override {
    (level == LogLevel::kWarn ? warnings : infos).push_back(line);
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
}  // namespace session_test
}  // namespace baxter_pivoting
