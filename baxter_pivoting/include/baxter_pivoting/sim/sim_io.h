// Baxter's digital and analog IO and its four navigators as the simulated robot models them: the
// components Rethink's SDK 1.2 programs open by name (baxter_interface DigitalIO, AnalogIO,
// Navigator), each an input or an output as on the robot.
//  - Digital inputs: per arm the cuff (<side>_lower_cuff), its two buttons (<side>_upper_button,
//    <side>_lower_button) and the shoulder button; per navigator (left, right, torso_left,
//    torso_right) its three buttons <nav>_itb_button0..2 (the wheel's press, the one above, the
//    one below).
//  - Digital outputs: per navigator its inner and outer light (<nav>_inner_light, <nav>_outer_light):
//    /robot/digital_io/command sets them, and their state echoes.
//  - Analog: the torso fan (torso_fan, an output 0..100 %) and the hand range sensors
//    (<side>_hand_range, inputs; 65535 = nothing in range, as the robot reads with no object).
//  - Navigators: the wheel (0..255, wrapping) with the buttons and lights above.
// Nothing here presses a button by itself: the sim has no person at the robot. inject() is how a
// test (the node's /pivot/sim/set_input service) plays one. ROS-free; the node translates messages.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace baxter_pivoting {

struct SimDigitalComponent {
  bool state = false;  ///< pressed / on
  bool input_only = true;
};

struct SimAnalogComponent {
  double value = 0.0;
  bool input_only = true;
  double lower = 0.0, upper = 100.0;  ///< the values it takes
};

/// One navigator's state (NavigatorState): buttons 0..2, the wheel, the inner and outer light.
struct SimNavigatorState {
  std::array<bool, 3> buttons{{false, false, false}};
  unsigned wheel = 0;  ///< 0..255
  std::array<bool, 2> lights{{false, false}};  ///< inner, outer
};

class SimIo {
 public:
  /// The robot's components, all released, off or at rest.
  SimIo();

  /// The navigators' names, as the robot's topics use them.
  static const std::vector<std::string>& navigatorNames();

  /// /robot/digital_io/command: an empty string when taken, else why not (unknown name, an input).
  std::string setDigitalOutput(const std::string& name, bool value);
  /// /robot/analog_io/command: likewise, and the value must lie in the component's range.
  std::string setAnalogOutput(const std::string& name, double value);
  /// A test's press: a digital input (value 0 or 1), an analog input (in its range), or a
  /// navigator's wheel (`<nav>_itb_wheel`, 0..255). Outputs are refused: they are set by command.
  std::string inject(const std::string& name, double value);

  const std::map<std::string, SimDigitalComponent>& digital() const { return digital_; }
  const std::map<std::string, SimAnalogComponent>& analog() const { return analog_; }
  /// Throws std::out_of_range for a name not in navigatorNames().
  SimNavigatorState navigator(const std::string& name) const;

 private:
  std::map<std::string, SimDigitalComponent> digital_;
  std::map<std::string, SimAnalogComponent> analog_;
  std::map<std::string, unsigned> wheels_;
};

}  // namespace baxter_pivoting
