// The stage-2 release model: the coupling's lever, the inertial torque, and the finite stop
// against the simulated world's own stepping (SimTool, which calls advance() at the physics rate
// with the pivot frame's acceleration), over a grid of decelerations, and against Baxter's arm
// braking joint by joint after the executor's stage 1 (the split of theta_dot_0).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ceres/jet.h>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/sim/sim_tool.h"
#include "baxter_pivoting/testing/baxter_arm.h"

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


// ---- Against Baxter's stop ----------------------------------------------------------------------
// Stage 1 by the executor's law (config/robot.yaml envelope/*) on the kinematic model, then every
// joint decelerating at its limit (joint_acceleration_limits) while the world's tool (SimTool,
// through PivotMotionTracker, as sim_baxter steps it) feels the pivot frame's real accelerations.
// The model knows only theta_dot_0, the stop's deceleration and the split of theta_dot_0 the
// envelope tabulates: the gripper's turn and the pivot point's motion along the tool.
namespace {

const std::vector<double> kJointAccelerations{20, 60, 30, 50, 450, 245, 450};
constexpr double kFinger = 0.0179;

// config/robot.yaml's envelope: law eq7, the grip-torque ramp, the stop-time weighting.
Stage1Setup executorSetup() {
  Stage1Setup s = baxter_pivoting::testing::executorEq7Stage1Setup(kTool.radius, kJointAccelerations);
  s.tool_mass = kTool.mass;
  s.tool_inertia = kTool.inertia;
  s.coupling = InertialCoupling::kRigidBody;
  s.stage1.max_stop_time = 0.05;
  return s;
}

// The stop as Baxter's joints do it: each braking at its own limit from (q, qd) while the tool, at
// finger distance d, feels the pivot frame's accelerations; the tool's angle once all is at rest.
double brakeToRest(const ArmKinematics& arm, const Stage1Setup& setup, Eigen::VectorXd q, Eigen::VectorXd qd, double d,
                   SimTool* tool, PivotMotionTracker* tracker) {
  const double dt = 1e-4;
  for (int k = 0; k < 400000; ++k) {
    Eigen::VectorXd next = qd;
    for (Eigen::Index i = 0; i < qd.size(); ++i) {
      const double slower = std::max(0.0, std::abs(qd[i]) - kJointAccelerations[static_cast<std::size_t>(i)] * dt);
      next[i] = std::copysign(slower, qd[i]);
    }
    q += 0.5 * (qd + next) * dt;
    qd = next;
    tool->step(dt, d, tracker->update(arm.forward(q) * setup.tip_T_pivot, arm.jacobianAt(q, setup.tip_T_pivot) * qd, dt));
    if (qd.isZero() && tool->atRest()) break;
  }
  EXPECT_TRUE(tool->atRest());
  return tool->theta();
}

// Where the world's tool lands: at rest relative to the gripper at theta0 when the stop begins,
// the joints at the end of the cruise (check), each braking at its own limit, then holding.
double armWorldLanding(const ArmKinematics& arm, const Stage1Setup& setup, const Stage1Check& check, double theta0,
                       double theta_dot0, double d, double opening_speed) {
  SimTool tool(kTool, kFriction, setup.coupling, theta0);
  PivotMotionTracker tracker;
  Eigen::VectorXd q = check.stop_pose, qd = check.peak_velocity;
  const double dt = 1e-4;
  auto twist = [&]() -> Eigen::Matrix<double, 6, 1> { return arm.jacobianAt(q, setup.tip_T_pivot) * qd; };
  tracker.update(arm.forward(q) * setup.tip_T_pivot, twist(), dt);  // the cruise: no acceleration yet
  // The fingers open from the grip (16 mm) to d at opening_speed while the executor's law still
  // drives the cruise, arriving at d when the stop begins (as the executor times them).
  const double grip = 0.016, opening = opening_speed > 0.0 ? (d - grip) / opening_speed : 0.0;
  for (double t = 0.0; t + 1e-12 < opening; t += dt) {
    double scale = 1.0;
    qd = stage1JointVelocities(arm, q, setup, theta0, theta_dot0, 1.0, &scale);
    q += qd * dt;
    tool.step(dt, std::min(d, grip + opening_speed * (t + dt)), tracker.update(arm.forward(q) * setup.tip_T_pivot, twist(), dt));
  }
  return brakeToRest(arm, setup, q, qd, d, &tool, &tracker);
}

}  // namespace

