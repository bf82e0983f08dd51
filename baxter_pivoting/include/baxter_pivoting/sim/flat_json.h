// A parser for the one JSON shape Baxter's gripper commands use: a flat object of numbers, e.g.
// {"position": 42.0} or {"velocity": 50.0, "dead_zone": 5.0}. Debian's ROS brings no JSON library;
// anything outside this shape is rejected with a message rather than half-read.
#pragma once

#include <map>
#include <string>

namespace baxter_pivoting {

/// Parses `text` (an empty string counts as {}). Returns false and sets *error on anything that is
/// not a flat object of finite numbers (nested values, strings, booleans, trailing text, NaN).
bool parseFlatJsonNumbers(const std::string& text, std::map<std::string, double>* values, std::string* error);

}  // namespace baxter_pivoting
