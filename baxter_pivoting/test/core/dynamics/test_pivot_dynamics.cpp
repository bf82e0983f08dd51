// Unit tests for the pivot model (paper Eq. 1-5, 7): closed form vs numeric, monotonicity,
// symmetry, energy, the paper's reachability finding, gravity holding and slipping, bad input.
#include <gtest/gtest.h>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

using namespace baxter_pivoting;

namespace {
PivotModel<double> paperModel(double g_p = 0.0, double direction = 0.0) {
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(0.00568, 11.976);
  m.gravity = {g_p, direction};
  return m;
}
IntegrationOptions numericOnly() {
  IntegrationOptions o;
  o.use_closed_form = false;
  return o;
}
const double kFingerDistances[] = {0.0171, 0.0175, 0.0179, 0.0183, 0.0187};
}  // namespace

TEST(PivotDynamics, NumericMatchesClosedFormOverPaperGrid) {
  const auto m = paperModel();
  double worst = 0.0, worst_t = 0.0;
  for (double d : kFingerDistances) {
    for (int i = 1; i <= 75; ++i) {
      const double w = 0.2 * i;
      const auto exact = closedFormPivot(m, 0.0, w, d);
      const auto numeric = simulate(m, 0.0, w, d, numericOnly());
      ASSERT_EQ(numeric.outcome, PivotOutcome::kHeld);
      worst = std::max(worst, std::abs(exact.final_angle - numeric.final_angle));
      worst_t = std::max(worst_t, std::abs(exact.stop_time - numeric.stop_time));
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_t, 1e-6);
  std::printf("numeric vs closed form over the paper grid: max |dtheta| %.2e rad, max |dt| %.2e s\n", worst, worst_t);
}

TEST(PivotDynamics, NumericMatchesClosedFormForLargeMu) {
  // The paper's wrong initial guess: the step adapts to the short viscous time constant.
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(0.1, 1.0);
  for (double d : kFingerDistances) {
    const auto exact = closedFormPivot(m, 0.0, 15.0, d);
    const auto numeric = simulate(m, 0.0, 15.0, d, numericOnly());
    EXPECT_NEAR(exact.final_angle, numeric.final_angle, 1e-6) << "d=" << d;
  }
}

TEST(PivotDynamics, ClosedFormStableAsMuVanishes) {
  PivotModel<double> m = paperModel();
  const double d = 0.0183, w = 10.0;
  const long double c = m.friction.xi * (m.tool.d0 - d);
  const long double J = m.tool.pivotInertia();
  for (double mu : {1e-4, 1e-5, 1e-6, 1e-9, 1e-12, 0.0}) {
    m.friction.mu = mu;
    // Reference in long double from the power series of 2 (x - ln(1 + x)) / x^2 and ln(1 + x) / x.
    const long double x = mu * w / c;
    long double energy = 0, time = 0, power = 1;
    for (int k = 0; k < 60; ++k, power *= -x) {
      energy += 2 * power / (k + 2);
      time += power / (k + 1);
    }
    const auto r = closedFormPivot(m, 0.0, w, d);
    ASSERT_TRUE(std::isfinite(r.final_angle)) << mu;
    EXPECT_NEAR(r.final_angle, double(J * w * w / (2 * c) * energy), 1e-9) << mu;
    EXPECT_NEAR(r.stop_time, double(J * w / c * time), 1e-9) << mu;
  }
}

TEST(PivotDynamics, MonotonicInVelocityAndFingerDistance) {
  const auto m = paperModel();
  for (double d : kFingerDistances) {
    double previous = 0.0;
    for (int i = 1; i <= 75; ++i) {
      const double theta = simulate(m, 0.0, 0.2 * i, d).final_angle;
      EXPECT_GT(theta, previous);
      previous = theta;
    }
  }
  for (double w : {2.0, 8.0, 15.0}) {
    double previous = 0.0;
    for (double d : kFingerDistances) {  // wider opening, less friction, further
      const double theta = simulate(m, 0.0, w, d, numericOnly()).final_angle;
      EXPECT_GT(theta, previous);
      previous = theta;
    }
  }
}

TEST(PivotDynamics, MirrorSymmetryForNegativeVelocity) {
  for (double g : {0.0, -1.7}) {
    const auto m = paperModel(g);
    for (double w : {1.0, 7.3, 15.0}) {
      const auto fwd = simulate(m, 0.0, w, 0.0179, numericOnly());
      const auto back = simulate(m, 0.0, -w, 0.0179, numericOnly());
      EXPECT_NEAR(fwd.final_angle, -back.final_angle, 1e-12);
      EXPECT_NEAR(fwd.stop_time, back.stop_time, 1e-12);
    }
  }
}

TEST(PivotDynamics, EnergyNeverGrows) {
  auto m = paperModel(-9.81);
  IntegrationOptions o = numericOnly();
  o.record_trajectory = true;
  const auto r = simulate(m, 0.2, 12.0, 0.0183, o);
  ASSERT_GT(r.trajectory.size(), 10u);
  const double J = m.tool.pivotInertia();
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& s : r.trajectory) {
    // Kinetic plus potential; the potential of torque m r g_p sin(theta) is m r g_p cos(theta).
    const double energy = 0.5 * J * s.omega * s.omega + m.tool.mass * m.tool.radius * m.gravity.g_p * std::cos(s.theta);
    EXPECT_LE(energy, previous + 1e-12);
    previous = energy;
  }
}

