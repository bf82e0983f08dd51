// Simulated IO and navigators (see sim_io.h).
#include "baxter_pivoting/sim/sim_io.h"

#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

// What the hand's infrared range sensor reads with nothing in range (its maximum).
constexpr double kRangeOutOfRange = 65535.0;

}  // namespace

const std::vector<std::string>& SimIo::navigatorNames() {
  static const std::vector<std::string> names{"left", "right", "torso_left", "torso_right"};
  return names;
}

SimIo::SimIo() {
  for (const std::string side : {"left", "right"}) {
    for (const char* input : {"_lower_cuff", "_upper_button", "_lower_button", "_shoulder_button"})
      digital_[side + input] = SimDigitalComponent{false, true};
    analog_[side + "_hand_range"] = SimAnalogComponent{kRangeOutOfRange, true, 0.0, kRangeOutOfRange};
  }
  for (const std::string& nav : navigatorNames()) {
    for (int b = 0; b < 3; ++b) digital_[nav + "_itb_button" + std::to_string(b)] = SimDigitalComponent{false, true};
    digital_[nav + "_inner_light"] = SimDigitalComponent{false, false};
    digital_[nav + "_outer_light"] = SimDigitalComponent{false, false};
    wheels_[nav] = 0;
  }
  analog_["torso_fan"] = SimAnalogComponent{0.0, false, 0.0, 100.0};
}

std::string SimIo::setDigitalOutput(const std::string& name, bool value) {
  const auto it = digital_.find(name);
  if (it == digital_.end()) return "no digital component '" + name + "'";
  if (it->second.input_only) return "'" + name + "' is an input, not an output";
  it->second.state = value;
  return "";
}

std::string SimIo::setAnalogOutput(const std::string& name, double value) {
  const auto it = analog_.find(name);
  if (it == analog_.end()) return "no analog component '" + name + "'";
  if (it->second.input_only) return "'" + name + "' is an input, not an output";
  if (!(value >= it->second.lower && value <= it->second.upper))
    return "value " + formatNumber(value) + " for '" + name + "' is outside [" + formatNumber(it->second.lower) +
           ", " + formatNumber(it->second.upper) + "]";
  it->second.value = value;
  return "";
}

std::string SimIo::inject(const std::string& name, double value) {
  if (!std::isfinite(value)) return "value must be finite";
  const std::string wheel_suffix = "_itb_wheel";
  if (name.size() > wheel_suffix.size() &&
      name.compare(name.size() - wheel_suffix.size(), wheel_suffix.size(), wheel_suffix) == 0) {
    const auto w = wheels_.find(name.substr(0, name.size() - wheel_suffix.size()));
    if (w == wheels_.end()) return "no navigator wheel '" + name + "'";
    if (!(value >= 0.0 && value <= 255.0) || value != std::floor(value))
      return "a wheel position is a whole number in [0, 255] (got " + formatNumber(value) + ")";
    w->second = static_cast<unsigned>(value);
    return "";
  }
  const auto d = digital_.find(name);
  if (d != digital_.end()) {
    if (!d->second.input_only) return "'" + name + "' is an output: set it with /robot/digital_io/command";
    if (value != 0.0 && value != 1.0) return "a digital input is 0 or 1 (got " + formatNumber(value) + ")";
    d->second.state = value == 1.0;
    return "";
  }
  const auto a = analog_.find(name);
  if (a != analog_.end()) {
    if (!a->second.input_only) return "'" + name + "' is an output: set it with /robot/analog_io/command";
    if (!(value >= a->second.lower && value <= a->second.upper))
      return "value " + formatNumber(value) + " for '" + name + "' is outside [" + formatNumber(a->second.lower) +
             ", " + formatNumber(a->second.upper) + "]";
    a->second.value = value;
    return "";
  }
  return "no input '" + name + "'";
}

SimNavigatorState SimIo::navigator(const std::string& name) const {
  SimNavigatorState s;
  s.wheel = wheels_.at(name);
  for (int b = 0; b < 3; ++b) s.buttons[b] = digital_.at(name + "_itb_button" + std::to_string(b)).state;
  s.lights[0] = digital_.at(name + "_inner_light").state;
  s.lights[1] = digital_.at(name + "_outer_light").state;
  return s;
}

}  // namespace baxter_pivoting
