#include "baxter_pivoting/planner/grasp_planners.h"

#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

GraspPlanners::GraspPlanners(const PlannerConfig& config, const ToolParameters& tool,
                             const FrictionParameters<double>& friction, EnvelopeFor envelope_for,
                             std::size_t capacity)
    : config_(config),
      tool_(tool),
      envelope_for_(std::move(envelope_for)),
      capacity_(capacity),
      configured_(std::make_unique<PivotPlanner>(config, tool, friction)),
      ramp_slip_(configured_->rampSlip()) {}

PivotPlanner& GraspPlanners::forGrasp(double radius, double d0) {
  for (auto it = others_.begin(); it != others_.end(); ++it) {
    if (it->radius == radius && it->d0 == d0) {
      others_.splice(others_.begin(), others_, it);
      return *others_.front().planner;
    }
  }
  ToolParameters tool = tool_;
  tool.radius = radius;
  tool.d0 = d0;
  tool.validate();
  PlannerConfig config = config_;
  // The grid's grips that would not touch a thinner tool are not actions for it.
  std::vector<double> touching;
  for (double d : config.mdp.finger_distances)
    if (d < d0) touching.push_back(d);
  if (touching.empty())
    throw std::invalid_argument("no configured finger distance touches the tool at d0 = " + formatNumber(d0) + " m");
  config.mdp.finger_distances = touching;
  config.mdp.envelope = envelope(radius);
  auto planner = std::make_unique<PivotPlanner>(config, tool, configured_->friction());
  planner->setRampSlip(ramp_slip_);
  planner->setCoulombBound(coulomb_bound_, coulomb_xi_);
  others_.push_front(Entry{radius, d0, std::move(planner)});
  if (others_.size() > capacity_) others_.pop_back();
  ++built_;
  return *others_.front().planner;
}

VelocityEnvelope GraspPlanners::envelope(double radius) {
  if (!std::isfinite(radius) || radius < 0.0 || radius > 1.0)
    throw std::invalid_argument("the grasp's r must lie in [0, 1] m (0: the configured tool's; got " +
                                formatNumber(radius) + ")");
  if (radius == 0.0 || radius == tool_.radius || config_.mdp.envelope.empty()) return config_.mdp.envelope;
  for (auto it = envelopes_.begin(); it != envelopes_.end(); ++it) {
    if (it->first == radius) {
      envelopes_.splice(envelopes_.begin(), envelopes_, it);
      return envelopes_.front().second;
    }
  }
  if (!envelope_for_) throw std::invalid_argument("no velocity envelope for r = " + formatNumber(radius) + " m");
  ToolParameters tool = tool_;
  tool.radius = radius;
  tool.validate();
  envelopes_.emplace_front(radius, envelope_for_(tool));
  if (envelopes_.size() > capacity_) envelopes_.pop_back();
  return envelopes_.front().second;
}

PlanAnswer GraspPlanners::plan(const PlanRequest& request) {
  const double r = request.grasp_radius, d0 = request.grasp_d0;
  if (!std::isfinite(r) || !std::isfinite(d0) || r < 0.0 || d0 < 0.0 || r > 1.0 || d0 > 0.2) {
    return failedPlan("grasp_radius must lie in [0, 1] m and grasp_d0 in [0, 0.2] m (0: the configured tool's; got " +
                      formatNumber(r) + ", " + formatNumber(d0) + ")");
  }
  const double radius = r > 0.0 ? r : tool_.radius, thickness = d0 > 0.0 ? d0 : tool_.d0;
  if (radius == tool_.radius && thickness == tool_.d0) return configured_->plan(request);
  try {
    return forGrasp(radius, thickness).plan(request);
  } catch (const std::invalid_argument& e) {
    return failedPlan("cannot plan for the grasp r " + formatNumber(radius) + " m, d0 " + formatNumber(thickness) +
                      " m: " + e.what());
  }
}

void GraspPlanners::setFriction(const FrictionParameters<double>& friction) {
  configured_->setFriction(friction);  // throws (keeping every planner's) when invalid
  for (Entry& e : others_) e.planner->setFriction(friction);
}

void GraspPlanners::setRampSlip(bool on) {
  ramp_slip_ = on;
  configured_->setRampSlip(on);
  for (Entry& e : others_) e.planner->setRampSlip(on);
}

void GraspPlanners::setCoulombBound(bool on, double xi) {
  coulomb_bound_ = on;
  coulomb_xi_ = xi;
  configured_->setCoulombBound(on, xi);
  for (Entry& e : others_) e.planner->setCoulombBound(on, xi);
}

}  // namespace baxter_pivoting
