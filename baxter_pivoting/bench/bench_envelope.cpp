// Bench: the velocity envelope (issue 13). Prints Markdown for bench/RESULTS.md:
//  1. the joint acceleration budget at the start pose from the URDF's efforts and inertials
//     (gripper and tool included): the numbers config/robot.yaml and config/sim.yaml use;
//  2. the envelope table theta_dot_0_max(theta, direction) at the configured start pose for the
//     paper's tool and for the longer, heavier tool, with the binding joint limit;
//  3. a search over the rotation fraction and over start poses (pivot axis kept vertical) that
//     makes the most of the joints parallel to the pivot axis (s0, e1, w1 in suitable poses).
//
// Usage: bench_envelope [urdf] [--no-search]. Without a path it reads the package's urdf/.
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/joint_acceleration_limits.h"
#include "baxter_pivoting/kinematics/envelope_computation.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

namespace {

struct Tool {
  const char* name;
  double mass, radius, inertia;
};
// config/tool.yaml (the paper's Table I) and issue 13's longer, heavier tool.
const Tool kTools[] = {{"paper tool (m 0.024 kg, r 0.084 m)", 0.024, 0.084, 0.000057248},
                       {"long tool (m 0.05 kg, r 0.12 m)", 0.05, 0.12, 0.00015}};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The executor's grip budget: its pivot-point limits (8 m/s^2, 30 rad/s^2) were chosen so that
// (J / r) a + J alpha stays below the grip torque; for the paper tool that is 0.028 N m.
constexpr double kGripTorque = 0.028;

// Law kEq7: the same limits, the ramp set by the grip torque and the joints instead of a fixed
// pivot-point acceleration (the split between translation and rotation is free).
Stage1Settings eq7Stage1(const std::vector<double>& joint_accelerations) {
  Stage1Settings s = testing::executorStage1Setup(0.0, joint_accelerations).stage1;
  s.law = Stage1Law::kEq7;
  s.max_linear_acceleration = std::numeric_limits<double>::infinity();
  s.max_angular_acceleration = std::numeric_limits<double>::infinity();
  s.max_grip_torque = kGripTorque;
  s.max_stop_time = 0.05;  // config/robot.yaml envelope/max_stop_time
  return s;
}

std::string bindingText(const ArmKinematics& arm, const EnvelopePoint& p) {
  if (p.binding.limit == Stage1Limit::kNone) return "(search cap)";
  std::string s = toString(p.binding.limit);
  if (p.binding.joint >= 0) s += " " + arm.jointNames()[static_cast<std::size_t>(p.binding.joint)];
  return s;
}

/// The executor's stage 1 for `tool` with the nodes' coupling (config/tool.yaml release/coupling).
Stage1Setup toolSetup(const Tool& tool, const std::vector<double>& joint_accelerations) {
  Stage1Setup setup = testing::executorStage1Setup(tool.radius, joint_accelerations);
  setup.tool_mass = tool.mass;
  setup.tool_inertia = tool.inertia;
  setup.coupling = InertialCoupling::kRigidBody;
  return setup;
}

/// The smallest theta_dot_0_max over `angles` and both directions.
double worstCase(const ArmKinematics& arm, const Stage1Setup& setup, const std::vector<double>& angles) {
  double worst = 1e9;
  for (double th : angles)
    for (int dir : {1, -1}) worst = std::min(worst, maxInitialVelocity(arm, setup, th, dir, 40.0, 0.02).max_velocity);
  return worst;
}

/// Pulls q back so that the pivot axis is parallel to base z again (Gauss-Newton on the angular rows).
Eigen::VectorXd keepAxisVertical(const ArmKinematics& arm, Eigen::VectorXd q, const Eigen::Isometry3d& tip_T_pivot, double sign) {
  for (int it = 0; it < 20; ++it) {
    const Eigen::Vector3d z = pivotAxis(arm, q, tip_T_pivot);
    const Eigen::Vector3d err = z.cross(Eigen::Vector3d(0, 0, sign));
    if (err.norm() < 1e-10) break;
    const Eigen::MatrixXd jw = arm.jacobian(q).bottomRows<3>();
    const Eigen::MatrixXd jjt = jw * jw.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    q += jw.transpose() * jjt.ldlt().solve(err);
    q = arm.clampToLimits(q);
  }
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf_path = std::string(__FILE__).substr(0, std::string(__FILE__).rfind("/bench/")) + "/urdf/baxter_arms.urdf";
  bool search = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-search") search = false; else urdf_path = a;
  }
  const std::string urdf = readFile(urdf_path);
  const ArmKinematics arm = ArmKinematics::fromUrdf(urdf, "base", "left_gripper");
  const Eigen::Isometry3d tip_T_pivot = testing::baxterTipToPivot();
  const Eigen::VectorXd q0 = testing::executorStartPose();
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const auto started = std::chrono::steady_clock::now();

