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

// The checks below sit on hot paths (every simulated pivot validates its inputs): the message is
// built only when the check fails, never on success.
inline void requireFinite(double x, const std::string& name) {
  if (!std::isfinite(x)) throw std::invalid_argument(name + " must be finite (got " + formatNumber(x) + ")");
}

inline void requirePositive(double x, const std::string& name) {
  requireFinite(x, name);
  if (!(x > 0.0)) throw std::invalid_argument(name + " must be > 0 (got " + formatNumber(x) + ")");
}

inline void requireNonNegative(double x, const std::string& name) {
  requireFinite(x, name);
  if (!(x >= 0.0)) throw std::invalid_argument(name + " must be >= 0 (got " + formatNumber(x) + ")");
}

/// lo <= x <= hi, both ends included.
inline void requireInRange(double x, double lo, double hi, const std::string& name) {
  requireFinite(x, name);
  if (!(x >= lo && x <= hi))
    throw std::invalid_argument(name + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " +
                                formatNumber(x) + ")");
}

// The same for a name given as a literal: no std::string is made unless the check fails.
inline void requireFinite(double x, const char* name) {
  if (!std::isfinite(x)) requireFinite(x, std::string(name));
}
inline void requirePositive(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0.0)) requirePositive(x, std::string(name));
}
inline void requireNonNegative(double x, const char* name) {
  if (!(std::isfinite(x) && x >= 0.0)) requireNonNegative(x, std::string(name));
}
inline void requireInRange(double x, double lo, double hi, const char* name) {
  if (!(std::isfinite(x) && x >= lo && x <= hi)) requireInRange(x, lo, hi, std::string(name));
}

}  // namespace validation
}  // namespace baxter_pivoting
