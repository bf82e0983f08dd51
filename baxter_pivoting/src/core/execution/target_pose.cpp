// Why a goal's target pose cannot be used (see target_pose.h).
#include "baxter_pivoting/execution/target_pose.h"

#include <cmath>

#include "baxter_pivoting/util/format.h"
#include "reach_internal.h"

namespace baxter_pivoting {


std::string targetPoseProblem(const std::string& frame_id, const Eigen::Vector3d& position,
                              const Eigen::Vector4d& quaternion_xyzw, unsigned reach_mode) {
  if (frame_id.empty()) return "the target pose has no frame_id";
  if (!position.allFinite()) return "the target pose's position is not finite";
  if (!quaternion_xyzw.allFinite()) return "the target pose's orientation is not finite";
  // A client's quaternion is rounded, but one far from unit length is a mistake, not a rotation.
  if (std::abs(quaternion_xyzw.norm() - 1.0) > 1e-3)
    return "the target pose's quaternion has length " + formatShort(quaternion_xyzw.norm()) + ", not 1";
  if (reach_mode > 1) return "reach_mode " + formatNumber(reach_mode) + " is neither 0 (must combine) nor 1 (may fall back)";
  return "";
}

}  // namespace baxter_pivoting
