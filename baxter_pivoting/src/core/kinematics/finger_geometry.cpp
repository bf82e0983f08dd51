// The pivot frame from the named finger geometry (see finger_geometry.h).
#include "baxter_pivoting/kinematics/finger_geometry.h"
#include "baxter_pivoting/util/format.h"

#include <cmath>
#include <stdexcept>

namespace baxter_pivoting {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("gripper: " + what);
}

}  // namespace

double fingerLengthOf(const std::string& finger_type) {
  // rethink_ee_description/urdf/electric_gripper/fingers/*.xacro
  if (finger_type == "extended_narrow" || finger_type == "extended_wide") return 0.1127;
  if (finger_type == "standard_narrow" || finger_type == "standard_wide") return 0.075;
  throw std::invalid_argument("gripper: unknown finger_type '" + finger_type +
                              "' (standard_narrow, standard_wide, extended_narrow, extended_wide or custom)");
}

void FingerGeometry::validate() const {
  require(std::isfinite(finger_length) && finger_length > 0.0, "finger_length must be > 0");
  if (finger_type != "custom") {
    const double expected = fingerLengthOf(finger_type);
    require(std::abs(finger_length - expected) < 1e-6,
            "finger_length " + formatNumber(finger_length) + " m is not " + finger_type + "'s " +
                formatNumber(expected) + " m (use finger_type custom for other fingers)");
  }
  require(std::isfinite(gripper_base) && gripper_base >= 0.0, "gripper_base must be >= 0");
  require(std::isfinite(finger_base) && finger_base >= 0.0, "finger_base must be >= 0");
  require(std::isfinite(contact_depth) && contact_depth >= 0.0 && contact_depth < finger_length,
          "contact_depth must be in [0, finger_length)");
}

Eigen::Isometry3d handTPivot(const FingerGeometry& g) {
  g.validate();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, 0.0, g.tipDistance() - g.contact_depth);
  // Columns: pivot x = hand z, pivot y = hand x, pivot z = hand y.
  Eigen::Matrix3d r;
  r << 0, 1, 0,
       0, 0, 1,
       1, 0, 0;
  t.linear() = r;
  return t;
}

}  // namespace baxter_pivoting
