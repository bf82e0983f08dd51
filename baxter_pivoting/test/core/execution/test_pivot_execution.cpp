// Unit tests for the executor's ROS-free part: Eq. 7 stage-1 velocity, the ramp profile, the
// release and re-grip timing, the gripper mapping, goal checks and the attempt CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/pivot_execution.h"
#include "baxter_pivoting/planner/pivot_mdp.h"

using namespace baxter_pivoting;

TEST(GripperMapping, RoundTripsAndClips) {
  GripperMapping m{0.016, 0.057666};
  EXPECT_NO_THROW(m.validate());
  EXPECT_NEAR(m.percentFromDistance(0.016), 0.0, 1e-12);
  EXPECT_NEAR(m.percentFromDistance(0.057666), 100.0, 1e-9);
  EXPECT_NEAR(m.distanceFromPercent(m.percentFromDistance(0.0187)), 0.0187, 1e-12);
  EXPECT_DOUBLE_EQ(m.percentFromDistance(0.001), 0.0);
  EXPECT_DOUBLE_EQ(m.percentFromDistance(0.2), 100.0);
  EXPECT_THROW(m.percentFromDistance(NAN), std::invalid_argument);
  GripperMapping bad{0.05, 0.01};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Stage1Velocity, TranslationGivesThePlannedAngularVelocityByEq7) {
  const double r = 0.084;
  for (double theta : {0.0, 0.4, -1.0, 2.0}) {
    for (double w : {1.5, -3.0}) {
      const auto v = stage1Velocity(w, theta, r, 0.0);
      EXPECT_DOUBLE_EQ(v.omega_z, 0.0);
      // Eq. 7 forwards gives back the planned velocity; the motion is along r_perp only.
      EXPECT_NEAR(angularVelocityFromGripper(v.v_x, v.v_y, v.omega_z, theta, r), w, 1e-12);
      EXPECT_NEAR(v.v_x * std::cos(theta) + v.v_y * std::sin(theta), 0.0, 1e-12);
      EXPECT_NEAR(v.linearSpeed(), std::abs(w) * r, 1e-12);
    }
  }
}

TEST(Stage1Velocity, RotationFractionSplitsBetweenTurnAndTranslation) {
  const auto half = stage1Velocity(2.0, 0.3, 0.084, 0.5);
  EXPECT_DOUBLE_EQ(half.omega_z, 1.0);
  EXPECT_NEAR(angularVelocityFromGripper(half.v_x, half.v_y, half.omega_z, 0.3, 0.084), 2.0, 1e-12);
  const auto turn = stage1Velocity(2.0, 0.3, 0.084, 1.0);
  EXPECT_NEAR(turn.linearSpeed(), 0.0, 1e-15);
  EXPECT_THROW(stage1Velocity(2.0, 0.3, 0.084, 1.5), std::invalid_argument);
  EXPECT_THROW(stage1Velocity(NAN, 0.3, 0.084, 0.0), std::invalid_argument);
  EXPECT_THROW(stage1Velocity(1.0, 0.3, 0.0, 0.0), std::invalid_argument);
}

TEST(Stage1Profile, RampRespectsTheAccelerationLimit) {
  const auto v = stage1Velocity(3.0, 0.0, 0.084, 0.0);  // 0.252 m/s
  const double a_max = 2.0;
  const auto p = makeStage1Profile(v, a_max, 10.0, 0.1);
  EXPECT_DOUBLE_EQ(p.cruise_time, 0.1);
  EXPECT_DOUBLE_EQ(p.stopTime(), p.ramp_time + 0.1);
  // Numerically differentiate the commanded speed: never above the limit, and it does get near it.
  double peak = 0.0;
  const double dt = 1e-4;
  for (double t = 0.0; t < p.stopTime(); t += dt) {
    const double a = (p.scaleAt(t + dt) - p.scaleAt(t)) * v.linearSpeed() / dt;
    peak = std::max(peak, a);
  }
  EXPECT_LE(peak, a_max * (1 + 1e-3));
  EXPECT_GT(peak, 0.95 * a_max);
  EXPECT_DOUBLE_EQ(p.scaleAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.scaleAt(p.ramp_time), 1.0);
  EXPECT_DOUBLE_EQ(p.scaleAt(p.stopTime()), 1.0);
  // Distance = mean speed over the ramp + cruise.
  double travelled = 0.0;
  const int steps = static_cast<int>(std::round(p.stopTime() / dt));
  const double h = p.stopTime() / steps;
  for (int i = 0; i < steps; ++i) travelled += p.scaleAt((i + 0.5) * h) * v.linearSpeed() * h;
  EXPECT_NEAR(travelled, p.distance(v.linearSpeed()), 1e-5);
  EXPECT_THROW(makeStage1Profile(v, 0.0, 10.0, 0.1), std::invalid_argument);
  EXPECT_THROW(makeStage1Profile(v, 1.0, 10.0, -0.1), std::invalid_argument);
}