  std::printf("## Velocity envelope (bench_envelope)\n\n");
  std::printf("URDF %s, chain base -> left_gripper, start pose config/executor.yaml (left).\n\n", urdf_path.c_str());

  // ---- 1. Joint acceleration budget --------------------------------------------------------------
  std::vector<double> accel_limits;
  for (const Tool& tool : kTools) {
    const RigidBodyInertia payload = toolPayload(tip_T_pivot, 0.0, tool.mass, tool.radius, tool.inertia);
    const std::vector<JointAccelerationBudget> b = jointAccelerationLimits(arm, q0, gravity, payload);
    std::printf("### Joint acceleration budget at the start pose, %s, theta 0\n\n", tool.name);
    std::printf("| joint | effort N m | inertia beyond kg m^2 | gravity torque N m | a_max rad/s^2 |\n|---|---|---|---|---|\n");
    for (const auto& j : b)
      std::printf("| %s | %.0f | %.4f | %.2f | %.1f |\n", j.joint.c_str(), j.effort, j.inertia, j.gravity_torque, j.acceleration);
    std::printf("\n");
    if (accel_limits.empty())
      for (const auto& j : b) accel_limits.push_back(j.acceleration);
  }
  // The configured limits: the paper tool's budget, rounded down to 5 rad/s^2 (robot.yaml).
  std::vector<double> configured;
  for (double a : accel_limits) configured.push_back(std::max(5.0, 5.0 * std::floor(a / 5.0)));
  // w2 turns only the gripper about its own axis: its computed budget reflects the gripper's tiny
  // inertia, not the motor's rotor (absent from the URDF); robot.yaml caps it at w0's, the same motor.
  if (configured.size() == 7) configured[6] = std::min(configured[6], configured[4]);
  std::printf("Configured (config/robot.yaml joint_acceleration_limits, rounded down to 5, w2 capped at w0): [");
  for (std::size_t i = 0; i < configured.size(); ++i) std::printf("%s%.0f", i ? ", " : "", configured[i]);
  std::printf("] rad/s^2\n\n");

  // ---- 2. The envelope table ---------------------------------------------------------------------
  std::vector<double> table_angles;
  for (int i = 0; i <= 35; ++i) table_angles.push_back(0.05 * i);
  std::vector<double> fractions;
  for (int i = 0; i <= 20; ++i) fractions.push_back(0.025 * i);
  struct Variant {
    const char* name;
    Stage1Law law;
    bool per_angle_fraction;
  };
  const Variant variants[] = {{"executor today: fixed twist, rotation fraction 0.15", Stage1Law::kFixedTwist, false},
                              {"fixed twist, best rotation fraction per angle", Stage1Law::kFixedTwist, true},
                              {"law kEq7 (Eq. 7 and the plane only, limit-weighted)", Stage1Law::kEq7, false}};
  for (const Tool& tool : kTools) {
    Stage1Setup setup = toolSetup(tool, configured);
    std::printf("### Envelope, %s, configured start pose: the stage-1 variants (min over 0..1.2 rad / 0..1.75 rad)\n\n", tool.name);
    std::printf("| stage 1 | +theta min 0..1.2 | -theta min 0..1.2 | +theta min 0..1.75 | -theta min 0..1.75 |\n|---|---|---|---|---|\n");
    std::vector<EnvelopePoint> best_points;
    for (const Variant& var : variants) {
      Stage1Setup vs = setup;
      if (var.law == Stage1Law::kEq7) vs.stage1 = eq7Stage1(configured);
      std::vector<EnvelopePoint> points;
      computeVelocityEnvelope(arm, vs, table_angles, 40.0, &points, var.per_angle_fraction ? fractions : std::vector<double>{});
      double m[4] = {1e9, 1e9, 1e9, 1e9};
      for (std::size_t i = 0; i < table_angles.size(); ++i)
        for (int d = 0; d < 2; ++d) {
          const double v = points[2 * i + d].max_velocity;
          m[2 + d] = std::min(m[2 + d], v);
          if (table_angles[i] <= 1.2 + 1e-9) m[d] = std::min(m[d], v);
        }
      std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", var.name, m[0], m[1], m[2], m[3]);
      best_points = points;  // the last variant is the recommended one
    }
    std::printf("\n#### %s, %s\n\n", tool.name, variants[2].name);
    std::printf("| theta rad | +theta max rad/s | binds | ramp s | stop s | -theta max rad/s | binds | ramp s | stop s |\n|---|---|---|---|---|---|---|---|---|\n");
    // The rotation fraction column only means something for the fixed-twist law.
    for (std::size_t i = 0; i < table_angles.size(); i += 2) {
      const EnvelopePoint& up = best_points[2 * i];
      const EnvelopePoint& down = best_points[2 * i + 1];
      std::printf("| %.2f | %.2f | %s | %.3f | %.3f | %.2f | %s | %.3f | %.3f |\n", table_angles[i], up.max_velocity,
                  bindingText(arm, up).c_str(), up.at_limit.ramp_time, up.at_limit.stop_time, down.max_velocity,
                  bindingText(arm, down).c_str(), down.at_limit.ramp_time, down.at_limit.stop_time);
    }
    std::printf("\n");
  }