TEST(ReleaseOnBaxter, TheSplitOfThetaDot0PredictsTheStopOfTheArmInBothDirections) {
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  const Stage1Setup setup = executorSetup();
  const Eigen::Vector3d axis = pivotAxis(arm, setup.start_pose, setup.tip_T_pivot);
  ASSERT_GT(std::abs(axis.z()), 0.999) << "the pivot plane must be horizontal (no in-plane gravity here)";
  PivotModel<double> model;
  model.tool = kTool;
  model.friction = kFriction;
  // The bench_direction_e2e cases: two upward, two downward pivots.
  struct Case { double theta0, velocity; };
  double worst_split = 0.0;
  for (const Case c : {Case{0.0, 14.0}, Case{0.4, 14.0}, Case{0.79, -15.0}, Case{1.0, -12.0}}) {
    const Stage1Check check = checkStage1(arm, setup, c.theta0, c.velocity);
    ASSERT_TRUE(check.feasible) << describe(check, arm);
    ASSERT_GT(check.stop_time, 0.0);
    const double beta = std::abs(check.delivered) / check.stop_time;
    const double world = armWorldLanding(arm, setup, check, c.theta0, c.velocity, kFinger, 0.0);
    const StopProfile split = StopProfile::finite(beta, check.turn_share, check.along_share);
    const double with_split = simulateRelease(model, c.theta0, check.delivered, kFinger, split).final_angle;
    const double across_only =
        simulateRelease(model, c.theta0, check.delivered, kFinger, StopProfile::finite(beta)).final_angle;
    std::printf("theta0 %.2f theta_dot_0 %.2f: turn %.3f along %.3f; world %.4f, split model %.4f, across only %.4f\n",
                c.theta0, check.delivered, check.turn_share, check.along_share, world, with_split, across_only);
    // What stage 1 makes: the turn a fifth to a third, the pivot point along the tool in the
    // direction of the pivot (Baxter's arm, this start pose).
    EXPECT_GT(check.turn_share, 0.1);
    EXPECT_LT(check.turn_share, 0.5);
    EXPECT_GT(check.along_share, 0.05);
    // Measured 2026-12-24: the split model is off by 0.0004 / 0.0001 / 0.0037 / 0.0031 rad (up,
    // up, down, down), the whole push across the tool by 0.0012 / 0.0062 / 0.0190 / 0.0178; the
    // split without the gripper's turn during the stop (StopProfile::turnedAt) by 0.0004 / 0.0029
    // / 0.0109 / 0.0109. What is left: the joints stop one after another (w1 first), and the
    // Jacobian changes during the stop.
    const double travel = std::abs(world - c.theta0);
    EXPECT_NEAR(with_split, world, 0.015 * travel) << c.theta0;
    worst_split = std::max(worst_split, std::abs(with_split - world));
    // Without the split the model misses further, at a larger angle in both directions: long
    // upward (the radial motion's deceleration holds the tool back), short downward (it pushes the
    // tool on).
    EXPECT_LT(with_split, across_only) << c.theta0;
    EXPECT_GT(std::abs(across_only - world), std::abs(with_split - world)) << c.theta0;
    if (check.along_share > 0.3) {
      EXPECT_GT(std::abs(across_only - world), 3.0 * std::abs(with_split - world)) << c.theta0;
      if (c.velocity < 0) {
        EXPECT_GT(across_only - world, 0.01) << "the downward pivot goes further than across-only says";
      }
    }
  }
  std::printf("the split model's worst error against the arm's stop: %.4f rad\n", worst_split);
}