TEST(PivotDynamics, PaperFinding079NotReachableAt15ButAt21) {
  const auto m = paperModel();
  double best15 = 0.0;
  for (double d : kFingerDistances) best15 = std::max(best15, simulate(m, 0.0, 15.0, d).final_angle);
  EXPECT_LT(best15, 0.69);
  EXPECT_NEAR(simulate(m, 0.0, 15.0, 0.0187).final_angle, best15, 1e-12);  // widest goes furthest
  bool reached = false;
  for (double d : kFingerDistances) {
    const double theta = simulate(m, 0.0, 21.0, d).final_angle;
    reached = reached || (theta >= 0.69 && theta <= 0.89);
  }
  EXPECT_TRUE(reached);
}

TEST(PivotDynamics, GravityHoldsOrSlipsBack) {
  // g_p = -9.81 at a wide opening: the holding torque gamma (d0 - d) is far below m r g sin(theta).
  const auto weak = simulate(paperModel(-9.81), 0.0, 6.0, 0.0187, numericOnly());
  EXPECT_EQ(weak.outcome, PivotOutcome::kSlipsBack);
  // The paper's third experiment: g_p = -1.7, static friction alone keeps the tool at 0.35 rad.
  const auto firm = simulate(paperModel(-1.7), 0.0, 8.0, 0.0171, numericOnly());
  EXPECT_EQ(firm.outcome, PivotOutcome::kHeld);
  EXPECT_GT(firm.final_angle, 0.0);
  // Gravity against the motion stops the tool earlier than in the horizontal plane.
  EXPECT_LT(simulate(paperModel(-1.7), 0.0, 8.0, 0.0171, numericOnly()).final_angle,
            simulate(paperModel(0.0), 0.0, 8.0, 0.0171).final_angle);
}

TEST(PivotDynamics, StepperSticksThenSlidesBack) {
  auto m = paperModel(-9.81);
  PivotState<double> s{0.6, 0.0};
  const double d = 0.0187;
  // Too little squeeze to hold at 0.6 rad: it slides back toward theta = 0 and swings.
  for (int i = 0; i < 20; ++i) advance(m, s, 0.002, d, 0.0);
  EXPECT_LT(s.theta, 0.6);
  EXPECT_LT(s.omega, 0.0);
  // Gripped hard (d well below d0), an angle is held: no motion at all.
  PivotState<double> held{0.6, 0.0};
  EXPECT_TRUE(advance(m, held, 0.1, 0.0150, 0.0));
  EXPECT_DOUBLE_EQ(held.theta, 0.6);
}

TEST(PivotDynamics, StepperMatchesSimulate) {
  const auto m = paperModel(-1.7);
  const double d = 0.0179, w = 9.0;
  PivotState<double> s{0.0, w};
  bool stopped = false;
  for (int i = 0; i < 2000 && !stopped; ++i) stopped = advance(m, s, 0.002, d, 0.0);
  ASSERT_TRUE(stopped);
  EXPECT_NEAR(s.theta, simulate(m, 0.0, w, d, numericOnly()).final_angle, 1e-6);  // other step sequence
}

TEST(PivotDynamics, ExternalTorqueStartsRotationWhenItExceedsHolding) {
  const auto m = paperModel();
  const double d = 0.0183;
  const double hold = m.holdingTorque(d);
  PivotState<double> s{0.0, 0.0};
  EXPECT_TRUE(advance(m, s, 0.01, d, 0.9 * hold));
  EXPECT_EQ(s.theta, 0.0);
  EXPECT_FALSE(advance(m, s, 0.01, d, 3.0 * hold));
  EXPECT_GT(s.omega, 0.0);
}

TEST(PivotDynamics, OpenFingersAreNotHeld) {
  const auto m = paperModel();
  const auto r = simulate(m, 0.0, 5.0, 0.0189);
  EXPECT_EQ(r.outcome, PivotOutcome::kNotHeld);
  EXPECT_TRUE(std::isnan(r.final_angle));
  PivotState<double> s{0.0, 2.0};  // no friction at all: keeps turning
  advance(m, s, 0.1, 0.0195, 0.0);
  EXPECT_NEAR(s.omega, 2.0, 1e-12);
  EXPECT_NEAR(s.theta, 0.2, 1e-12);
}

