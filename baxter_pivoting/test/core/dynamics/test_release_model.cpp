// The stage-2 release model: the coupling's lever, the inertial torque, and the finite stop
// against the simulated world's own stepping (SimTool, which calls advance() at the physics rate
// with the pivot frame's acceleration), over a grid of decelerations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ceres/jet.h>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/sim/sim_tool.h"

using namespace baxter_pivoting;

namespace {

const ToolParameters kTool;  // the paper's tool
const auto kFriction = FrictionParameters<double>::make(0.00568, 11.976);

PivotModel<double> model(double g_p = 0.0, double direction = 0.0) {
  PivotModel<double> m;
  m.tool = kTool;
  m.friction = kFriction;
  m.gravity = {g_p, direction};
  return m;
}

// The world's way: the pivot point, moving along r_perp(theta0) at the speed that gives
// theta_dot0 through `coupling`, decelerates uniformly at beta (of the equivalent velocity) while
// SimTool steps at 0.1 ms; then the tool runs free until it rests.
double worldLanding(InertialCoupling coupling, double theta0, double theta_dot0, double d, double beta,
                    const InPlaneGravity& gravity) {
  SimTool tool(kTool, kFriction, coupling, theta0);
  const double dt = 1e-4;
  const double lever = couplingLength(kTool, coupling);
  const double sign = theta_dot0 < 0 ? -1.0 : 1.0;
  // a_P = -sgn L beta r_perp(theta0): the pivot's velocity L theta_dot0 r_perp falls to zero.
  const double a_x = sign * lever * beta * std::sin(theta0), a_y = -sign * lever * beta * std::cos(theta0);
  PivotMotion motion;
  // Gravity in the pivot frame that gives (g_p, direction): -g_p (cos, sin) in x-y.
  motion.gravity = Eigen::Vector3d(-gravity.g_p * std::cos(gravity.direction), -gravity.g_p * std::sin(gravity.direction),
                                   gravity.g_p == 0.0 ? -9.81 : 0.0);
  const double duration = std::abs(theta_dot0) / beta;
  double t = 0.0;
  for (; t + 1e-12 < duration; t += dt) {
    const double h = std::min(dt, duration - t);
    motion.linear_acceleration = Eigen::Vector3d(a_x, a_y, 0.0);
    tool.step(h, d, motion);
  }
  motion.linear_acceleration.setZero();
  for (int k = 0; k < 200000 && !(tool.atRest() && t > duration + 1e-3); ++k, t += dt) tool.step(dt, d, motion);
  EXPECT_TRUE(tool.atRest());
  return tool.theta();
}

}  // namespace

TEST(ReleaseModel, CouplingLengthIsRForEq7AndJOverMrForARigidBody) {
  EXPECT_DOUBLE_EQ(couplingLength(kTool, InertialCoupling::kEq7), kTool.radius);
  const double j = kTool.inertia + kTool.mass * kTool.radius * kTool.radius;
  EXPECT_NEAR(couplingLength(kTool, InertialCoupling::kRigidBody), j / (kTool.mass * kTool.radius), 1e-12);
  // Longer than r: a rigid body takes less of the pivot's velocity than Eq. 7 says (0.747 for the paper's tool).
  EXPECT_NEAR(kTool.radius / couplingLength(kTool, InertialCoupling::kRigidBody), 0.747, 1e-3);
}

