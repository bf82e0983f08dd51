// Text helpers the pivot session's source files share (private to src/core/execution/).
#pragma once

#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <string>

namespace baxter_pivoting {
namespace session_text {

// Longest quote of another node's message in a result.
constexpr std::size_t kEchoedMessage = 300;

// A log line as printf formats it.
inline std::string formatted(const char* format, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

}  // namespace session_text
}  // namespace baxter_pivoting
