// One executed pivot as the friction estimator receives it, without ROS, and its checks: invalid
// (a field the model cannot take, or beyond what the configuration makes physically possible) or
// without information (the tool did not move, or moved backwards).
#pragma once

#include <limits>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/estimator/friction_config.h"

namespace baxter_pivoting {

/// One executed pivot: the commanded action and where the tool came to rest.
struct FrictionObservation {
  double start_angle = 0.0;       ///< rad, measured before the attempt
  double initial_velocity = 0.0;  ///< rad/s, commanded theta_dot_0 (> 0)
  double finger_distance = 0.0;   ///< m, commanded d, in (0, d0)
  InPlaneGravity gravity;         ///< in-plane gravity during the attempt (g_p = 0: horizontal)
  double observed_angle = 0.0;    ///< rad, measured after the tool stopped (NaN = not measured)
  double weight = 1.0;            ///< relative weight of this observation (> 0)
  /// rad/s^2, the gripper's stop in stage 2 as the executor measured it (dynamics/release_model.h:
  /// of the tool-equivalent velocity); infinity: an instantaneous stop (the paper's model).
  double stop_deceleration = std::numeric_limits<double>::infinity();
  /// Of theta_dot_0 at the stop command, as measured (StopProfile's shares): the gripper's turn and
  /// the pivot point's motion along the tool. Both 0: the whole velocity across the tool.
  double stop_turn_share = 0.0;
  double stop_along_share = 0.0;
  /// Stage 1's ramp as the executor drove it (StopProfile::ramp_acceleration, rad/s^2: theta_dot_0
  /// over the ramp time) and the finger separation that gripped the tool meanwhile (m). Either 0:
  /// the grip taken to hold during the ramp.
  double ramp_acceleration = 0.0;
  double grip_distance = 0.0;
  /// rad, the tool's angle as measured in the cruise before the fingers opened (NaN: not measured):
  /// how far stage 1's ramp slipped it (FrictionEstimatorConfig::min_release_slip).
  double release_angle = std::numeric_limits<double>::quiet_NaN();
  /// m, the grasp the attempt was made with (execution/grasp_belief.h): r (pivot point to centre of
  /// mass) and d0 (first contact). 0: the configured tool's. The friction is the contact's, so the
  /// fit keeps one (mu, xi) across grasps and predicts each observation with its own.
  double grasp_radius = 0.0;
  double grasp_d0 = 0.0;

  /// The configured tool with this observation's grasp.
  ToolParameters tool(ToolParameters configured) const {
    if (grasp_radius > 0.0) configured.radius = grasp_radius;
    if (grasp_d0 > 0.0) configured.d0 = grasp_d0;
    return configured;
  }

  /// The stop the prediction of this observation uses, with the fingers opening at `opening_speed`
  /// (m/s, FrictionEstimatorConfig::opening_speed) before it.
  StopProfile stop(double opening_speed = 0.0) const {
    return StopProfile::finite(stop_deceleration, stop_turn_share, stop_along_share, opening_speed)
        .withRamp(ramp_acceleration, grip_distance);
  }
};

/// Why the commanded part of an observation is invalid ("" = valid): NaN or infinite fields,
/// d outside (0, d0), theta_dot_0 <= 0, |g_p| > 9.81, weight < 0.
std::string invalidObservationReason(const FrictionObservation& obs, const ToolParameters& tool);
/// The same, and every check against what the configuration makes physically possible: theta_dot_0
/// above limits.max_initial_velocity, d outside the gripper's range, a start or observed angle
/// outside [limits.min_angle, limits.max_angle], an observed angle further from the start than the
/// tool can turn with zero friction within integration.max_time (the model's horizon), a weight
/// outside (0, limits.max_weight].
std::string invalidObservationReason(const FrictionObservation& obs, const FrictionEstimatorConfig& config);
/// The largest |observed - start| the model allows for `obs`: zero friction, the fastest speed
/// energy conservation permits under its gravity, for integration.max_time.
double maxZeroFrictionRotation(const FrictionObservation& obs, const FrictionEstimatorConfig& config);
/// Why a valid observation carries no usable information ("" = usable): the observed angle is
/// NaN, the tool did not move (|observed - start| < min_rotation) or moved backwards.
std::string rejectionReason(const FrictionObservation& obs, double min_rotation);

}  // namespace baxter_pivoting