TEST(PivotDynamics, StopIsAnInterpolatedEventNotAStep) {
  // With a coarse step the stop time still matches the closed form: the event is located inside.
  const auto m = paperModel();
  IntegrationOptions o = numericOnly();
  o.max_step = 0.01;
  o.relative_step = 1.0;
  const auto exact = closedFormPivot(m, 0.0, 3.0, 0.0175);
  const auto r = simulate(m, 0.0, 3.0, 0.0175, o);
  EXPECT_NEAR(r.stop_time, exact.stop_time, 1e-5);
  EXPECT_GT(std::fmod(r.stop_time, 0.01), 1e-4);  // not on the step grid
}

TEST(PivotDynamics, Eq7BothWays) {
  const double r = 0.084;
  for (double theta : {0.0, 0.5, -1.2}) {
    double vx, vy;
    gripperVelocityForAngularVelocity(10.0, 0.0, theta, r, &vx, &vy);
    EXPECT_NEAR(std::hypot(vx, vy), 0.84, 1e-12);
    EXPECT_NEAR(angularVelocityFromGripper(vx, vy, 0.0, theta, r), 10.0, 1e-12);
    // A gripper turning at 2 rad/s contributes directly; only 8 rad/s must come from translation.
    gripperVelocityForAngularVelocity(10.0, 2.0, theta, r, &vx, &vy);
    EXPECT_NEAR(std::hypot(vx, vy), 8.0 * r, 1e-12);
    EXPECT_NEAR(angularVelocityFromGripper(vx, vy, 2.0, theta, r), 10.0, 1e-12);
  }
  // Velocity along r (radial) transfers nothing.
  EXPECT_NEAR(angularVelocityFromGripper(1.0, 0.0, 0.0, 0.0, r), 0.0, 1e-12);
}

TEST(PivotDynamics, GravityDirectionGeneralisesEq5) {
  // Gravity given as a pivot-frame vector equals the Eq. 5 form rotated by its direction.
  const auto g = InPlaneGravity::fromPivotFrame(0.0, 1.7);
  EXPECT_NEAR(g.g_p, -1.7, 1e-12);
  EXPECT_NEAR(g.direction, M_PI / 2, 1e-12);
  PivotModel<double> a = paperModel(g.g_p, g.direction);
  // Design convention: torque = m r (g_y cos theta - g_x sin theta).
  for (double theta : {0.0, 0.4, 1.3}) {
    EXPECT_NEAR(a.gravityTorque(theta), a.tool.mass * a.tool.radius * (1.7 * std::cos(theta)), 1e-12);
  }
}

TEST(PivotDynamics, BadInputIsRejectedWithName) {
  const auto m = paperModel();
  auto message = [&](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { simulate(m, NAN, 1.0, 0.018); }).find("theta0"), std::string::npos);
  EXPECT_NE(message([&] { simulate(m, 0.0, INFINITY, 0.018); }).find("angular velocity"), std::string::npos);
  EXPECT_NE(message([&] { simulate(m, 0.0, 1.0, 0.0); }).find("finger distance"), std::string::npos);
  EXPECT_NE(message([&] { simulate(m, 0.0, 1.0, -0.01); }).find("finger distance"), std::string::npos);
  auto bad = m;
  bad.tool.inertia = 0.0;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("inertia"), std::string::npos);
  bad = m;
  bad.tool.mass = -1.0;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("mass"), std::string::npos);
  bad = m;
  bad.tool.radius = NAN;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("radius"), std::string::npos);
  bad = m;
  bad.friction.mu = -0.1;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("mu"), std::string::npos);
  bad = m;
  bad.friction.xi = -1.0;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("xi"), std::string::npos);
  bad = m;
  bad.gravity.g_p = 12.0;
  EXPECT_NE(message([&] { simulate(bad, 0.0, 1.0, 0.018); }).find("gravity"), std::string::npos);
}

TEST(PivotDynamics, ClosingTheFingersStopsAndHoldsTheTool) {
  // The stepping interface takes the finger distance of each step: a tool rotating at a wide
  // opening is caught when the fingers close (the executor's re-grip, paper Sec. IV-A.3).
  const auto m = paperModel(-9.81);
  PivotState<double> s{0.0, 12.0};
  for (int i = 0; i < 5; ++i) advance(m, s, 0.002, 0.0187, 0.0);
  ASSERT_GT(s.omega, 1.0);
  const double caught_at = s.theta;
  bool stopped = false;
  for (int i = 0; i < 50 && !stopped; ++i) stopped = advance(m, s, 0.002, 0.0150, 0.0);
  EXPECT_TRUE(stopped);
  const double held_at = s.theta;
  EXPECT_GT(held_at, caught_at);
  for (int i = 0; i < 100; ++i) advance(m, s, 0.002, 0.0150, 0.0);
  EXPECT_DOUBLE_EQ(s.theta, held_at);  // gripped: gravity cannot move it
}
