// Parameter reading shared by the nodes (ROS side only; the core never includes this).
// Nodes read their parameters once at start-up; a missing or invalid one throws
// ParameterError naming it, and the node's main() prints it and exits non-zero.
#pragma once

#include <ros/ros.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

namespace baxter_pivoting {

struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The parameter `name` (resolved in `nh`), which must exist.
template <typename T>
T requireParam(const ros::NodeHandle& nh, const std::string& name) {
  T value;
  if (!nh.getParam(name, value)) throw ParameterError("missing parameter " + nh.resolveName(name));
  return value;
}

/// The parameter `name`, or `fallback` when it is not set.
template <typename T>
T optionalParam(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  T value;
  return nh.getParam(name, value) ? value : fallback;
}

/// A finite double parameter inside [lo, hi].
inline double requireParamInRange(const ros::NodeHandle& nh, const std::string& name, double lo, double hi) {
  const double v = requireParam<double>(nh, name);
  if (!std::isfinite(v) || v < lo || v > hi)
    throw ParameterError("parameter " + nh.resolveName(name) + " = " + std::to_string(v) + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

/// The shared tool description, `tool/{inertia,mass,radius,d0}` under `nh` (config/tool.yaml,
/// loaded into /pivot), validated by the core.
inline ToolParameters loadToolParameters(const ros::NodeHandle& nh) {
  ToolParameters tool;
  tool.inertia = requireParam<double>(nh, "tool/inertia");
  tool.mass = requireParam<double>(nh, "tool/mass");
  tool.radius = requireParam<double>(nh, "tool/radius");
  tool.d0 = requireParam<double>(nh, "tool/d0");
  try {
    tool.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("parameter ") + nh.resolveName("tool") + ": " + e.what());
  }
  return tool;
}

/// Friction from `<prefix>/{mu,xi}` plus the shared static coefficient `tool/static_friction`
/// (0 or absent = equal to xi).
inline FrictionParameters<double> loadFriction(const ros::NodeHandle& nh, const std::string& prefix) {
  const double mu = requireParam<double>(nh, prefix + "/mu");
  const double xi = requireParam<double>(nh, prefix + "/xi");
  const double gamma = optionalParam<double>(nh, "tool/static_friction", 0.0);
  auto friction = FrictionParameters<double>::make(mu, xi, gamma > 0.0 ? gamma : xi);
  try {
    friction.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("parameter ") + nh.resolveName(prefix) + ": " + e.what());
  }
  return friction;
}

}  // namespace baxter_pivoting
