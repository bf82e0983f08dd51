// A goal's target pose as the executor's action receives it, checked before a reach is planned to it
// (reach_motion.h), without ROS.
#pragma once

#include <Eigen/Core>

#include <string>

namespace baxter_pivoting {

/// Why a goal's target pose cannot be used (empty when it can): an empty frame, a non-finite
/// position, a quaternion (x, y, z, w) that is not finite or not of unit length within 1e-3, a
/// reach mode other than 0 (must combine) or 1 (may fall back).
std::string targetPoseProblem(const std::string& frame_id, const Eigen::Vector3d& position,
                              const Eigen::Vector4d& quaternion_xyzw, unsigned reach_mode);

}  // namespace baxter_pivoting
