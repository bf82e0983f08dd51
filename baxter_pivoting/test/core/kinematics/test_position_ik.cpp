// solvePositionIk: the seed order and result codes of Baxter's IK service, the poses of Rethink's
// ik_service_client.py, and bad input answered as invalid instead of thrown.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "baxter_pivoting/kinematics/position_ik.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using baxter_pivoting::ArmKinematics;
using baxter_pivoting::IkSeed;
using baxter_pivoting::PositionIkAnswer;
using baxter_pivoting::solvePositionIk;

namespace {

const ArmKinematics& arm(const std::string& side) {
  static const ArmKinematics left =
      ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "left_gripper");
  static const ArmKinematics right =
      ArmKinematics::fromUrdf(baxter_pivoting::testing::baxterUrdf(), "base", "right_gripper");
  return side == "left" ? left : right;
}

Eigen::VectorXd vec7(double a, double b, double c, double d, double e, double f, double g) {
  Eigen::VectorXd q(7);
  q << a, b, c, d, e, f, g;
  return q;
}

/// config/sim.yaml arm/start_positions.
Eigen::VectorXd simStart(const std::string& side) {
  return side == "left" ? vec7(0.8955, 0.6469, -0.9990, 2.1906, 0.8369, -0.7067, -0.0022)
                        : vec7(-0.8955, 0.6469, 0.9990, 2.1906, -0.8369, -0.7067, 0.0022);
}

Eigen::Isometry3d pose(double x, double y, double z, double qx, double qy, double qz, double qw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  return t;
}

/// The answer is valid, within the joint limits, and its FK is the target (the service's tolerance).
void expectSolves(const ArmKinematics& a, const PositionIkAnswer& ans, const Eigen::Isometry3d& target) {
  ASSERT_TRUE(ans.valid);
  ASSERT_EQ(ans.q.size(), 7);
  const baxter_pivoting::PoseError e = baxter_pivoting::poseError(a.forward(ans.q), target);
  EXPECT_LT(e.position, 1e-4);
  EXPECT_LT(e.orientation, 1e-3);
  for (int i = 0; i < 7; ++i) {
    EXPECT_GE(ans.q[i], a.limits()[static_cast<std::size_t>(i)].lower) << i;
    EXPECT_LE(ans.q[i], a.limits()[static_cast<std::size_t>(i)].upper) << i;
  }
}

// A pose well inside the workspace and its joints.
const Eigen::VectorXd kKnown = vec7(0.3, -0.2, -0.4, 1.3, 0.5, 0.8, -0.3);

}  // namespace

TEST(PositionIk, PoseFromForwardKinematicsIsSolved) {
  const ArmKinematics& a = arm("left");
  const Eigen::Isometry3d target = a.forward(kKnown);
  const PositionIkAnswer ans = solvePositionIk(a, target, IkSeed::kAuto, nullptr, simStart("left"));
  expectSolves(a, ans, target);
}

TEST(PositionIk, AutoTriesUserThenCurrentThenNullspace) {
  const ArmKinematics& a = arm("left");
  const Eigen::Isometry3d target = a.forward(kKnown);
  const Eigen::VectorXd near = kKnown + Eigen::VectorXd::Constant(7, 0.05);
  const Eigen::VectorXd far = vec7(-1.5, 1.0, 3.0, 0.0, -3.0, -1.5, 3.0);  // converges to nothing here
  ASSERT_FALSE(baxter_pivoting::solvePoseIk(a, far, target, baxter_pivoting::IkSettings()).converged);

  PositionIkAnswer ans = solvePositionIk(a, target, IkSeed::kAuto, &near, far);
  EXPECT_EQ(ans.result_type, IkSeed::kUser);
  expectSolves(a, ans, target);
  // The user seed first: the answer is the configuration near it, not the one near `current`.
  EXPECT_LT((ans.q - kKnown).cwiseAbs().maxCoeff(), 0.05);

  ans = solvePositionIk(a, target, IkSeed::kAuto, &far, near);  // the user seed fails: current
  EXPECT_EQ(ans.result_type, IkSeed::kCurrent);
  expectSolves(a, ans, target);

  ans = solvePositionIk(a, target, IkSeed::kAuto, nullptr, near);  // no user seed: current
  EXPECT_EQ(ans.result_type, IkSeed::kCurrent);

  ans = solvePositionIk(a, target, IkSeed::kAuto, &far, far);  // both fail: nullspace setpoints
  EXPECT_EQ(ans.result_type, IkSeed::kNsMap);
  expectSolves(a, ans, target);
}

