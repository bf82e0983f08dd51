// The serial chain base -> tip of a parsed URDF, shared by ArmKinematics and ArmDynamics (private
// to the core: it exposes urdfdom's types, which the core's users do not see).
#pragma once

#include <Eigen/Geometry>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

struct UrdfChain {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<urdf::JointConstSharedPtr> joints;  ///< base -> tip, fixed joints included
};

/// Throws std::invalid_argument, prefixed by `who` ("ArmKinematics: q has 6 entries, ..."), unless
/// the joint vector `what` has `dof` entries, all finite.
void requireJointVector(const Eigen::VectorXd& v, int dof, const std::string& who, const char* what);

/// A URDF origin (position and quaternion) as a transform.
Eigen::Isometry3d poseToEigen(const urdf::Pose& pose);

/// A link's <inertial> in the link frame (zero mass when it has none).
RigidBodyInertia linkInertia(const urdf::Link& link);

/// Parses `urdf_xml` and walks from `tip_link` up to `base_link`. Throws std::invalid_argument, each
/// message prefixed by `who` ("ArmKinematics: …"), on an empty or unparsable URDF, unknown links, or
/// a tip that is not below the base.
UrdfChain parseUrdfChain(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
                         const std::string& who);

}  // namespace baxter_pivoting