TEST(ReleaseOnBaxter, TheCruisesCurveSlipsTheToolWhileTheFingersOpen) {
  // The same four pivots with the fingers opening from the grip (16 mm) to d at the executor's
  // 83.3 mm/s, arriving when the stop begins, while the executor's law still drives the cruise. Its
  // velocity is held in the turning pivot frame, so the pivot point accelerates (~7 m/s^2 here):
  // 0.005-0.012 N m on the tool, more than the widest grip holds (0.0024 N m at 18.7 mm). The model
  // with the opening (StopProfile::opening_speed, cruiseFactor from the same split) follows the
  // world; held until the stop it misses the downward pivots at the widest grip by ~0.01 rad.
  // Measured 2026-12-24 at 18.7 mm: the model off by -0.0001 / +0.0006 / +0.0027 / +0.0022 rad
  // (held: -0.0001 / +0.0011 / +0.0098 / +0.0112); at 17.9 mm the squeeze holds and both agree.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  const Stage1Setup setup = executorSetup();
  PivotModel<double> model;
  model.tool = kTool;
  model.friction = kFriction;
  constexpr double kOpening = 0.0833;
  struct Case { double theta0, velocity; };
  for (const Case c : {Case{0.0, 14.0}, Case{0.4, 14.0}, Case{0.79, -15.0}, Case{1.0, -12.0}})
    for (double d : {0.0179, 0.0187}) {
      const Stage1Check check = checkStage1(arm, setup, c.theta0, c.velocity);
      ASSERT_TRUE(check.feasible) << describe(check, arm);
      const double beta = std::abs(check.delivered) / check.stop_time;
      const double world = armWorldLanding(arm, setup, check, c.theta0, c.velocity, d, kOpening);
      const double opening =
          simulateRelease(model, c.theta0, check.delivered, d,
                          StopProfile::finite(beta, check.turn_share, check.along_share, kOpening)).final_angle;
      const double held =
          simulateRelease(model, c.theta0, check.delivered, d, StopProfile::finite(beta, check.turn_share, check.along_share))
              .final_angle;
      std::printf("theta0 %.2f d %.4f: world %.4f, model with the opening %.4f, held until the stop %.4f\n", c.theta0, d,
                  world, opening, held);
      const double travel = std::abs(world - c.theta0);
      EXPECT_NEAR(opening, world, 0.012 * travel) << c.theta0 << " " << d;
      if (d > 0.0185 && c.velocity < 0) {
        EXPECT_LT(opening, held - 0.004) << "the slip before the stop carries a downward pivot further";
        EXPECT_GT(std::abs(held - world), 2.5 * std::abs(opening - world)) << c.theta0;
      }
      if (d < 0.018) {
        EXPECT_NEAR(opening, held, 1e-3) << "the 1.0 mm squeeze holds the cruise";
      }
    }
  // No turn share, no curve: the opening changes nothing.
  EXPECT_DOUBLE_EQ(simulateRelease(model, 0.8, -15.0, 0.0187, StopProfile::finite(1200.0, 0.0, 0.8, kOpening)).final_angle,
                   simulateRelease(model, 0.8, -15.0, 0.0187, StopProfile::finite(1200.0, 0.0, 0.8)).final_angle);
  EXPECT_THROW(simulateRelease(model, 0.0, 10.0, 0.0179, StopProfile::finite(1000.0, 0.2, 0.1, -1.0)), std::invalid_argument);
}

TEST(ReleaseModel, TheStopsPushFollowsItsSplit) {
  // Across the tool the push turns with it (cos), the gripper's turn does not, the pivot point's
  // motion along the tool acts through -sin: against an upward turn, with a downward one.
  const StopProfile across = StopProfile::finite(1000.0);
  EXPECT_DOUBLE_EQ(across.pushFactor(0.3, 0.1), std::cos(0.2));
  EXPECT_DOUBLE_EQ(StopProfile::finite(1000.0, 1.0, 0.0).pushFactor(0.3, 0.1), 1.0);
  const StopProfile split = StopProfile::finite(1000.0, 0.25, 0.8);
  EXPECT_DOUBLE_EQ(split.pushFactor(0.5, 0.5), 1.0);
  EXPECT_NEAR(split.pushFactor(0.3, 0.1), 0.75 * std::cos(0.2) - 0.8 * std::sin(0.2) + 0.25, 1e-15);
  EXPECT_NEAR(split.pushFactor(-0.1, 0.1), 0.75 * std::cos(0.2) + 0.8 * std::sin(0.2) + 0.25, 1e-15);
  // So the same stop carries a downward pivot further and an upward one less far.
  const double up_across = simulateRelease(model(), 0.0, 15.0, 0.0179, across).final_angle;
  const double up_split = simulateRelease(model(), 0.0, 15.0, 0.0179, StopProfile::finite(1000.0, 0.0, 0.8)).final_angle;
  const double down_across = simulateRelease(model(), 0.8, -15.0, 0.0179, across).final_angle;
  const double down_split = simulateRelease(model(), 0.8, -15.0, 0.0179, StopProfile::finite(1000.0, 0.0, 0.8)).final_angle;
  EXPECT_LT(up_split, up_across - 0.005);
  EXPECT_LT(down_split, down_across - 0.005);
  // The shares are validated like the rest of the stop.
  EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(1000.0, NAN, 0.0)), std::invalid_argument);
  EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(1000.0, 0.0, 50.0)), std::invalid_argument);
}

