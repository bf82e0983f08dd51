// Baxter's IK service (baxter_core_msgs/SolvePositionIK) without ROS: one gripper pose, solved from
// the seeds the robot tries, in the robot's order and with its result codes. The solve itself is
// the executor's (solvePoseIk, pose_ik.h), so the simulated Baxter answers with the same
// kinematics the reach planner uses.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/pose_ik.h"

namespace baxter_pivoting {

/// SolvePositionIK's seed_mode and result_type values (the same numbers on the wire).
enum class IkSeed : std::uint8_t {
  kAuto = 0,     ///< seed_mode: user seed, then the current joints, then the nullspace setpoints
  kInvalid = 0,  ///< result_type: no seed converged
  kUser = 1,     ///< the request's seed_angles[i]
  kCurrent = 2,  ///< the limb's joints now
  kNsMap = 3,    ///< the nullspace setpoints (nullspaceSeeds)
};

struct PositionIkAnswer {
  bool valid = false;
  IkSeed result_type = IkSeed::kInvalid;
  Eigen::VectorXd q;  ///< rad, chain order; empty when not valid
  PoseError error;    ///< of FK(q) from the target (when not valid: of the last seed tried, 0 when none was)
};

/// The seeds of SEED_NS_MAP, tried in order: Baxter's neutral pose (baxter_interface
/// Limb.move_to_neutral: s0 0, s1 -0.55, e0 0, e1 0.75, w0 0, w1 1.26, w2 0), then a few fixed poses
/// around the workspace so that a pose far from neutral still converges. Every seed is its own
/// mirror image (s0, e0, w0, w2 come in +/- pairs or are 0), so the same list serves either arm.
/// Seeds only for a 7-joint arm; empty otherwise.
std::vector<Eigen::VectorXd> nullspaceSeeds(const ArmKinematics& arm);

/// IK of the tip pose `base_T_tip` (base frame) by `seed_mode`: kAuto tries the user seed (when
/// given), then `current`, then nullspaceSeeds() and stops at the first that converges; any other
/// mode tries only that seed type. `user_seed` may be nullptr (no usable seed: kUser is then
/// invalid). Never throws: a non-finite or non-rigid pose, an unknown mode, seeds of the wrong size
/// or not finite give an invalid answer (a bad `current` only skips that seed).
PositionIkAnswer solvePositionIk(const ArmKinematics& arm, const Eigen::Isometry3d& base_T_tip, IkSeed seed_mode,
                                 const Eigen::VectorXd* user_seed, const Eigen::VectorXd& current,
                                 const IkSettings& settings = IkSettings());

}  // namespace baxter_pivoting
