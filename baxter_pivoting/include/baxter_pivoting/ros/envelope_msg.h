// The velocity envelope as a message (VelocityEnvelopeTable.msg), ROS side only: the planner sends
// the table it plans within, the executor drives stage 1 by the copy it receives, so that both use
// one table, computed once (/pivot/velocity_envelope, GetVelocityEnvelope.srv).
#pragma once

#include <stdexcept>
#include <vector>

#include "baxter_pivoting/VelocityEnvelopeTable.h"
#include "baxter_pivoting/kinematics/velocity_envelope.h"

namespace baxter_pivoting {

/// `envelope`, computed for the grasp r `radius` (m), as a message.
inline VelocityEnvelopeTable envelopeToMsg(const VelocityEnvelope& envelope, double radius) {
  VelocityEnvelopeTable m;
  m.radius = radius;
  m.angles = envelope.angles();
  m.max_positive = envelope.maxPositive();
  m.max_negative = envelope.maxNegative();
  m.rotation_fraction_positive = envelope.rotationFractions(true);
  m.rotation_fraction_negative = envelope.rotationFractions(false);
  m.stop_deceleration_positive = envelope.stopDecelerations(true);
  m.stop_deceleration_negative = envelope.stopDecelerations(false);
  m.turn_share_positive = envelope.turnShares(true);
  m.turn_share_negative = envelope.turnShares(false);
  m.along_share_positive = envelope.alongShares(true);
  m.along_share_negative = envelope.alongShares(false);
  m.ramp_acceleration_positive = envelope.rampAccelerations(true);
  m.ramp_acceleration_negative = envelope.rampAccelerations(false);
  return m;
}

/// The table a message carries (no angles: an empty envelope). The envelope's own checks apply:
/// throws std::invalid_argument naming what is wrong (sizes, order, values).
inline VelocityEnvelope envelopeFromMsg(const VelocityEnvelopeTable& m) {
  if (m.angles.empty()) return VelocityEnvelope();
  VelocityEnvelope e(m.angles, m.max_positive, m.max_negative);
  if (!m.rotation_fraction_positive.empty() || !m.rotation_fraction_negative.empty())
    e.setRotationFractions(m.rotation_fraction_positive, m.rotation_fraction_negative);
  if (!m.stop_deceleration_positive.empty() || !m.stop_deceleration_negative.empty())
    e.setStopDecelerations(m.stop_deceleration_positive, m.stop_deceleration_negative);
  if (!m.turn_share_positive.empty() || !m.turn_share_negative.empty() || !m.along_share_positive.empty() ||
      !m.along_share_negative.empty())
    e.setStopShares(m.turn_share_positive, m.turn_share_negative, m.along_share_positive, m.along_share_negative);
  if (!m.ramp_acceleration_positive.empty() || !m.ramp_acceleration_negative.empty())
    e.setRampAccelerations(m.ramp_acceleration_positive, m.ramp_acceleration_negative);
  return e;
}

}  // namespace baxter_pivoting
