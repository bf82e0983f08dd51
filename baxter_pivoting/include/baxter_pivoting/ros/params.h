// Parameter reading shared by the nodes (ROS side only; the core never includes this).
// Nodes read their parameters once at start-up; a missing or invalid one throws
// ParameterError naming it, and the node's main() prints it and exits non-zero.
#pragma once

#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
template <typename T>
const char* expectedParamType() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a list or map of the expected types";
}

/// A parameter that is set but not of type T: named, with what it holds. A string where a number
/// belongs is most often YAML 1.1 reading a number without a decimal point (2e-05) as a string:
/// the message says so.
template <typename T>
ParameterError wrongParamType(const ros::NodeHandle& nh, const std::string& name) {
  XmlRpc::XmlRpcValue v;
  std::string got = "another type";
  if (nh.getParam(name, v)) {
    switch (v.getType()) {
      case XmlRpc::XmlRpcValue::TypeString: got = "the string \"" + static_cast<std::string&>(v) + "\""; break;
      case XmlRpc::XmlRpcValue::TypeBoolean: got = "a boolean"; break;
      case XmlRpc::XmlRpcValue::TypeInt: got = "an integer"; break;
      case XmlRpc::XmlRpcValue::TypeDouble: got = "a number"; break;
      case XmlRpc::XmlRpcValue::TypeArray: got = "a list"; break;
      case XmlRpc::XmlRpcValue::TypeStruct: got = "a map"; break;
      default: break;
    }
  }
  std::string message = "parameter " + nh.resolveName(name) + " must be " + expectedParamType<T>() + " (got " + got + ")";
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString && std::is_floating_point_v<T>)
    message += "; YAML 1.1 reads a number without a decimal point, such as 2e-05, as a string: write 2.0e-05";
  return ParameterError(message);
}

/// Reads `name` into `value`: true when set, false when not; set but not of type T, refused.
template <typename T>
bool readParam(const ros::NodeHandle& nh, const std::string& name, T& value) {
  if (nh.getParam(name, value)) return true;
  if (nh.hasParam(name)) throw wrongParamType<T>(nh, name);
  return false;
}
}  // namespace detail

/// The parameter `name` (resolved in `nh`), which must exist and be of type T.
template <typename T>
T requireParam(const ros::NodeHandle& nh, const std::string& name) {
  T value;
  if (!detail::readParam(nh, name, value)) throw ParameterError("missing parameter " + nh.resolveName(name));
  return value;
}

/// The parameter `name`, or `fallback` when it is not set; set but of another type, refused.
template <typename T>
T optionalParam(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  T value;
  return detail::readParam(nh, name, value) ? value : fallback;
}

/// A finite double parameter inside [lo, hi].
inline double requireParamInRange(const ros::NodeHandle& nh, const std::string& name, double lo, double hi) {
  const double v = requireParam<double>(nh, name);
  if (!std::isfinite(v) || v < lo || v > hi)
    throw ParameterError("parameter " + nh.resolveName(name) + " = " + formatNumber(v) + " is outside [" +
                         formatNumber(lo) + ", " + formatNumber(hi) + "]");
  return v;
}

