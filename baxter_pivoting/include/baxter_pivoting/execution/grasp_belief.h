// How the tool is held, as the executor comes to believe it, ROS-free: the grasp offset r from the
// tag (tag/grasp_offset.h) and the tool's thickness at the grasp d0 from the gripper's force.
//
// r: each reading's uncertainty is mostly the camera's calibration and depth error and the tag's
// placement on the tool, which are the same for every reading of one grasp; only the window's
// scatter differs between them. So readings that agree are averaged (weighted by their sigma) and
// the mean is taken to be as uncertain as one reading, never more certain: averaging cannot remove
// a common error. The r reported moves only when that mean moves by more than `radius_hold` of its
// sigma (or on a regrasp), so that consecutive attempts with one grasp plan and drive with the
// identical r instead of rebuilding the velocity envelope for each reading's scatter.
//
// d0: the pads are compliant, so once the fingers touch the tool the gripper's force rises in
// proportion to the squeeze, f = (d0 - d) / c. Each time the gripper settles on the tool (every go:
// the firm grips, the release's opening) it reports a position and a force. The finger error of
// each command lies in the true separation, not in the reported position the rest is commanded to,
// so the force is what carries it: f = (d0 - d) / c is fitted to the rests by least squares with
// the error in f, and d0 is where the force starts to rise. The compliance c is the pads', not the
// grasp's: the rests of earlier grasps keep informing it (each grasp with its own d0). Only rests
// between the force's noise floor and its saturation count. d0's uncertainty is the fit's at the
// believed finger error, or at the residuals' when they show a larger one (a 99 % chi-square test);
// that larger finger error is reported (GraspState::finger_sigma) for the friction estimator.
//
// A measurement is used when it is trusted (its sigma within the configured bound) and differs from
// the configuration by more than `disagreement` sigmas: then it is reported as such. A new r that
// differs from the grasp's by more than `regrasp` sigmas is a new grasp: the force samples, taken
// at the old place on the tool, no longer give its d0. When nothing is measured (a tag too close to
// the pivot, a gripper that reports no force) the configuration stays, and the message names the
// missing measurement.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/tag/grasp_offset.h"

namespace baxter_pivoting {

/// The gripper settled on the tool: its reported position and force.
struct ContactSample {
  double distance = 0.0;  ///< m, the reported finger separation (GripperMapping of the position)
  double force = 0.0;     ///< % of the gripper's full-scale force
};

/// One ContactSample each time the gripper comes to rest: its state not moving and its position
/// within `tolerance` (m) for `settle_time` s; the sample averages the states of the rest's second
/// half (the force still settles as the rest begins). Every go starts a new rest, even one to where
/// the fingers are: each command's finger error is its own, so each go's squeeze is a sample.
class GripperSettleWatch {
 public:
  explicit GripperSettleWatch(double settle_time = 0.1, double tolerance = 2e-5);
  /// One gripper state (s, m, %); the sample when this state completes a rest (once per rest).
  std::optional<ContactSample> add(double stamp, double distance, double force, bool moving);
  /// A go was sent: the rest under way (if any) ends, the next states begin a new one.
  void commanded() { resting_ = false; }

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
  double compliance = 0.0;  ///< m per % of force (c)
  std::size_t samples = 0;        ///< this grasp's rests used
  std::size_t earlier_samples = 0;  ///< earlier grasps' rests used for c
  double noise = 0.0;             ///< m, the finger error sigma rests on (the believed one unless the residuals refute it)
};

/// f = (d0 - d) / c by least squares over `samples` with min_force < f < max_force, the finger
/// error in f; `earlier` (one vector per earlier grasp, each with its own d0) inform c only. Invalid
/// without a sample of this grasp or without two samples of one grasp at different positions whose
/// forces differ by 2 * min_force. `finger_sigma` (m): the believed finger error per command.
FingerContactFit fitFingerContact(const std::vector<ContactSample>& samples, double min_force, double max_force,
                                  double finger_sigma,
                                  const std::vector<std::vector<ContactSample>>& earlier = {});

struct GraspBeliefConfig {
  double radius = 0.084;          ///< m, the configured r (tool/radius)
  double d0 = 0.0189;             ///< m, the configured d0 (tool/d0)
  double max_radius_sigma = 0.003;  ///< m: a less certain r is not used
  double max_d0_sigma = 0.0001;     ///< m: a less certain d0 is not used
  double disagreement = 2.0;      ///< sigmas from the configuration beyond which a measurement is used
  double regrasp = 3.0;           ///< sigmas between two r beyond which the grasp changed
  double radius_hold = 0.5;       ///< sigmas the mean r must move before the r reported follows it
  double min_force = 1.0;         ///< %: the force reading's noise floor
  double max_force = 99.0;        ///< %: at or above, the reading saturates
  double finger_sigma = 0.0001;   ///< m, the finger error per command
  std::size_t max_samples = 40;   ///< the most recent force samples kept (this grasp's and earlier ones')

  void validate() const;
};

/// The grasp in use and where each number comes from.
struct GraspState {
  double radius = 0.0, radius_sigma = 0.0;
  bool radius_measured = false;
  double d0 = 0.0, d0_sigma = 0.0;
  bool d0_measured = false;
  double measured_radius, measured_d0;  ///< m, the trusted measurements (NaN: none); r as held
  std::size_t radius_readings = 0;      ///< trusted readings of this grasp's r averaged
  double finger_sigma = 0.0;  ///< m, the finger error per go the rests show when it refutes the believed one (0: as believed)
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

  /// A reading of r from the tag (each measure_angle; its message says why when not measured).
  /// Returns true when the grasp in use changed.
  bool observeRadius(const GraspOffsetReading& reading);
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
  /// A trusted reading of this grasp, or a regrasp (the readings averaged so far dropped).
  void combineRadius(const GraspOffsetReading& reading);

  bool have_radius_ = false;
  double radius_ = 0.0, radius_sigma_ = 0.0;  ///< the r reported (held while the mean stays near it)
  double weight_sum_ = 0.0, weighted_radius_ = 0.0, weighted_sigma_ = 0.0;  ///< this grasp's readings
  std::size_t readings_ = 0;
  std::vector<ContactSample> contacts_;  ///< this grasp's rests
  std::vector<std::vector<ContactSample>> earlier_;  ///< earlier grasps' rests (the pads' compliance)
  bool any_force_ = false;
};

}  // namespace baxter_pivoting