TEST(ReleaseModel, TheGripperTurnsThroughItsShareDuringTheStop) {
  // The turn decelerates with the rest: over the whole stop the gripper turns turn_share
  // theta_dot_0 T / 2, and not at all with no turn share or an instantaneous stop.
  const StopProfile s = StopProfile::finite(1000.0, 0.25, 0.5);
  const double t_stop = s.duration(-15.0);
  EXPECT_NEAR(s.turnedAt(t_stop, -15.0), 0.25 * -15.0 * t_stop / 2.0, 1e-15);
  EXPECT_NEAR(s.turnedAt(10.0, -15.0), s.turnedAt(t_stop, -15.0), 1e-15);  // it has stopped
  EXPECT_NEAR(s.turnedAt(t_stop / 2, -15.0), 0.25 * -15.0 * (t_stop / 2 - t_stop / 8), 1e-15);
  EXPECT_EQ(StopProfile::finite(1000.0).turnedAt(0.01, 15.0), 0.0);
  EXPECT_EQ(StopProfile::instantaneous().turnedAt(0.01, 15.0), 0.0);
  // The tool meets the pivot's deceleration at theta - theta0 + turned.
  EXPECT_NEAR(s.pushFactor(0.2, 0.1, 0.05), 0.75 * std::cos(0.15) - 0.5 * std::sin(0.15) + 0.25, 1e-15);
}

// ---- Stage 1's ramp in the closed grip ------------------------------------------------------------
namespace {

// The whole attempt on Baxter's kinematics from rest: the executor's cosine ramp (stage1RampTime,
// the grip-torque bound among its limits) and cruise by the eq7 law with the tool in the closed
// grip (16 mm), the fingers opening to d at `opening_speed` to arrive as the stop begins, then
// every joint braking at its own limit. *ramp_acceleration: theta_dot_0 over the ramp time, as the
// executor reports it.
double armWorldFromRest(const ArmKinematics& arm, const Stage1Setup& setup, const FrictionParameters<double>& friction,
                        double theta0, double theta_dot0, double d, double opening_speed, double* ramp_acceleration) {
  SimTool tool(kTool, friction, setup.coupling, theta0);
  PivotMotionTracker tracker;
  Stage1Profile profile;
  profile.ramp_time = stage1RampTime(arm, setup, theta0, theta_dot0);
  profile.cruise_time = setup.stage1.cruise_time;
  *ramp_acceleration = std::abs(theta_dot0) / profile.ramp_time;
  Eigen::VectorXd q = setup.start_pose, qd = Eigen::VectorXd::Zero(arm.dof());
  const double dt = 1e-4, grip = 0.016;
  auto twist = [&]() -> Eigen::Matrix<double, 6, 1> { return arm.jacobianAt(q, setup.tip_T_pivot) * qd; };
  tracker.update(arm.forward(q) * setup.tip_T_pivot, twist(), dt);
  const double stop_at = profile.stopTime(), open_from = stop_at - (d - grip) / opening_speed;
  for (double t = 0.0; t + 1e-12 < stop_at; t += dt) {
    double scale = 1.0;
    qd = stage1JointVelocities(arm, q, setup, theta0, theta_dot0, profile.scaleAt(t + dt), &scale);
    q += qd * dt;
    const double finger = t + dt > open_from ? std::min(d, grip + opening_speed * (t + dt - open_from)) : grip;
    tool.step(dt, finger, tracker.update(arm.forward(q) * setup.tip_T_pivot, twist(), dt));
  }
  return brakeToRest(arm, setup, q, qd, d, &tool, &tracker);
}

}  // namespace

