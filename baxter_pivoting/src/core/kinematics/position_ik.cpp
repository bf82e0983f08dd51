#include "baxter_pivoting/kinematics/position_ik.h"

#include <stdexcept>
#include <utility>

namespace baxter_pivoting {

namespace {

Eigen::VectorXd seed7(double s0, double s1, double e0, double e1, double w0, double w1, double w2) {
  Eigen::VectorXd q(7);
  q << s0, s1, e0, e1, w0, w1, w2;
  return q;
}

/// A pose the kinematics can be asked for: finite, with a proper rotation (a quaternion that was
/// not normalised would make the orientation error meaningless).
bool isRigid(const Eigen::Isometry3d& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && r.determinant() > 0.0;
}

/// One seed; false (and `answer` unchanged) when it does not converge or cannot be used.
bool trySeed(const ArmKinematics& arm, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, IkSeed type,
             const IkSettings& settings, PositionIkAnswer* answer) {
  if (seed.size() != arm.dof() || !seed.allFinite()) return false;
  IkSolution sol;
  try {
    sol = solvePoseIk(arm, seed, target, settings);
  } catch (const std::invalid_argument&) {
    return false;  // bad settings: nothing converges, the service still answers
  }
  answer->error = sol.error;
  if (!sol.converged) return false;
  answer->valid = true;
  answer->result_type = type;
  answer->q = std::move(sol.q);
  return true;
}

}  // namespace

std::vector<Eigen::VectorXd> nullspaceSeeds(const ArmKinematics& arm) {
  if (arm.dof() != 7) return {};
  // Neutral first (the robot's nullspace setpoint). The others were chosen to cover the table in
  // front of the robot, reaching low and high, out to the side and across: the damped
  // least-squares solve converges from a seed within roughly a radian of a solution, and the
  // neutral pose alone leaves poses behind the elbow or above the shoulder unsolved.
  std::vector<Eigen::VectorXd> seeds{seed7(0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0)};
  for (const double s : {1.0, -1.0}) {
    seeds.push_back(seed7(0.5 * s, -0.3, -1.0 * s, 1.5, 0.7 * s, 0.3, 0.0));    // low, in front
    seeds.push_back(seed7(-0.5 * s, 0.8, 2.4 * s, 1.6, -2.8 * s, 1.6, 0.4 * s));  // low, elbow up
    seeds.push_back(seed7(0.9 * s, 0.6, -1.0 * s, 2.2, 0.8 * s, -0.7, 0.0));     // close, wrist down
    seeds.push_back(seed7(0.0, -1.0, 1.5 * s, 1.0, -1.5 * s, 1.0, 0.0));          // high
  }
  return seeds;
}

PositionIkAnswer solvePositionIk(const ArmKinematics& arm, const Eigen::Isometry3d& base_T_tip, IkSeed seed_mode,
                                 const Eigen::VectorXd* user_seed, const Eigen::VectorXd& current,
                                 const IkSettings& settings) {
  PositionIkAnswer answer;
  const int mode = static_cast<int>(seed_mode);
  if (!isRigid(base_T_tip) || mode < 0 || mode > static_cast<int>(IkSeed::kNsMap)) return answer;
  const bool any = seed_mode == IkSeed::kAuto;
  if ((any || seed_mode == IkSeed::kUser) && user_seed != nullptr &&
      trySeed(arm, base_T_tip, *user_seed, IkSeed::kUser, settings, &answer))
    return answer;
  if ((any || seed_mode == IkSeed::kCurrent) && trySeed(arm, base_T_tip, current, IkSeed::kCurrent, settings, &answer))
    return answer;
  if (any || seed_mode == IkSeed::kNsMap)
    for (const Eigen::VectorXd& seed : nullspaceSeeds(arm))
      if (trySeed(arm, base_T_tip, seed, IkSeed::kNsMap, settings, &answer)) return answer;
  return answer;
}

}  // namespace baxter_pivoting
