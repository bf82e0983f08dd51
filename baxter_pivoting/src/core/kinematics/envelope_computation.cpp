// The velocity envelope's computation by bisection on stage 1's check (see envelope_computation.h).
#include "baxter_pivoting/kinematics/envelope_computation.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace baxter_pivoting {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("velocity envelope: " + what); }

}  // namespace

EnvelopePoint maxInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                 double cap, double resolution) {
  if (direction != 1 && direction != -1) fail("direction must be +1 or -1");
  if (!(cap > 0.0) || !std::isfinite(cap)) fail("the search cap must be finite and > 0");
  if (!(resolution > 0.0)) fail("the resolution must be > 0");
  EnvelopePoint p;
  p.theta = theta;
  p.direction = direction;
  p.rotation_fraction = setup.stage1.rotation_fraction;
  const Stage1Check top = checkStage1(arm, setup, theta, direction * cap);
  if (top.feasible) {
    p.max_velocity = cap;
    p.binding = top;
    p.binding.limit = Stage1Limit::kNone;
    p.at_limit = top;
    return p;
  }
  // Feasibility is monotone in the speed for these limits (a faster twist needs proportionally
  // faster joints, a longer ramp and more room), so bisection finds the edge.
  double lo = 0.0, hi = cap;
  Stage1Check lo_check, hi_check = top;
  while (hi - lo > resolution) {
    const double mid = 0.5 * (lo + hi);
    const Stage1Check c = checkStage1(arm, setup, theta, direction * mid);
    if (c.feasible) {
      lo = mid;
      lo_check = c;
    } else {
      hi = mid;
      hi_check = c;
    }
  }
  p.max_velocity = lo;
  p.binding = hi_check;
  p.at_limit = lo > 0.0 ? lo_check : checkStage1(arm, setup, theta, 0.0);
  return p;
}

EnvelopePoint bestInitialVelocity(const ArmKinematics& arm, const Stage1Setup& setup, double theta, int direction,
                                  const std::vector<double>& fractions, double cap, double resolution) {
  if (fractions.empty()) return maxInitialVelocity(arm, setup, theta, direction, cap, resolution);
  EnvelopePoint best;
  best.max_velocity = -1.0;
  Stage1Setup trial = setup;
  for (double f : fractions) {
    trial.stage1.rotation_fraction = f;
    const EnvelopePoint p = maxInitialVelocity(arm, trial, theta, direction, cap, resolution);
    if (p.max_velocity > best.max_velocity) best = p;
  }
  return best;
}

VelocityEnvelope computeVelocityEnvelope(const ArmKinematics& arm, const Stage1Setup& setup,
                                         const std::vector<double>& angles, double cap,
                                         std::vector<EnvelopePoint>* points, const std::vector<double>& fractions) {
  std::vector<double> pos, neg, f_pos, f_neg, b_pos, b_neg, turn_pos, turn_neg, along_pos, along_neg, ramp_pos, ramp_neg;
  if (points) points->clear();
  // An unlimited stop (no joint accelerations) or a zero speed: instantaneous.
  auto deceleration = [](const EnvelopePoint& p) {
    return p.at_limit.stop_time > 0.0 && p.max_velocity > 0.0 ? p.max_velocity / p.at_limit.stop_time
                                                               : std::numeric_limits<double>::infinity();
  };
  // No ramp (unlimited accelerations) or a zero speed: 0, the grip taken to hold.
  auto ramp = [](const EnvelopePoint& p) {
    return p.at_limit.ramp_time > 0.0 && p.max_velocity > 0.0 ? p.max_velocity / p.at_limit.ramp_time : 0.0;
  };
  for (double theta : angles) {
    const EnvelopePoint up = bestInitialVelocity(arm, setup, theta, 1, fractions, cap);
    const EnvelopePoint down = bestInitialVelocity(arm, setup, theta, -1, fractions, cap);
    pos.push_back(up.max_velocity);
    neg.push_back(down.max_velocity);
    f_pos.push_back(up.rotation_fraction);
    f_neg.push_back(down.rotation_fraction);
    b_pos.push_back(deceleration(up));
    b_neg.push_back(deceleration(down));
    turn_pos.push_back(up.at_limit.turn_share);
    turn_neg.push_back(down.at_limit.turn_share);
    along_pos.push_back(up.at_limit.along_share);
    along_neg.push_back(down.at_limit.along_share);
    ramp_pos.push_back(ramp(up));
    ramp_neg.push_back(ramp(down));
    if (points) {
      points->push_back(up);
      points->push_back(down);
    }
  }
  VelocityEnvelope envelope(angles, pos, neg);
  if (!fractions.empty()) envelope.setRotationFractions(f_pos, f_neg);
  envelope.setStopDecelerations(b_pos, b_neg);
  envelope.setStopShares(turn_pos, turn_neg, along_pos, along_neg);
  envelope.setRampAccelerations(ramp_pos, ramp_neg);
  return envelope;
}

}  // namespace baxter_pivoting