TEST(Stage1Profile, AngularLimitCanBind) {
  const auto v = stage1Velocity(3.0, 0.0, 0.084, 1.0);  // pure turn at 3 rad/s
  const auto p = makeStage1Profile(v, 2.0, 5.0, 0.0);
  EXPECT_NEAR(p.ramp_time, 0.5 * M_PI * 3.0 / 5.0, 1e-12);
}

TEST(ReleaseTiming, FingersReachTheTargetAtTheSyncPoint) {
  GripperTiming g{0.05, 0.1};
  // From 16.5 mm to 18.7 mm: 2.2 mm at 0.1 m/s = 22 ms, plus 50 ms latency.
  const double t = releaseCommandTime(g, 0.0165, 0.0187, 0.0);
  EXPECT_NEAR(t, -(0.05 + 0.022), 1e-12);
  // The command time plus the travel lands on the sync point, for any offset.
  for (double offset : {-0.02, 0.0, 0.03}) {
    const double cmd = releaseCommandTime(g, 0.0165, 0.0187, offset);
    EXPECT_NEAR(cmd + g.travelTime(0.0165, 0.0187), offset, 1e-12);
  }
  EXPECT_THROW(releaseCommandTime(GripperTiming{0.05, 0.0}, 0.0165, 0.0187, 0.0), std::invalid_argument);
  EXPECT_THROW(releaseCommandTime(g, NAN, 0.0187, 0.0), std::invalid_argument);
}

TEST(RegripTiming, FingersCloseAtThePredictedStop) {
  GripperTiming g{0.05, 0.1};
  const double cmd = regripCommandTime(g, 0.0187, 0.0165, 0.04, 0.2);
  EXPECT_NEAR(cmd + g.travelTime(0.0187, 0.0165), 0.04 + 0.2, 1e-12);
  EXPECT_THROW(regripCommandTime(g, 0.0187, 0.0165, 0.04, -1.0), std::invalid_argument);
}

TEST(Goal, DefaultsAreFilledIn) {
  PivotGoalLimits limits;
  PivotGoalRequest goal;
  goal.target_angle = 0.79;
  const auto r = resolveGoal(goal, limits, 0.05, 8);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.tolerance, 0.05);
  EXPECT_EQ(r.max_attempts, 8u);
  EXPECT_EQ(r.side, "left");
  goal.tolerance = 0.1;
  goal.max_attempts = 3;
  goal.side = "left";
  const auto s = resolveGoal(goal, limits, 0.05, 8);
  ASSERT_TRUE(s.valid);
  EXPECT_DOUBLE_EQ(s.tolerance, 0.1);
  EXPECT_EQ(s.max_attempts, 3u);
}

TEST(Goal, BadGoalsAreRejectedWithAReason) {
  PivotGoalLimits limits;
  auto reason = [&](PivotGoalRequest g) {
    const auto r = resolveGoal(g, limits, 0.05, 8);
    EXPECT_FALSE(r.valid);
    return r.reason;
  };
  PivotGoalRequest g;
  g.target_angle = NAN;
  EXPECT_NE(reason(g).find("target_angle"), std::string::npos);
  g.target_angle = 4.0;
  EXPECT_NE(reason(g).find("outside"), std::string::npos);
  g.target_angle = 0.5;
  g.tolerance = -0.1;
  EXPECT_NE(reason(g).find("tolerance"), std::string::npos);
  g.tolerance = INFINITY;
  EXPECT_NE(reason(g).find("tolerance"), std::string::npos);
  g.tolerance = 0.0;
  g.max_attempts = 1000;
  EXPECT_NE(reason(g).find("max_attempts"), std::string::npos);
  g.max_attempts = 0;
  g.side = "middle";
  EXPECT_NE(reason(g).find("side"), std::string::npos);
  g.side = "right";
  EXPECT_NE(reason(g).find("right"), std::string::npos);
}

