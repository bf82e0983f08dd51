// Where the pivot sits on Baxter's electric gripper, from the finger geometry that configuration
// names (config/gripper.yaml), not from whichever URDF is on /robot_description: Rethink's static
// baxter.urdf has no fingers, its electric-gripper xacro puts the tip at finger_length + 0.02 m
// above the gripper base. The pivot frame is fixed to <side>_hand, a frame every Baxter URDF has.
//
// Frame (design.md): origin at the finger contact point, z = the finger-closing axis (the hand's
// y), x = the approach axis (the hand's z), y = z x x (the hand's x).
#pragma once

#include <Eigen/Geometry>

#include <string>

namespace baxter_pivoting {

/// Electric-gripper fingers as rethink_ee_description names them.
struct FingerGeometry {
  std::string finger_type = "extended_narrow";  ///< standard_narrow|standard_wide|extended_narrow|extended_wide|custom
  double finger_length = 0.1127;  ///< m, must equal the type's (custom: any > 0)
  double gripper_base = 0.025;    ///< m, <side>_hand -> the electric gripper's base (rethink_electric_gripper.xacro)
  double finger_base = 0.02;      ///< m, gripper base -> where the fingers start (the xacro's tip = length + 0.02)
  double contact_depth = 0.015;   ///< m, the contact point behind the fingertips

  /// Throws std::invalid_argument naming the first bad value (unknown type, a length that is not
  /// the type's, a non-finite or negative offset, a contact beyond the finger).
  void validate() const;
  /// hand -> fingertip distance along the approach axis, m.
  double tipDistance() const { return gripper_base + finger_base + finger_length; }
};

/// The finger length of a named finger type (m); throws std::invalid_argument for an unknown name
/// (and for "custom", which has none).
double fingerLengthOf(const std::string& finger_type);

/// <side>_hand -> pivot frame. Validates first (throws std::invalid_argument).
Eigen::Isometry3d handTPivot(const FingerGeometry& geometry);

}  // namespace baxter_pivoting
