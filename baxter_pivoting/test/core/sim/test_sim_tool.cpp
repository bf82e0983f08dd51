// The simulated tool's physics: held while gripped, the angular velocity an arm stop hands over
// (Eq. 7 for an abrupt stop, less for a gentle one), gravity, and re-gripping.
#include <gtest/gtest.h>

#include <cmath>

#include <random>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_tool.h"

using namespace baxter_pivoting;

namespace {

const double kDt = 1e-3;
const ToolParameters kTool;  // the paper's tool
const auto kFriction = FrictionParameters<double>::make(0.00568, 11.976);

PivotMotion horizontal(double ax, double ay, double alpha = 0.0) {
  PivotMotion m;
  m.linear_acceleration = Eigen::Vector3d(ax, ay, 0.0);
  m.angular_acceleration = Eigen::Vector3d(0.0, 0.0, alpha);
  m.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // pivot axis vertical: no in-plane gravity
  return m;
}

// The pivot moves at v along y (theta = 0: perpendicular to the tool) and the gripper turns at
// omega_g about the pivot axis; both stop uniformly within stop_time, then the tool runs free.
double stopAndRun(SimTool& tool, double v, double omega_g, double stop_time, double d) {
  const int stop_steps = std::max(1, static_cast<int>(std::lround(stop_time / kDt)));
  for (int k = 0; k < stop_steps; ++k)
    tool.step(kDt, d, horizontal(0.0, -v / (stop_steps * kDt), -omega_g / (stop_steps * kDt)));
  for (int k = 0; k < 5000 && !tool.atRest(); ++k) tool.step(kDt, d, horizontal(0.0, 0.0));
  EXPECT_TRUE(tool.atRest());
  return tool.theta();
}

double corePrediction(double omega0, double d) {
  PivotModel<double> model;
  model.tool = kTool;
  model.friction = kFriction;
  return simulate(model, 0.0, omega0, d).final_angle;
}

}  // namespace

TEST(SimTool, GrippedToolStaysPutWhileTheArmAccelerates) {
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
  // Closed fingers (16 mm, 2.9 mm squeeze): 0.035 N m holds up to about 12 m/s^2.
  for (int k = 0; k < 500; ++k) tool.step(kDt, 0.016, horizontal(3.0, 5.0, 10.0));
  EXPECT_DOUBLE_EQ(tool.theta(), 0.0);
  EXPECT_TRUE(tool.atRest());
}

TEST(SimTool, AbruptStopEndsWhereTheCorePredictsForEq7) {
  const double v = 0.25, d = 0.0183;
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
  const double theta = stopAndRun(tool, v, 0.0, kDt, d);
  const double expected = corePrediction(v / kTool.radius, d);
  EXPECT_GT(expected, 0.05);
  EXPECT_NEAR(theta, expected, 0.03 * expected);
}

TEST(SimTool, AbruptStopCountsTheGrippersRotation) {
  const double v = 0.2, omega_g = 0.8, d = 0.0183;
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
  const double theta = stopAndRun(tool, v, omega_g, kDt, d);
  const double expected = corePrediction(angularVelocityFromGripper(0.0, v, omega_g, 0.0, kTool.radius), d);
  EXPECT_NEAR(theta, expected, 0.03 * expected);
  EXPECT_GT(theta, corePrediction(v / kTool.radius, d) * 1.1) << "the gripper's rotation adds";
}

TEST(SimTool, RigidBodyCouplingHandsOverAngularMomentum) {
  const double v = 0.25, d = 0.0183;
  SimTool tool(kTool, kFriction, InertialCoupling::kRigidBody, 0.0);
  const double theta = stopAndRun(tool, v, 0.0, kDt, d);
  const double omega0 = kTool.mass * kTool.radius * v / kTool.pivotInertia();
  const double expected = corePrediction(omega0, d);
  EXPECT_NEAR(theta, expected, 0.03 * expected);
  EXPECT_LT(theta, corePrediction(v / kTool.radius, d));
}

TEST(SimTool, GentleStopTransfersLess) {
  const double v = 0.25, d = 0.0183;
  double previous = 1e9;
  for (double stop_time : {0.001, 0.02, 0.08, 0.3}) {
    SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
    const double theta = stopAndRun(tool, v, 0.0, stop_time, d);
    EXPECT_LT(theta, previous) << "stop time " << stop_time;
    previous = theta;
  }
  EXPECT_LT(previous, 0.5 * corePrediction(v / kTool.radius, d));
}

TEST(SimTool, OpenFingersLetGravitySwingTheTool) {
  // Tool hanging along gravity (g along +x of the pivot frame): theta = 0 is stable.
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.5);
  PivotMotion hang;
  hang.gravity = Eigen::Vector3d(9.81, 0.0, 0.0);
  tool.step(kDt, 0.016, hang);
  EXPECT_DOUBLE_EQ(tool.theta(), 0.5) << "closed fingers hold it";
  for (int k = 0; k < 100; ++k) tool.step(kDt, 0.019, hang);  // d > d0: no contact
  EXPECT_LT(tool.theta(), 0.5);
  EXPECT_LT(tool.omega(), 0.0);
}

