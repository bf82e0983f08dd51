// The tool angle from a tag pose, ROS-free: frames, mounting offset, the planar pose ambiguity,
// the stillness window and the plausibility of jumps.
//
// Convention (design.md): the pivot frame's z is the pivot axis (the finger-closing axis); the
// tool angle theta is the right-handed rotation of the tool about +z, theta = 0 along the
// configured reference direction in the pivot x-y plane (pivot x by default). The tag lies on the
// tool's flat face, its plane perpendicular to the pivot axis; its x axis makes the configured
// mounting offset with the tool's direction (measured about +z), so
//     theta = wrap(phi_tag - mounting_offset - reference_angle)
// with phi_tag the in-plane angle of the tag's x axis about +z. The tag's face may point either
// way along the axis (its z = +z or -z); the in-plane angle is defined for both.
//
// Why in the plane: a tag seen nearly face-on has an ill-determined tilt (two IPPE solutions a few
// degrees apart) but a well-determined in-plane rotation (~0.1 deg). The angle below is the
// rotation about the pivot axis closest to the measured tag orientation, which is insensitive to
// first order to tilt errors, and the ambiguity is resolved by the constraint that the tag turns
// about the pivot axis (the hypothesis whose normal is closer to it), or, when both are equally
// close, by continuity with the last angle.
#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace baxter_pivoting {

/// Angle in (-pi, pi].
double wrapAngle(double angle);

struct TagGeometryConfig {
  double mounting_offset = 0.0;                              // rad, tag x from the tool direction about +z
  Eigen::Vector2d reference_direction = Eigen::Vector2d::UnitX();  // theta = 0, in pivot (x, y)
  double max_tilt = 0.35;  // rad, largest accepted angle between the tag normal and the pivot axis
  // Hypotheses whose tilts differ by less than this are equally plausible: continuity decides.
  double ambiguity_tilt_margin = 0.02;  // rad

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The rotation angle about +z of the pivot-frame rotation R closest to `pivot_R_tag`, with the
/// tag's z axis along +z (`tag_z_along_axis`) or along -z. Uses both in-plane axes of the tag.
double inPlaneAngle(const Eigen::Matrix3d& pivot_R_tag, bool tag_z_along_axis);

struct ToolAngleEstimate {
  bool valid = false;
  std::string reason;       // why not valid
  double angle = 0.0;       // theta, rad in (-pi, pi]
  double tilt = 0.0;        // rad between the chosen tag normal and the pivot axis
  std::size_t hypothesis = 0;  // index of the chosen pose hypothesis
  bool ambiguous = false;   // chosen by continuity (both tilts within the margin)
  Eigen::Isometry3d pivot_T_tag = Eigen::Isometry3d::Identity();
  /// m, the tag centre's place along the tool from the pivot axis: its position in the pivot frame
  /// projected on the tool's direction at `angle` (the tag rides the tool, so this moves with the grasp).
  double tag_distance = 0.0;
  /// m of tag_distance per m of error in the camera's depth to the tag: a depth error scales the
  /// tag's position along its viewing ray (the pose's translation), which the tool's direction sees
  /// in proportion to the tag's offset from the optical axis.
  double depth_sensitivity = 0.0;
};

/// The unit direction of the tool at `angle` in the pivot frame's x-y plane.
Eigen::Vector2d toolDirection(double angle, const TagGeometryConfig& config);

/// theta from the tag pose hypotheses (camera_T_tag, as the detector gives them) and the
/// camera pose in the pivot frame. `last_angle`, when known, breaks ties between hypotheses.
ToolAngleEstimate toolAngleFromTag(const std::vector<Eigen::Isometry3d>& camera_T_tag_hypotheses,
                                   const Eigen::Isometry3d& pivot_T_camera, const TagGeometryConfig& config,
                                   std::optional<double> last_angle = std::nullopt);

struct StillnessConfig {
  double threshold = 0.005;    // rad, max - min of the angle over the window for "still"
  double window = 0.5;         // s the angle must stay within the threshold
  std::size_t min_samples = 5;  // samples the window must hold
  double jump_threshold = 0.3;  // rad from a still angle beyond which a single sample is doubted
  // m: a place (the tag's along the tool) this far from the window's median restarts the window:
  // the tool moved in the fingers (a regrasp) while its angle stayed.
  double place_jump = 0.01;

  void validate() const;
};

/// What the tracker made of one sample.
enum class SampleVerdict {
  kAccepted,       // added to the window
  kImplausibleJump,  // far from a still tool's angle: flagged, not averaged in (yet)
  kMissing,        // no valid angle in this frame: the window restarts
};

/// The stillness window: the angle samples of the last `window` seconds, or the last `min_samples`
/// samples when those span longer (a slow camera), whether they stay within
/// the threshold, their median and spread. A frame without a valid angle, time going backwards or
/// a gap longer than the window restart it (stillness is only claimed for what was watched).
/// A sample jumping more than jump_threshold from a still tool is held back: if the next sample
/// confirms it the tool really moved (the window restarts from both), otherwise it is dropped.
class AngleTracker {
 public:
  explicit AngleTracker(const StillnessConfig& config);

  /// Adds the angle measured at `stamp` (s); nullopt when the frame gave none. `distance`: a value
  /// that rides with the angle (the tag's place along the tool, m), averaged over the same window.
  SampleVerdict add(double stamp, std::optional<double> angle,
                    double distance = std::numeric_limits<double>::quiet_NaN());

  /// The window holds >= min_samples samples spanning >= window seconds within the threshold.
  bool stationary() const;
  /// max - min over the window (rad); 0 with fewer than two samples.
  double spread() const;
  /// Median angle of the window (wrapped); nullopt when empty.
  std::optional<double> median() const;
  std::size_t size() const { return samples_.size(); }
  /// The last accepted angle (for continuity), or nullopt after a restart.
  std::optional<double> lastAngle() const;
  /// The window's distances (those given): median, sample standard deviation, count.
  struct DistanceStats {
    double median = 0.0, stddev = 0.0;
    std::size_t count = 0;
  };
  std::optional<DistanceStats> distanceStats() const;
  void reset();

 private:
  struct Sample {
    double stamp;
    double unwrapped;  // angle unwrapped against the previous sample, so the window never wraps
    double distance;   // NaN: none given
  };
  void push(double stamp, double angle, double distance);
  void trim();

  StillnessConfig config_;
  std::deque<Sample> samples_;
  std::optional<Sample> suspect_;  // a held-back jump awaiting confirmation
};

}  // namespace baxter_pivoting
