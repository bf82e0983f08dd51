// Unit tests for stage 1's Eq. 7 velocity and its ramp profile (stage1_profile.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/execution/stage1_profile.h"

using namespace baxter_pivoting;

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
