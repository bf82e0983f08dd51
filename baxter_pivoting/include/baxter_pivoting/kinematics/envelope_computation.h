// The velocity envelope (velocity_envelope.h) from the kinematics, without ROS: per tool angle and
// direction, the largest theta_dot_0 whose stage 1 passes checkStage1 (stage1_check.h), found by
// bisection, and the table of them with each entry's rotation fraction, stop and ramp.
#pragma once

#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/kinematics/stage1_check.h"
#include "baxter_pivoting/kinematics/stage1_law.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"

namespace baxter_pivoting {

struct EnvelopePoint {
  double theta = 0.0;
  double rotation_fraction = 0.0;  ///< the stage-1 rotation fraction this point was found with
  int direction = 1;           ///< +1 towards larger angles, -1 towards smaller
  double max_velocity = 0.0;   ///< rad/s, the largest deliverable |theta_dot_0| (<= the search cap)
  Stage1Check binding;         ///< the check just above max_velocity: which limit binds (kNone at the cap)
  Stage1Check at_limit;        ///< the check at max_velocity (stop time, ramp, joint speeds)
};

/// The largest deliverable |theta_dot_0| in `direction` (+1 / -1) at `theta`, by bisection on
/// checkStage1 to `resolution` rad/s, searching no higher than `cap` rad/s.
EnvelopePoint maxInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                 double cap = 40.0, double resolution = 0.005);

/// maxInitialVelocity for each rotation fraction of `fractions` (the setup's own when empty): the
/// point with the largest theta_dot_0_max (the first of equals).
EnvelopePoint bestInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                  const std::vector<double>& fractions, double cap = 40.0, double resolution = 0.005);

/// bestInitialVelocity at every angle of `angles` in both directions; the points (both directions
/// per angle, + first) in *points when not null, and each point's rotation fraction in the table
/// (VelocityEnvelope::rotationFraction) when `fractions` is not empty.
VelocityEnvelope computeVelocityEnvelope(const ArmKinematics& arm, const Stage1Setup& setup,
                                         const std::vector<double>& angles, double cap = 40.0,
                                         std::vector<EnvelopePoint>* points = nullptr,
                                         const std::vector<double>& fractions = {});

}  // namespace baxter_pivoting