TEST(Goal, AHugeSideIsQuotedCut) {
  PivotGoalRequest g;
  g.target_angle = 0.5;
  g.side = std::string(10000, 'x');
  const auto r = resolveGoal(g, PivotGoalLimits{}, 0.05, 8);
  EXPECT_FALSE(r.valid);
  EXPECT_LT(r.reason.size(), 200u) << r.reason.substr(0, 300);
  EXPECT_NE(r.reason.find("10000 characters"), std::string::npos) << r.reason;
}

TEST(ClipEchoed, KeepsShortTextAndCutsLongText) {
  EXPECT_EQ(clipEchoed("left"), "left");
  EXPECT_EQ(clipEchoed(std::string(40, 'a')), std::string(40, 'a'));
  EXPECT_EQ(clipEchoed(std::string(41, 'a')), std::string(40, 'a') + "... (41 characters)");
  EXPECT_EQ(clipEchoed("abcdef", 3), "abc... (6 characters)");
}

TEST(Goal, ToleranceTest) {  // the executor's test of a goal is the planner's GoalRegion
  EXPECT_TRUE((GoalRegion{0.79, 0.05}.contains(0.80)));
  EXPECT_TRUE((GoalRegion{0.79, 0.05}.contains(0.745)));
  EXPECT_FALSE((GoalRegion{0.79, 0.05}.contains(0.70)));
  EXPECT_FALSE((GoalRegion{0.79, 0.05}.contains(NAN)));
}

TEST(AttemptLog, CsvHasAHeaderOnceAndOneLinePerAttempt) {
  const std::string path = ::testing::TempDir() + "executor_attempts_test.csv";
  std::remove(path.c_str());
  AttemptLog a("goal1");
  AttemptEntry e;
  e.attempt = 1;
  e.target_angle = 0.79;
  e.tolerance = 0.05;
  e.observed_angle = 0.5;
  e.mu = 0.01;
  e.xi = 5.0;
  a.add(e);
  e.attempt = 2;
  e.observed_angle = 0.78;
  e.reached = true;
  a.add(e);
  std::string error;
  ASSERT_TRUE(a.appendCsv(path, &error)) << error;
  AttemptLog b("goal2");
  b.add(e);
  ASSERT_TRUE(b.appendCsv(path, &error)) << error;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], AttemptLog::csvHeader());
  EXPECT_EQ(lines[1].rfind("goal1,1,0.79,0.05,", 0), 0u);
  EXPECT_EQ(lines[2].substr(lines[2].size() - 2), ",1");
  EXPECT_EQ(lines[3].rfind("goal2,2,", 0), 0u);
  std::remove(path.c_str());
  EXPECT_FALSE(a.appendCsv("/nonexistent_dir/x.csv", &error));
  EXPECT_NE(error.find("/nonexistent_dir"), std::string::npos);
}

TEST(PlaneGravityFromPivotFrame, MatchesTheDynamicsCoreAndLevelsSmallTilts) {
  const auto g = planeGravityFromPivotFrame(1.7, 0.0, 0.05);
  const auto ref = InPlaneGravity::fromPivotFrame(1.7, 0.0);
  EXPECT_DOUBLE_EQ(g.g_p, ref.g_p);
  EXPECT_DOUBLE_EQ(g.direction, ref.direction);
  EXPECT_NEAR(g.g_p, -1.7, 1e-12);
  const auto tilted = planeGravityFromPivotFrame(0.0, -2.0, 0.05);
  EXPECT_NEAR(tilted.direction, -M_PI / 2, 1e-12);
  // The torque the core computes from it: m r g_p sin(theta - direction) = m r (g_y cos - g_x sin).
  PivotModel<double> m;
  m.gravity = {tilted.g_p, tilted.direction};
  const double theta = 0.3;
  EXPECT_NEAR(m.gravityTorque(theta), m.tool.mass * m.tool.radius * (-2.0 * std::cos(theta)), 1e-12);
  const auto level = planeGravityFromPivotFrame(0.03, 0.02, 0.05);
  EXPECT_DOUBLE_EQ(level.g_p, 0.0);
  EXPECT_THROW(planeGravityFromPivotFrame(NAN, 0.0, 0.05), std::invalid_argument);
}