TEST(SimTool, WeakGripSlidesBackUntilStaticFrictionHolds) {
  // Holding torque gamma (d0 - d) = 11.976 * 0.0002 = 2.4e-3 N m; gravity m r g sin(theta).
  const double d = 0.0187;
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.6);
  PivotMotion hang;
  hang.gravity = Eigen::Vector3d(9.81, 0.0, 0.0);
  for (int k = 0; k < 5000 && !(k > 10 && tool.atRest()); ++k) tool.step(kDt, d, hang);
  EXPECT_TRUE(tool.atRest());
  EXPECT_LT(tool.theta(), 0.6);
  const double holding = kFriction.gamma * (kTool.d0 - d);
  EXPECT_LE(kTool.mass * kTool.radius * 9.81 * std::sin(tool.theta()), holding * 1.001);
}

TEST(SimTool, ClosingTheFingersStopsASlidingTool) {
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
  tool.step(kDt, 0.0188, horizontal(0.0, -0.3 / kDt));  // abrupt stop, loose grip
  ASSERT_GT(tool.omega(), 1.0);
  int steps = 0;
  while (!tool.atRest() && steps < 1000) {
    tool.step(kDt, 0.016, horizontal(0.0, 0.0));
    ++steps;
  }
  EXPECT_TRUE(tool.atRest());
  EXPECT_LT(steps, 30) << "a firm grip stops it within a few ms";
}

namespace {
double standardDeviation(const std::vector<double>& x) {
  double mean = 0.0, var = 0.0;
  for (double v : x) mean += v / x.size();
  for (double v : x) var += (v - mean) * (v - mean) / (x.size() - 1);
  return std::sqrt(var);
}
}  // namespace

TEST(SimTool, FingerNoiseSpreadsTheOutcomeAsTheCorePredicts) {
  // Each attempt: the gripper goes to d* (its error drawn once per go), the arm stops abruptly.
  const double d_star = 0.0176, sigma = 0.0003, v = 0.25;
  SimGripperConfig g;
  g.finger_sigma = sigma;
  g.start_calibrated = true;
  g.latency = 0.0;
  g.max_speed = 1e6;
  g.seed = 11;
  SimGripper gripper(g);
  const double percent = (d_star - g.closed_distance) / g.metres_per_percent;
  std::vector<double> simulated, predicted;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, sigma);
  double t = 0.0;
  gripper.step(t, true);
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(gripper.handle(g.hardware_id, "go", "{\"position\": " + std::to_string(k % 2 ? percent : 0.0) + "}", t).status,
              GripperCommandStatus::kAccepted);
    ASSERT_EQ(gripper.handle(g.hardware_id, "go", "{\"position\": " + std::to_string(percent) + "}", t).status,
              GripperCommandStatus::kAccepted);
    t += kDt;
    gripper.step(t, true);
    ASSERT_NEAR(gripper.nominalDistance(), d_star, 1e-9) << "the reported position is the commanded one";
    SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
    simulated.push_back(stopAndRun(tool, v, 0.0, kDt, gripper.fingerDistance()));
    predicted.push_back(corePrediction(v / kTool.radius, d_star + noise(rng)));  // independent draws
  }
  const double ratio = standardDeviation(simulated) / standardDeviation(predicted);
  EXPECT_GT(standardDeviation(simulated), 0.003) << "the finger error matters (without it: 0)";
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
}

TEST(SimTool, PivotMotionTrackerDifferentiatesTheTwist) {
  PivotMotionTracker tracker;
  Eigen::Isometry3d base_T_pivot = Eigen::Isometry3d::Identity();
  base_T_pivot.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  const PivotMotion first = tracker.update(base_T_pivot, twist, 0.01);
  EXPECT_EQ(first.linear_acceleration.norm(), 0.0);
  EXPECT_NEAR((first.gravity - Eigen::Vector3d(0, 0, -9.81)).norm(), 0.0, 1e-12);
  twist << 0.1, 0.0, 0.0, 0.0, 0.0, 0.05;
  const PivotMotion m = tracker.update(base_T_pivot, twist, 0.01);
  // Base x is the pivot frame's -y after the 90 degree turn.
  EXPECT_NEAR((m.linear_acceleration - Eigen::Vector3d(0.0, -10.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(m.angular_acceleration.z(), 5.0, 1e-9);
}

TEST(SimTool, BadParametersThrow) {
  ToolParameters bad = kTool;
  bad.mass = -1.0;
  EXPECT_THROW(SimTool(bad, kFriction, InertialCoupling::kEq7, 0.0), std::invalid_argument);
  SimTool tool(kTool, kFriction, InertialCoupling::kEq7, 0.0);
  EXPECT_THROW(tool.setAngle(NAN), std::invalid_argument);
}
