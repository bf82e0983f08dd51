// The planner for whichever grasp a request names (PlanRequest::grasp_radius, grasp_d0), ROS-free:
// one PivotPlanner per grasp, each with the configured tool's mass and inertia and the grasp's r
// (so J = I + m r^2 and the coupling) and d0, and the velocity envelope for that r. A measured grasp
// changes rarely (a regrasp), so the few most recent planners are kept and the rest rebuilt on
// demand. Every planner follows the same friction estimate: the friction is the contact's, not the
// grasp's.
#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <string>
#include <utility>

#include "baxter_pivoting/planner/pivot_planner.h"

namespace baxter_pivoting {

class GraspPlanners {
 public:
  /// The velocity envelope for a tool (empty: none); may throw std::invalid_argument.
  using EnvelopeFor = std::function<VelocityEnvelope(const ToolParameters& tool)>;

  /// `config.mdp.envelope` is the configured tool's envelope. Throws std::invalid_argument when the
  /// configuration, tool or friction is invalid.
  GraspPlanners(const PlannerConfig& config, const ToolParameters& tool, const FrictionParameters<double>& friction,
                EnvelopeFor envelope_for, std::size_t capacity = 3);

  /// Never throws for bad requests: success = false with a message (a grasp out of range, an
  /// envelope that cannot be computed for it).
  PlanAnswer plan(const PlanRequest& request);

  void setFriction(const FrictionParameters<double>& friction);
  void setRampSlip(bool on);
  void setCoulombBound(bool on, double xi = 0.0);
  const FrictionParameters<double>& friction() const { return configured_->friction(); }
  bool rampSlip() const { return configured_->rampSlip(); }
  /// The velocity envelope the plans for a grasp of r `radius` (m; 0: the configured tool's) lie
  /// within, empty when the configuration has none: the one table the executor drives stage 1 by.
  /// Computed once per r (the few most recent kept). Throws std::invalid_argument for an r outside
  /// (0, 1] m or one whose envelope cannot be computed.
  VelocityEnvelope envelope(double radius);
  /// The configured tool's planner.
  PivotPlanner& configured() { return *configured_; }
  /// Planners built for grasps other than the configured one (for tests and logs).
  std::size_t graspsBuilt() const { return built_; }

 private:
  struct Entry {
    double radius, d0;
    std::unique_ptr<PivotPlanner> planner;
  };
  /// The planner for (radius, d0), built when missing; throws std::invalid_argument.
  PivotPlanner& forGrasp(double radius, double d0);

  PlannerConfig config_;
  ToolParameters tool_;
  EnvelopeFor envelope_for_;
  std::size_t capacity_;
  std::unique_ptr<PivotPlanner> configured_;
  std::list<Entry> others_;  ///< most recently used first
  std::list<std::pair<double, VelocityEnvelope>> envelopes_;  ///< other grasps' r and table, most recent first
  bool ramp_slip_;
  bool coulomb_bound_ = false;
  double coulomb_xi_ = 0.0;
  std::size_t built_ = 0;
};

}  // namespace baxter_pivoting