TEST(PositionIk, SingleModesTryOnlyTheirSeed) {
  const ArmKinematics& a = arm("left");
  const Eigen::Isometry3d target = a.forward(kKnown);
  const Eigen::VectorXd near = kKnown + Eigen::VectorXd::Constant(7, 0.05);
  const Eigen::VectorXd far = vec7(-1.5, 1.0, 3.0, 0.0, -3.0, -1.5, 3.0);

  PositionIkAnswer ans = solvePositionIk(a, target, IkSeed::kUser, &near, near);
  EXPECT_EQ(ans.result_type, IkSeed::kUser);
  expectSolves(a, ans, target);
  ans = solvePositionIk(a, target, IkSeed::kUser, &far, near);  // current would converge: not tried
  EXPECT_FALSE(ans.valid);
  EXPECT_EQ(ans.result_type, IkSeed::kInvalid);
  EXPECT_EQ(ans.q.size(), 0);
  EXPECT_FALSE(solvePositionIk(a, target, IkSeed::kUser, nullptr, near).valid);  // no user seed

  ans = solvePositionIk(a, target, IkSeed::kCurrent, &near, near);
  EXPECT_EQ(ans.result_type, IkSeed::kCurrent);
  expectSolves(a, ans, target);
  EXPECT_FALSE(solvePositionIk(a, target, IkSeed::kCurrent, &near, far).valid);  // the user seed is not tried

  ans = solvePositionIk(a, target, IkSeed::kNsMap, &near, near);
  EXPECT_EQ(ans.result_type, IkSeed::kNsMap);
  expectSolves(a, ans, target);
}

TEST(PositionIk, NullspaceSeedsStartWithNeutralAndMirror) {
  const auto seeds = baxter_pivoting::nullspaceSeeds(arm("left"));
  ASSERT_FALSE(seeds.empty());
  EXPECT_EQ(seeds.front(), vec7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0));
  // Every seed's mirror image (s0, e0, w0, w2 negated) is a seed too: the list suits either arm.
  for (const Eigen::VectorXd& q : seeds) {
    Eigen::VectorXd m = q;
    for (const int i : {0, 2, 4, 6}) m[i] = -m[i];
    bool found = false;
    for (const Eigen::VectorXd& other : seeds) found = found || (other - m).norm() < 1e-12;
    EXPECT_TRUE(found) << q.transpose();
    for (int i = 0; i < 7; ++i) {
      EXPECT_GT(q[i], arm("left").limits()[static_cast<std::size_t>(i)].lower) << q.transpose();
      EXPECT_LT(q[i], arm("left").limits()[static_cast<std::size_t>(i)].upper) << q.transpose();
    }
  }
}

TEST(PositionIk, UnreachablePoseIsInvalidInEveryMode) {
  const ArmKinematics& a = arm("left");
  Eigen::Isometry3d target = a.forward(kKnown);
  target.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  for (const IkSeed mode : {IkSeed::kAuto, IkSeed::kUser, IkSeed::kCurrent, IkSeed::kNsMap}) {
    const PositionIkAnswer ans = solvePositionIk(a, target, mode, &kKnown, simStart("left"));
    EXPECT_FALSE(ans.valid);
    EXPECT_EQ(ans.result_type, IkSeed::kInvalid);
    EXPECT_EQ(ans.q.size(), 0);
    EXPECT_GT(ans.error.position, 1.0);  // the last try's error
  }
}

