// Numbers in error messages: the shortest natural form (0.0171, 1e-06, nan), unlike
// std::to_string's fixed six decimals, so a message quotes the value the user gave.
#pragma once

#include <sstream>
#include <string>

namespace baxter_pivoting {

inline std::string formatNumber(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace baxter_pivoting