/// A node's parameters, read through one object that remembers every key it was asked for, so that
/// config/<node>.yaml stays the single source of their meanings and defaults:
/// - after loading, `refuseUnknownKeys()` stops the node at start-up naming any key set under its
///   namespace that nothing read (a misspelt key would otherwise be ignored in silence);
/// - a test loads the yaml alone, runs the node's loader and checks `unknownKeys()` (every yaml key
///   is read) and `fallbacksUsed()` (every key read is in the yaml) are both empty.
/// Ranges stay in the loader, one call or table row per key: `reader.inRange("stage1/cruise_time", 0.0, 2.0)`.
/// Use one reader per namespace (a node's private one; shared /pivot keys are not checked).
class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& nh) : nh_(nh) {}
  const ros::NodeHandle& handle() const { return nh_; }
  /// The full name of `name`, for messages.
  std::string resolve(const std::string& name) const { return nh_.resolveName(name); }

  /// The parameter `name`, which must exist.
  template <typename T>
  T require(const std::string& name) {
    read_.insert(name);
    return requireParam<T>(nh_, name);
  }
  /// The parameter `name`, or `fallback` when it is not set (recorded in fallbacksUsed()).
  template <typename T>
  T optional(const std::string& name, const T& fallback) {
    read_.insert(name);
    T value;
    if (detail::readParam(nh_, name, value)) return value;
    fallbacks_.insert(name);
    return fallback;
  }
  /// A finite double inside [lo, hi].
  double inRange(const std::string& name, double lo, double hi) {
    read_.insert(name);
    return requireParamInRange(nh_, name, lo, hi);
  }
  /// A row of inRangeAll: the key, the field its value goes to, the range.
  struct RangedKey {
    const char* key;
    double* field;
    double lo, hi;
  };
  /// inRange for every row, in order: a yaml group as one table of keys, fields and ranges. A range
  /// that depends on a key read before it needs its own inRange call (the rows are built first).
  void inRangeAll(std::initializer_list<RangedKey> rows) {
    for (const RangedKey& r : rows) *r.field = inRange(r.key, r.lo, r.hi);
  }
  /// require<T> for every {key, field} row, in order.
  template <typename T>
  void requireAll(std::initializer_list<std::pair<const char*, T*>> rows) {
    for (const auto& r : rows) *r.second = require<T>(r.first);
  }
  /// The string parameter `name` turned into a value by `parse` (e.g. an enum's parser); the
  /// std::invalid_argument it throws becomes a ParameterError naming the key.
  template <typename Parse>
  auto parsed(const std::string& name, Parse parse) -> decltype(parse(std::string())) {
    const std::string text = require<std::string>(name);
    try {
      return parse(text);
    } catch (const std::invalid_argument& e) {
      throw ParameterError("parameter " + resolve(name) + ": " + e.what());
    }
  }
  /// An integer inside [lo, hi].
  int intInRange(const std::string& name, int lo, int hi) {
    const int v = require<int>(name);
    if (v < lo || v > hi)
      throw ParameterError("parameter " + resolve(name) + " = " + formatNumber(v) + " is outside [" +
                           formatNumber(lo) + ", " + formatNumber(hi) + "]");
    return v;
  }
  /// Declares `name` (and everything under it) a known key that this node does not read, e.g. the
  /// other arm's start pose in a file that configures both.
  void allow(const std::string& name) { allowed_.insert(name); }

  /// Every key read so far, relative to the handle.
  const std::set<std::string>& keysRead() const { return read_; }
  /// Keys read with optional() that were not set, so that their fallback was used.
  const std::set<std::string>& fallbacksUsed() const { return fallbacks_; }
  /// Keys set on the parameter server under the handle's namespace that were neither read nor
  /// allowed (relative, sorted). A read or allowed key covers the keys below it.
  std::vector<std::string> unknownKeys() const {
    std::vector<std::string> names, unknown;
    if (!ros::param::getParamNames(names)) throw ParameterError("cannot list the parameter server's keys");
    std::string prefix = nh_.getNamespace();
    if (prefix.empty() || prefix.back() != '/') prefix += '/';
    for (const std::string& full : names) {
      if (full.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string key = full.substr(prefix.size());
      if (!covered(key, read_) && !covered(key, allowed_)) unknown.push_back(key);
    }
    std::sort(unknown.begin(), unknown.end());
    return unknown;
  }
  /// Throws ParameterError naming every unknown key (see unknownKeys()).
  void refuseUnknownKeys() const {
    const std::vector<std::string> unknown = unknownKeys();
    if (unknown.empty()) return;
    std::string list;
    for (const std::string& k : unknown) list += (list.empty() ? "" : ", ") + resolve(k);
    throw ParameterError("unknown parameter(s) " + list +
                         " (not read by this node: misspelt, or not in its config yaml)");
  }

 private:
  static bool covered(const std::string& key, const std::set<std::string>& known) {
    for (const std::string& k : known)
      if (key == k || (key.size() > k.size() && key.compare(0, k.size(), k) == 0 && key[k.size()] == '/')) return true;
    return false;
  }

  ros::NodeHandle nh_;
  std::set<std::string> read_, allowed_, fallbacks_;
};

/// `value` once its validate() passed: the core's std::invalid_argument becomes a ParameterError
/// naming the parameter group `name` under `nh` ("parameter /pivot/tool: ...").
template <typename T>
T validated(const ros::NodeHandle& nh, const std::string& name, T value) {
  try {
    value.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + nh.resolveName(name) + ": " + e.what());
  }
  return value;
}

/// The gripper's position mapping shared by every node (config/robot.yaml, /pivot/gripper): the
/// finger separation at 0 % and per percent, each with the one range config/schema.yaml gives it.
struct GripperMappingParams {
  double closed_distance;     ///< m, gripper/closed_distance
  double metres_per_percent;  ///< m/%, gripper/metres_per_percent
};
inline double loadMetresPerPercent(const ros::NodeHandle& nh) {
  return requireParamInRange(nh, "gripper/metres_per_percent", 1e-6, 0.002);
}
inline GripperMappingParams loadGripperMappingParams(const ros::NodeHandle& nh) {
  const double closed = requireParamInRange(nh, "gripper/closed_distance", 0.0, 0.2);
  return {closed, loadMetresPerPercent(nh)};
}

/// The grip as every node believes it (config/tool.yaml, /pivot): the gripper's per-command finger
/// error (m) and the probability of losing the tool a grip may risk.
inline double loadFingerSigma(const ros::NodeHandle& nh) { return requireParamInRange(nh, "finger_sigma", 0.0, 0.01); }
inline double loadMaxContactLoss(const ros::NodeHandle& nh) { return requireParamInRange(nh, "max_contact_loss", 0.0, 1.0); }

/// The shared tool description, `tool/{inertia,mass,radius,d0}` under `nh` (config/tool.yaml,
/// loaded into /pivot), validated by the core.
inline ToolParameters loadToolParameters(const ros::NodeHandle& nh) {
  ToolParameters tool;
  tool.inertia = requireParam<double>(nh, "tool/inertia");
  tool.mass = requireParam<double>(nh, "tool/mass");
  tool.radius = requireParam<double>(nh, "tool/radius");
  tool.d0 = requireParam<double>(nh, "tool/d0");
  return validated(nh, "tool", tool);
}

/// The shared static coefficient `tool/static_friction` (0 = equal to xi), required like the rest of
/// config/tool.yaml.
inline double loadStaticFriction(const ros::NodeHandle& nh) { return requireParam<double>(nh, "tool/static_friction"); }

/// Friction from `<prefix>/{mu,xi}` plus the shared static coefficient `tool/static_friction`.
inline FrictionParameters<double> loadFriction(const ros::NodeHandle& nh, const std::string& prefix) {
  const double mu = requireParam<double>(nh, prefix + "/mu");
  const double xi = requireParam<double>(nh, prefix + "/xi");
  const double gamma = loadStaticFriction(nh);
  return validated(nh, prefix, FrictionParameters<double>::withStaticOrXi(mu, xi, gamma));
}

}  // namespace baxter_pivoting