TEST(JointMove, BoundsVelocityAndAccelerationAndArrives) {
  const std::vector<double> a{0.0, 1.0, -0.5}, b{0.8, 1.0, 0.1};
  const double v_max = 0.6, a_max = 2.0;
  JointMove move(a, b, v_max, a_max);
  ASSERT_GT(move.duration(), 0.0);
  const double dt = 1e-3;
  double peak_v = 0.0, peak_a = 0.0;
  for (double t = dt; t < move.duration() - dt; t += dt) {
    const auto q0 = move.at(t - dt), q1 = move.at(t), q2 = move.at(t + dt);
    for (size_t i = 0; i < 3; ++i) {
      peak_v = std::max(peak_v, std::abs(q2[i] - q0[i]) / (2 * dt));
      peak_a = std::max(peak_a, std::abs(q2[i] - 2 * q1[i] + q0[i]) / (dt * dt));
    }
  }
  // The velocity is the derivative of the positions.
  for (double t : {0.1 * move.duration(), 0.5 * move.duration(), 0.9 * move.duration()}) {
    const auto v = move.velocityAt(t), q0 = move.at(t - dt), q2 = move.at(t + dt);
    for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(v[i], (q2[i] - q0[i]) / (2 * dt), 1e-5);
  }
  EXPECT_DOUBLE_EQ(move.velocityAt(move.duration() + 1.0)[0], 0.0);
  EXPECT_LE(peak_v, v_max * 1.001);
  EXPECT_LE(peak_a, a_max * 1.01);
  EXPECT_GT(std::max(peak_v / v_max, peak_a / a_max), 0.98);  // one of the limits binds
  const auto end = move.at(move.duration() + 1.0);
  for (size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(end[i], b[i]);
  EXPECT_EQ(move.at(-1.0), a);
  EXPECT_DOUBLE_EQ(JointMove(a, a, v_max, a_max).duration(), 0.0);
  EXPECT_THROW(JointMove(a, {0.0}, v_max, a_max), std::invalid_argument);
  EXPECT_THROW(JointMove(a, b, 0.0, a_max), std::invalid_argument);
}

TEST(JointMove, AVelocityLimitPerJointTimesTheMoveByTheSlowestJointForItsDistance) {
  // Joint 0 moves 0.8 at 0.5 rad/s, joint 2 moves 1.2 at 2 rad/s: joint 0 sets the time though joint 2
  // moves farther. A long move cruises at joint 0's limit between two ramps, each (pi/2) 1.2 / (1.6 a)
  // long (joint 2's peak acceleration is a): T = 1.6 s + the ramp, not a cosine's pi/2 x 1.6 s.
  const std::vector<double> a{0.0, 1.0, -0.5}, b{0.8, 1.0, 0.7};
  const std::vector<double> limits{0.5, 0.1, 2.0};
  const JointMove move(a, b, limits, 100.0);
  const double ramp = 0.5 * M_PI * 1.2 / (1.6 * 100.0);
  EXPECT_NEAR(move.duration(), 0.8 / 0.5 + ramp, 1e-12);
  const auto v = move.velocityAt(0.5 * move.duration());
  EXPECT_NEAR(std::abs(v[0]), 0.5, 1e-9);
  EXPECT_LT(std::abs(v[2]), 2.0);
  // Positions and velocities agree through the ramps and the cruise, and the move ends at rest.
  const double dt = 1e-5;
  for (double t : {0.3 * ramp, ramp, 0.5 * move.duration(), move.duration() - 0.5 * ramp}) {
    const auto q0 = move.at(t - dt), q1 = move.at(t + dt), vt = move.velocityAt(t);
    for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(vt[i], (q1[i] - q0[i]) / (2 * dt), 1e-6) << "at " << t;
  }
  EXPECT_NEAR(move.at(move.duration() - 1e-9)[2], 0.7, 1e-6);
  EXPECT_NEAR(move.velocityAt(move.duration() - 1e-6)[2], 0.0, 1e-6);
  // A short move is one cosine: its peak velocity (pi/2) D / T then stays under the limit.
  const JointMove short_move(a, {0.01, 1.0, -0.5}, limits, 2.0);
  EXPECT_NEAR(short_move.duration(), M_PI * std::sqrt(0.5 * 0.01 / 2.0), 1e-12);
  // The same limit for every joint: the scalar constructor's move.
  EXPECT_DOUBLE_EQ(JointMove(a, b, std::vector<double>(3, 0.6), 2.0).duration(), JointMove(a, b, 0.6, 2.0).duration());
  EXPECT_THROW(JointMove(a, b, std::vector<double>{0.5, 0.5}, 2.0), std::invalid_argument);
  EXPECT_THROW(JointMove(a, b, std::vector<double>{0.5, 0.0, 0.5}, 2.0), std::invalid_argument);
}