  // ---- 3. Searches ------------------------------------------------------------------------------
  if (search) {
    std::vector<double> angles;
    for (int i = 0; i <= 6; ++i) angles.push_back(0.2 * i);  // the session's targets, 0..1.2 rad
    const Tool& tool = kTools[0];
    Stage1Setup setup = toolSetup(tool, configured);
    std::printf("### Rotation fraction at the configured pose (%s, worst over theta 0..1.2, both directions)\n\n", tool.name);
    std::printf("| rotation fraction | worst theta_dot_0_max rad/s |\n|---|---|\n");
    double best_v = -1.0;
    for (int i = 0; i <= 10; ++i) {
      setup.stage1.rotation_fraction = 0.05 * i;
      const double v = worstCase(arm, setup, angles);
      std::printf("| %.2f | %.2f |\n", setup.stage1.rotation_fraction, v);
      best_v = std::max(best_v, v);
    }
    std::printf("\n");

    // Hill climbing over start poses for law kEq7: random joint perturbations, the pivot axis
    // pulled back to vertical.
    setup.stage1 = eq7Stage1(configured);
    setup.tool_mass = tool.mass;
    setup.tool_inertia = tool.inertia;
    std::mt19937_64 rng(13);
    std::normal_distribution<double> step(0.0, 1.0);
    const double axis_sign = pivotAxis(arm, q0, tip_T_pivot).z() >= 0.0 ? 1.0 : -1.0;
    Eigen::VectorXd best_q = keepAxisVertical(arm, q0, tip_T_pivot, axis_sign);
    setup.start_pose = best_q;
    best_v = worstCase(arm, setup, angles);
    const double start_v = best_v;
    double sigma = 0.15;
    for (int it = 0; it < 250; ++it) {
      Eigen::VectorXd q = best_q;
      for (int j = 0; j < q.size(); ++j) q[j] += sigma * step(rng);
      q = keepAxisVertical(arm, arm.clampToLimits(q), tip_T_pivot, axis_sign);
      if (std::abs(pivotAxis(arm, q, tip_T_pivot).z()) < 0.9999) continue;
      // Stay in the configured pose's workspace: in front of the body, above the base (no
      // collision model here), at least 0.6 m forward and 0.05 m up.
      const Eigen::Vector3d at = (arm.forward(q) * tip_T_pivot).translation();
      if (at.x() < 0.6 || at.z() < 0.05) continue;
      Stage1Setup trial = setup;
      trial.start_pose = q;
      const double v = worstCase(arm, trial, angles);
      if (v > best_v) {
        best_v = v;
        best_q = q;
      }
      if (it % 50 == 49) sigma *= 0.6;
    }
    setup.start_pose = best_q;
    const Eigen::Vector3d p = (arm.forward(best_q) * tip_T_pivot).translation();
    std::printf("### Start-pose search, law kEq7 (%s; pivot axis vertical, pivot point >= 0.6 m forward and >= 0.05 m up; worst over theta 0..1.2 rad, both directions)\n\n", tool.name);
    std::printf("From the configured pose: %.2f rad/s; best found: %.2f rad/s at\n\n", start_v, best_v);
    std::printf("    start_pose left: [");
    for (int j = 0; j < best_q.size(); ++j) std::printf("%s%.4f", j ? ", " : "", best_q[j]);
    std::printf("]\n    pivot point (%.3f, %.3f, %.3f) m in base\n\n", p.x(), p.y(), p.z());
    std::vector<EnvelopePoint> points;
    computeVelocityEnvelope(arm, setup, angles, 40.0, &points);
    std::printf("| theta rad | +theta max rad/s | binds | -theta max rad/s | binds |\n|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < angles.size(); ++i)
      std::printf("| %.2f | %.2f | %s | %.2f | %s |\n", angles[i], points[2 * i].max_velocity, bindingText(arm, points[2 * i]).c_str(),
                  points[2 * i + 1].max_velocity, bindingText(arm, points[2 * i + 1]).c_str());
    for (const Tool& t : kTools) {
      Stage1Setup other = setup;
      other.tool_radius = t.radius;
      other.tool_mass = t.mass;
      other.tool_inertia = t.inertia;
      std::printf("\nWorst case at that pose, %s: %.2f rad/s", t.name, worstCase(arm, other, angles));
    }
    std::printf("\n\n");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("(bench_envelope ran %.1f s)\n", secs);
  return 0;
}