TEST(ReleaseModel, ParsesCouplingNamesAndRefusesOthers) {
  EXPECT_EQ(parseInertialCoupling("rigid_body", "x"), InertialCoupling::kRigidBody);
  EXPECT_EQ(parseInertialCoupling("eq7", "x"), InertialCoupling::kEq7);
  try {
    parseInertialCoupling("magic", "/pivot/model/coupling");
    FAIL() << "accepted 'magic'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/pivot/model/coupling"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(toString(InertialCoupling::kEq7), "eq7");
}

TEST(ReleaseModel, InertialTorqueOfAnAbruptStopGivesOmegaOverTheLever) {
  // An impulse of the pivot's velocity v along r_perp(0) = y in 1 ms hands the tool v / L.
  for (InertialCoupling c : {InertialCoupling::kEq7, InertialCoupling::kRigidBody}) {
    const double v = 1.0, dt = 1e-3;
    const double torque = inertialTorque(kTool, c, 0.0, 0.0, -v / dt, 0.0);
    EXPECT_NEAR(torque * dt / kTool.pivotInertia(), v / couplingLength(kTool, c), 1e-12);
  }
}

TEST(ReleaseModel, InstantaneousStopIsExactlyThePapersModel) {
  const auto m = model();
  const auto a = simulateRelease(m, 0.1, 14.8, 0.0183, StopProfile::instantaneous());
  const auto b = simulate(m, 0.1, 14.8, 0.0183);
  EXPECT_EQ(a.final_angle, b.final_angle);
  EXPECT_EQ(a.stop_time, b.stop_time);
}

TEST(ReleaseModel, AVeryFastStopTendsToTheInstantaneousOne) {
  const auto m = model();
  const double instant = simulate(m, 0.0, 15.0, 0.0179).final_angle;
  EXPECT_NEAR(simulateRelease(m, 0.0, 15.0, 0.0179, StopProfile::finite(1e6)).final_angle, instant, 1e-3);
}

TEST(ReleaseModel, AFiniteStopLandsShortByAboutHalfTheStopTimesTheVelocity) {
  // Coulomb friction acts while the gripper decelerates, and the tool only reaches theta_dot_0
  // at the stop's end: it lands about theta_dot_0 T / 2 short (exact for pure Coulomb, cos ~ 1).
  auto m = model();
  m.friction.mu = 0.0;
  for (double beta : {300.0, 1000.0}) {
    const double v = 15.0, t_stop = v / beta;
    const double instant = simulate(m, 0.0, v, 0.0179).final_angle;
    const double finite = simulateRelease(m, 0.0, v, 0.0179, StopProfile::finite(beta)).final_angle;
    EXPECT_NEAR(instant - finite, v * t_stop / 2.0, 0.2 * v * t_stop / 2.0) << "beta " << beta;
  }
}

TEST(ReleaseModel, FiniteStopMatchesTheSimulatedWorldOverAGridOfDecelerations) {
  int cases = 0, instant_misses = 0;
  double worst = 0.0;
  for (InertialCoupling c : {InertialCoupling::kRigidBody, InertialCoupling::kEq7})
    for (double beta : {150.0, 400.0, 940.0, 3000.0})
      for (double v : {6.0, 15.0, 21.0, -15.0})
        for (double d : {0.0171, 0.0183})
          for (InPlaneGravity g : {InPlaneGravity{0.0, 0.0}, InPlaneGravity{-1.7, 0.0}}) {
            const double theta0 = v > 0 ? 0.1 : 0.9;
            const auto predicted = simulateRelease(model(g.g_p, g.direction), theta0, v, d, StopProfile::finite(beta));
            ASSERT_TRUE(predicted.outcome == PivotOutcome::kHeld || predicted.outcome == PivotOutcome::kSlipsBack);
            const double world = worldLanding(c, theta0, v, d, beta, g);
            EXPECT_NEAR(predicted.final_angle, world, 0.01)
                << toString(c) << " beta " << beta << " v " << v << " d " << d << " g_p " << g.g_p;
            worst = std::max(worst, std::abs(predicted.final_angle - world));
            // The paper's instantaneous stop, for contrast: it should be visibly worse.
            const auto instant = simulateRelease(model(g.g_p, g.direction), theta0, v, d, StopProfile::instantaneous());
            if (std::abs(instant.final_angle - world) > 0.02) ++instant_misses;
            ++cases;
          }
  EXPECT_EQ(cases, 128);
  EXPECT_GT(instant_misses, cases / 2) << "the grid does not tell a finite stop from an instantaneous one";
  std::printf("finite-stop model vs world: worst %.4f rad over %d cases; instantaneous model off by > 0.02 rad in %d\n",
              worst, cases, instant_misses);
}

TEST(ReleaseModel, GivesDerivativesThroughTheStop) {
  // The estimator differentiates the landing with respect to mu and xi through the stop (Jets):
  // the Jet's derivative matches central differences.
  using Jet = ceres::Jet<double, 2>;
  PivotModel<Jet> jm;
  jm.tool = kTool;
  jm.friction = FrictionParameters<Jet>::make(Jet(0.00568, 0), Jet(11.976, 1));
  const Jet landing = simulateRelease(jm, Jet(0.0), Jet(15.0), 0.0179, StopProfile::finite(900.0)).final_angle;
  auto at = [](double mu, double xi) {
    PivotModel<double> m = model();
    m.friction = FrictionParameters<double>::make(mu, xi);
    return simulateRelease(m, 0.0, 15.0, 0.0179, StopProfile::finite(900.0)).final_angle;
  };
  const double h_mu = 1e-7, h_xi = 1e-5;
  EXPECT_NEAR(landing.a, at(0.00568, 11.976), 1e-12);
  const double d_mu = (at(0.00568 + h_mu, 11.976) - at(0.00568 - h_mu, 11.976)) / (2 * h_mu);
  const double d_xi = (at(0.00568, 11.976 + h_xi) - at(0.00568, 11.976 - h_xi)) / (2 * h_xi);
  EXPECT_LT(landing.v[1], 0.0);  // more friction, shorter pivot
  EXPECT_NEAR(landing.v[0], d_mu, 1e-3 * std::abs(d_mu));
  EXPECT_NEAR(landing.v[1], d_xi, 1e-3 * std::abs(d_xi));
}

TEST(ReleaseModel, RefusesANonPositiveDeceleration) {
  EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(0.0)), std::invalid_argument);
  EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(-5.0)), std::invalid_argument);
  EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(NAN)), std::invalid_argument);
}
