// Numbers in error messages: the shortest natural form (0.0171, 1e-06, nan), unlike
// std::to_string's fixed six decimals, so a message quotes the value the user gave.
#pragma once

#include <sstream>
#include <string>
#include <type_traits>

namespace baxter_pivoting {

inline std::string formatNumber(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// Measured values in log lines, results and aborts: `significant` digits (0.7912 rad, 20.44 rad/s),
/// the one short form every message uses.
inline std::string formatShort(double x, int significant = 4) {
  std::ostringstream os;
  os.precision(significant);
  os << x;
  return os.str();
}

/// Counts, ids, indices and sizes: every digit (the double overload would round 1234567 to 1.23457e+06).
template <typename T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
std::string formatNumber(T x) {
  return std::to_string(x);
}

}  // namespace baxter_pivoting
