// How the tool is held, as the executor comes to believe it, ROS-free: the grasp offset r from the
// tag (tag/grasp_offset.h) and the tool's thickness at the grasp d0 from the gripper's force.
//
// d0: the pads are compliant, so once the fingers touch the tool the gripper's force rises in
// proportion to the squeeze, f = k (d0 - d). Each time the gripper settles on the tool (the firm
// grip, the release's opening) it reports a position and a force; the finger error of each command
// lies in the position, so d = d0 - f / k is fitted by least squares over the settled samples of
// this grasp and d0 is its intercept: where the force starts to rise. Only samples between the
// force's noise floor and its saturation count. Its uncertainty is the intercept's, from the
// residuals, never below what the finger error alone gives.
//
// A measurement is used when it is trusted (its sigma within the configured bound) and differs from
// the configuration by more than `disagreement` sigmas: then it is reported as such. A new r that
// differs from the last trusted one by more than `regrasp` sigmas is a new grasp: the force
// samples, taken at the old place on the tool, are dropped. When nothing is measured (a tag too
// close to the pivot, a gripper that reports no force) the configuration stays, and the message
// names the missing measurement.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

/// The gripper settled on the tool: its reported position and force.
struct ContactSample {
  double distance = 0.0;  ///< m, the reported finger separation (GripperMapping of the position)
  double force = 0.0;     ///< % of the gripper's full-scale force
};

/// One ContactSample each time the gripper comes to rest: its state not moving and its position
/// within `tolerance` (m) for `settle_time` s; the sample averages the states of the rest's second
/// half (the force still settles as the rest begins).
class GripperSettleWatch {
 public:
  explicit GripperSettleWatch(double settle_time = 0.1, double tolerance = 2e-5);
  /// One gripper state (s, m, %); the sample when this state completes a rest (once per rest).
  std::optional<ContactSample> add(double stamp, double distance, double force, bool moving);

 private:
  double settle_time_, tolerance_;
  bool resting_ = false, emitted_ = false;
  double since_ = 0.0, first_distance_ = 0.0;
  std::vector<double> stamps_, distances_, forces_;  ///< this rest's states
};

struct FingerContactFit {
  bool valid = false;
  std::string message;
  double d0 = 0.0;       ///< m
  double sigma = 0.0;    ///< m
  double compliance = 0.0;  ///< m per % of force (1 / k)
  std::size_t samples = 0;
};

/// d = d0 - c f by least squares over `samples` with min_force < f < max_force; invalid with fewer
/// than two such samples or a force span below 2 * min_force. `finger_sigma` (m) bounds sigma below.
FingerContactFit fitFingerContact(const std::vector<ContactSample>& samples, double min_force, double max_force,
                                  double finger_sigma);

/// A measurement of r from the tag (tag/grasp_offset.h's reading).
struct RadiusReading {
  bool measured = false;
  double radius = 0.0, sigma = 0.0;  ///< m
  std::string message;               ///< why not measured
};

struct GraspBeliefConfig {
  double radius = 0.084;          ///< m, the configured r (tool/radius)
  double d0 = 0.0189;             ///< m, the configured d0 (tool/d0)
  double max_radius_sigma = 0.003;  ///< m: a less certain r is not used
  double max_d0_sigma = 0.0001;     ///< m: a less certain d0 is not used
  double disagreement = 2.0;      ///< sigmas from the configuration beyond which a measurement is used
  double regrasp = 3.0;           ///< sigmas between two r beyond which the grasp changed
  double min_force = 1.0;         ///< %: the force reading's noise floor
  double max_force = 99.0;        ///< %: at or above, the reading saturates
  double finger_sigma = 0.0001;   ///< m, the finger error per command
  std::size_t max_samples = 40;   ///< the most recent force samples kept per grasp

  void validate() const;
};

/// The grasp in use and where each number comes from.
struct GraspState {
  double radius = 0.0, radius_sigma = 0.0;
  bool radius_measured = false;
  double d0 = 0.0, d0_sigma = 0.0;
  bool d0_measured = false;
  double measured_radius, measured_d0;  ///< m, the last trusted measurements (NaN: none)
  std::string message;
  GraspState();
  /// The configured tool with this grasp's r and d0.
  ToolParameters applied(ToolParameters tool) const;
  bool sameAs(const GraspState& o) const {
    return radius == o.radius && d0 == o.d0 && radius_measured == o.radius_measured && d0_measured == o.d0_measured;
  }
};

class GraspBelief {
 public:
  explicit GraspBelief(const GraspBeliefConfig& config);

  /// A reading of r (each measure_angle). Returns true when the grasp in use changed.
  bool observeRadius(const RadiusReading& reading);
  /// Settled gripper samples since the last call. Returns true when the grasp in use changed.
  bool addContacts(const std::vector<ContactSample>& samples);

  const GraspState& state() const { return state_; }
  /// What the last update said (a measurement refused, a regrasp, a measurement used), "" if nothing.
  const std::string& note() const { return note_; }
  /// The note is about a measurement missing or refused (worth a warning: the configuration stands in).
  bool noteWarns() const { return warns_; }

 private:
  void update();

  GraspBeliefConfig config_;
  GraspState state_;
  std::string radius_note_, note_;
  bool warns_ = false;
  bool have_radius_ = false;
  double radius_ = 0.0, radius_sigma_ = 0.0;
  std::vector<ContactSample> contacts_;
  bool any_force_ = false;
};

}  // namespace baxter_pivoting