TEST(ReleaseOnBaxter, TheRampSlipsAToolTheClosedGripHoldsLessThanItsTorque) {
  // The ramp's inertial torque peaks at (pi/2) J theta_dot_0 / T_r: envelope/max_grip_torque's
  // 0.028 N m for the paper tool, which the closed grip (2.9 mm squeeze) holds at the paper's xi
  // (0.035 N m) but not at xi = 6 (0.017 N m): the tool slips back before the release, and the
  // landing comes out short (upward) or long (downward: the velocity's growing curve pushes it on).
  // The model with the ramp (StopProfile::withRamp) follows the world from rest; without it the
  // model misses by the slip.
  const ArmKinematics arm = ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  const Stage1Setup setup = executorSetup();
  constexpr double kOpening = 0.0833, kGrip = 0.016;
  struct Case { double theta0, velocity, d; };
  for (const double xi : {11.976, 6.0}) {
    const auto friction = FrictionParameters<double>::make(0.00568, xi);
    PivotModel<double> m;
    m.tool = kTool;
    m.friction = friction;
    for (const Case c : {Case{0.0, 14.0, 0.0179}, Case{0.4, 10.0, 0.0183}, Case{0.79, -15.0, 0.0179}}) {
      const Stage1Check check = checkStage1(arm, setup, c.theta0, c.velocity);
      ASSERT_TRUE(check.feasible) << describe(check, arm);
      const double beta = std::abs(check.delivered) / check.stop_time;
      double ramp = 0.0;
      const double world = armWorldFromRest(arm, setup, friction, c.theta0, c.velocity, c.d, kOpening, &ramp);
      const StopProfile release = StopProfile::finite(beta, check.turn_share, check.along_share, kOpening);
      const double with_ramp = simulateRelease(m, c.theta0, check.delivered, c.d, release.withRamp(ramp, kGrip)).final_angle;
      const double held = simulateRelease(m, c.theta0, check.delivered, c.d, release).final_angle;
      const double peak = 0.5 * M_PI * kTool.pivotInertia() * ramp;
      std::printf("xi %.3f theta0 %.2f v %.1f d %.4f: ramp %.0f rad/s^2 (peak %.4f N m, grip holds %.4f); world %.4f, "
                  "model with the ramp %.4f, held %.4f\n",
                  xi, c.theta0, c.velocity, c.d, ramp, peak, m.holdingTorque(kGrip), world, with_ramp, held);
      EXPECT_NEAR(peak, 0.028, 0.0015) << "the ramp runs at the grip-torque bound";
      const double travel = std::abs(world - c.theta0);
      // Measured 2026-12-24: at xi 6 the model with the ramp is off by -0.0010 / +0.0000 / +0.0090 rad
      // (held: +0.0976 / +0.0609 / -0.0744); at the paper's xi by the stop's own -0.0004 / +0.0001
      // / +0.0037 (the joints' braking curve, docs/model.md).
      EXPECT_NEAR(with_ramp, world, 0.025 * travel) << xi << " " << c.theta0;
      if (xi > 10.0) {
        EXPECT_DOUBLE_EQ(with_ramp, held) << "the grip holds: the ramp changes nothing";
      } else {
        EXPECT_GT(std::abs(held - world), 0.04) << "the slip is large at xi 6";
        EXPECT_GT(std::abs(held - world), 4.0 * std::abs(with_ramp - world)) << c.theta0;
      }
    }
  }
}

TEST(ReleaseModel, TheRampsSlipHasDerivativesAndRefusesBadValues) {
  using Jet = ceres::Jet<double, 2>;
  const StopProfile release = StopProfile::finite(1200.0, 0.25, 0.3, 0.0833).withRamp(70.0, 0.016);
  PivotModel<Jet> jm;
  jm.tool = kTool;
  jm.friction = FrictionParameters<Jet>::make(Jet(0.00568, 0), Jet(6.0, 1));
  const Jet landing = simulateRelease(jm, Jet(0.1), Jet(14.0), 0.0179, release).final_angle;
  auto at = [&](double mu, double xi) {
    PivotModel<double> m = model();
    m.friction = FrictionParameters<double>::make(mu, xi);
    return simulateRelease(m, 0.1, 14.0, 0.0179, release).final_angle;
  };
  EXPECT_NEAR(landing.a, at(0.00568, 6.0), 1e-12);
  const double h_mu = 1e-7, h_xi = 1e-5;
  EXPECT_NEAR(landing.v[0], (at(0.00568 + h_mu, 6.0) - at(0.00568 - h_mu, 6.0)) / (2 * h_mu), 2e-3 * std::abs(landing.v[0]));
  EXPECT_NEAR(landing.v[1], (at(0.00568, 6.0 + h_xi) - at(0.00568, 6.0 - h_xi)) / (2 * h_xi), 2e-3 * std::abs(landing.v[1]));
  // The slip costs distance, and more the less the grip holds.
  EXPECT_LT(at(0.00568, 6.0), simulateRelease(model(), 0.1, 14.0, 0.0179, release.withRamp(0.0, 0.0)).final_angle + 0.0);
  // The paper's model has no stage 1 to slip in.
  EXPECT_DOUBLE_EQ(simulateRelease(model(), 0.1, 14.0, 0.0179, StopProfile::instantaneous().withRamp(70.0, 0.016)).final_angle,
                   simulate(model(), 0.1, 14.0, 0.0179).final_angle);
  for (const auto& [a, g] : {std::pair{-1.0, 0.016}, std::pair{70.0, -0.016}, std::pair{double(NAN), 0.016},
                             std::pair{70.0, double(INFINITY)}})
    EXPECT_THROW(simulateRelease(model(), 0.0, 10.0, 0.0179, StopProfile::finite(1000.0).withRamp(a, g)), std::invalid_argument)
        << a << " " << g;
}
