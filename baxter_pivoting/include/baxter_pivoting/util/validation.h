// Argument checks for the core's validate() functions and entry points: one place for the rule and
// the wording, so every refusal reads the same ("<name> must be > 0 (got -1)"). Each throws
// std::invalid_argument; the nodes turn it into a start-up error or a refused request.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace validation {

/// Throws `what` (prefixed by `context`, when given) unless ok.
inline void require(bool ok, const std::string& what, const std::string& context = "") {
  if (!ok) throw std::invalid_argument(context.empty() ? what : context + ": " + what);
}

inline bool isPositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

inline void requireFinite(double x, const std::string& name) {
  require(std::isfinite(x), name + " must be finite (got " + formatNumber(x) + ")");
}

inline void requirePositive(double x, const std::string& name) {
  requireFinite(x, name);
  require(x > 0.0, name + " must be > 0 (got " + formatNumber(x) + ")");
}

inline void requireNonNegative(double x, const std::string& name) {
  requireFinite(x, name);
  require(x >= 0.0, name + " must be >= 0 (got " + formatNumber(x) + ")");
}

/// lo <= x <= hi, both ends included.
inline void requireInRange(double x, double lo, double hi, const std::string& name) {
  requireFinite(x, name);
  require(x >= lo && x <= hi,
          name + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " + formatNumber(x) + ")");
}

}  // namespace validation
}  // namespace baxter_pivoting
