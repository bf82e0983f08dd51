// Small helpers the MuJoCo world's sources share (mujoco_world.cpp, mujoco_world_tool.cpp). Private to
// the core.
#pragma once

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace baxter_pivoting {
namespace mujoco_detail {

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MujocoWorld: " + what);
}

/// MuJoCo's quaternion order (w, x, y, z) of a rotation.
inline void toQuat(const Eigen::Matrix3d& r, double quat[4]) {
  const Eigen::Quaterniond q(r);
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
}

}  // namespace mujoco_detail
}  // namespace baxter_pivoting
