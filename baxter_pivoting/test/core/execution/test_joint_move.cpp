// Unit tests for the smooth joint move (joint_move.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "baxter_pivoting/execution/joint_move.h"

using namespace baxter_pivoting;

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