TEST(PositionIk, IkServiceClientExamplePosesFromSimStart) {
  // baxter_examples/scripts/ik_service_client.py's two poses (frame base).
  const Eigen::Isometry3d left = pose(0.657579481614, 0.851981417433, 0.0388352386502, -0.366894936773,
                                      0.885980397775, 0.108155782462, 0.262162481772);
  const Eigen::Isometry3d right = pose(0.656982770038, -0.852598021641, 0.0388609422173, 0.367048116303,
                                       0.885911751787, -0.108908281936, 0.261868353356);
  const PositionIkAnswer l = solvePositionIk(arm("left"), left, IkSeed::kAuto, nullptr, simStart("left"));
  expectSolves(arm("left"), l, left);
  const PositionIkAnswer r = solvePositionIk(arm("right"), right, IkSeed::kAuto, nullptr, simStart("right"));
  expectSolves(arm("right"), r, right);
  // Nullspace setpoints alone solve them too (a client that asks for SEED_NS_MAP).
  expectSolves(arm("left"), solvePositionIk(arm("left"), left, IkSeed::kNsMap, nullptr, simStart("left")), left);
  expectSolves(arm("right"), solvePositionIk(arm("right"), right, IkSeed::kNsMap, nullptr, simStart("right")), right);
}

TEST(PositionIk, BadInputIsInvalidNotThrown) {
  const ArmKinematics& a = arm("left");
  const Eigen::Isometry3d target = a.forward(kKnown);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d bad = target;
  bad.translation().x() = nan;
  EXPECT_FALSE(solvePositionIk(a, bad, IkSeed::kAuto, nullptr, kKnown).valid);
  bad = target;
  bad.linear() *= 2.0;  // not a rotation (an unnormalised quaternion)
  EXPECT_FALSE(solvePositionIk(a, bad, IkSeed::kAuto, nullptr, kKnown).valid);
  EXPECT_FALSE(solvePositionIk(a, target, static_cast<IkSeed>(4), nullptr, kKnown).valid);  // unknown mode

  // A seed of the wrong size or not finite is skipped: the next seed type answers.
  const Eigen::VectorXd short_seed = Eigen::VectorXd::Zero(5);
  Eigen::VectorXd nan_seed = kKnown;
  nan_seed[2] = nan;
  for (const Eigen::VectorXd* seed : {&short_seed, static_cast<const Eigen::VectorXd*>(&nan_seed)}) {
    EXPECT_FALSE(solvePositionIk(a, target, IkSeed::kUser, seed, kKnown).valid);
    EXPECT_EQ(solvePositionIk(a, target, IkSeed::kAuto, seed, kKnown).result_type, IkSeed::kCurrent);
    EXPECT_EQ(solvePositionIk(a, target, IkSeed::kAuto, &kKnown, *seed).result_type, IkSeed::kUser);
    EXPECT_EQ(solvePositionIk(a, target, IkSeed::kAuto, nullptr, *seed).result_type, IkSeed::kNsMap);
  }
  baxter_pivoting::IkSettings broken;
  broken.max_iterations = 0;
  EXPECT_FALSE(solvePositionIk(a, target, IkSeed::kAuto, &kKnown, kKnown, broken).valid);
}

TEST(PositionIk, RandomReachablePosesFromNullspaceSeeds) {
  // Poses of random joints inside the limits (away from them by 0.2 rad), solved with the
  // nullspace setpoints only: the fixed seeds cover most of the workspace.
  for (const std::string side : {"left", "right"}) {
    const ArmKinematics& a = arm(side);
    std::mt19937 rng(side == "left" ? 7 : 8);
    int solved = 0;
    const int n = 200;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd q(7);
      for (int i = 0; i < 7; ++i) {
        const auto& l = a.limits()[static_cast<std::size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(l.lower + 0.2, l.upper - 0.2)(rng);
      }
      const Eigen::Isometry3d target = a.forward(q);
      const PositionIkAnswer ans = solvePositionIk(a, target, IkSeed::kNsMap, nullptr, q);
      if (ans.valid) {
        ++solved;
        EXPECT_LT(baxter_pivoting::poseError(a.forward(ans.q), target).position, 1e-4);
      }
    }
    std::printf("%s: %d of %d random reachable poses solved from the nullspace setpoints\n", side.c_str(), solved, n);
    EXPECT_GE(solved, n * 8 / 10) << side;
  }
}
