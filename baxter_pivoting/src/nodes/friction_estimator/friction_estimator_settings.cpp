// The friction_estimator's loader: one line per private key, in config/estimator.yaml's order, each
// with its valid range (the yaml holds the meaning and the default; nothing here repeats them).
#include "friction_estimator_settings.h"

#include "baxter_pivoting/ros/release_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace baxter_pivoting {

namespace {

/// What the configuration makes possible for an observation (config/estimator.yaml, limits): the
/// fastest velocity and the state range of the planner's grids (the shared /pivot/grid, so that
/// overrides such as planner_v21.yaml carry over), the gripper's range from the shared robot settings.
ObservationLimits loadLimits(const ros::NodeHandle& nh, ParamReader& p) {
  ObservationLimits l;
  const double fastest = std::max(std::abs(requireParam<double>(nh, "grid/velocities/min")),
                                  std::abs(requireParamInRange(nh, "grid/velocities/max", 1e-6, 1e6)));
  const double min_angle = requireParam<double>(nh, "grid/states/min");
  const double max_angle = requireParam<double>(nh, "grid/states/max");
  const double margin = p.inRange("limits/velocity_margin", 0.0, 10.0);
  l.max_initial_velocity = fastest * (1.0 + margin);
  const double angle_margin = p.inRange("limits/angle_margin", 0.0, 100.0);
  l.min_angle = min_angle - angle_margin;
  l.max_angle = max_angle + angle_margin;
  l.max_weight = p.inRange("limits/max_weight", 1e-9, 1e12);
  if (nh.hasParam("gripper/closed_distance")) {
    const GripperMappingParams mapping = loadGripperMappingParams(nh);
    l.min_finger_distance = mapping.closed_distance;
    l.max_finger_distance = mapping.closed_distance + 100.0 * mapping.metres_per_percent;
  }
  return l;
}

}  // namespace

FrictionEstimatorSettings loadFrictionEstimatorSettings(const ros::NodeHandle& nh, ParamReader& p) {
  FrictionEstimatorSettings s;
  FrictionEstimatorConfig& c = s.config;
  c.tool = loadToolParameters(nh);
  // `prior` is documented in the yaml but absent there on purpose: absent = the shared guess.
  if (p.handle().hasParam("prior")) {
    c.prior_mu = p.inRange("prior/mu", 0.0, 1e6);
    c.prior_xi = p.inRange("prior/xi", 0.0, 1e6);
  } else {
    const auto shared = loadFriction(nh, "initial_friction");
    c.prior_mu = shared.mu;
    c.prior_xi = shared.xi;
  }
  c.prior_weight = p.inRange("prior_weight", 1e-9, 1e9);
  c.prior_centre = p.parsed("prior_centre", parsePriorCentre);
  c.prior_loss = p.parsed("prior_loss", parseLossType);
  p.inRangeAll({{"bounds/mu_min", &c.mu_min, 1e-12, 1e6},
                {"bounds/mu_max", &c.mu_max, 1e-12, 1e6},
                {"bounds/xi_min", &c.xi_min, 1e-12, 1e9},
                {"bounds/xi_max", &c.xi_max, 1e-12, 1e9}});
  c.loss = p.parsed("loss/type", parseLossType);
  p.inRangeAll({{"loss/scale", &c.loss_scale, 1e-6, 10.0}, {"angle_sigma", &c.angle_sigma, 1e-6, 1.0}});
  c.finger_sigma = loadFingerSigma(nh);  // shared with the planner (config/tool.yaml)
  c.max_iterations = p.intInRange("max_iterations", 1, 10000);
  p.inRangeAll({{"min_rotation", &c.min_rotation, 0.0, 1.0},
                {"identifiability_log_sigma", &c.identifiability_log_sigma, 1e-6, 100.0}});
  c.limits = loadLimits(nh, p);
  const ReleaseBelief belief = loadReleaseBelief(nh);
  c.opening_speed = belief.stop.opening_speed;
  c.min_release_slip = p.inRange("stage1_slip/min_measured", 0.0, 1.0);
  // Read whatever release/ramp_slip says (an unread key is refused at start-up).
  const bool model_unmeasured = p.require<bool>("stage1_slip/model_unmeasured");
  c.ramp_slip = belief.ramp_slip && model_unmeasured;
  try {
    c.validate();  // the cross-checks: bounds ordered, prior inside them
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters of " + p.handle().getNamespace() + ": " + e.what());
  }
  s.observations_file = p.require<std::string>("observations_file");
  s.default_stop_deceleration = belief.stop.deceleration;
  return s;
}

}  // namespace baxter_pivoting
