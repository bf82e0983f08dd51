// The simulated Baxter's head, IO and navigators (see sim_baxter_peripherals.h).
#include "sim_baxter_peripherals.h"

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {

// NavigatorState's names: the buttons are <nav>_itb_button0..2 among the digital inputs, the lights
// <nav>_inner_light and <nav>_outer_light among the outputs (baxter_interface's Navigator looks the
// lights up by these names).
const std::vector<std::string> kButtonNames{"button0", "button1", "button2"};
const std::vector<std::string> kLightNames{"inner", "outer"};

DigitalIOState digitalState(const SimDigitalComponent& c) {
  DigitalIOState s;
  s.state = c.state ? DigitalIOState::PRESSED : DigitalIOState::UNPRESSED;
  s.isInputOnly = c.input_only;
  return s;
}

}  // namespace

SimBaxterPeripherals::SimBaxterPeripherals(ros::NodeHandle& nh, const SimHeadConfig& head, bool report_head_pan)
    : head_(head), report_head_pan_(report_head_pan) {
  head_state_pub_ = nh.advertise<HeadState>("/robot/head/head_state", 10);
  head_pan_sub_ = nh.subscribe("/robot/head/command_head_pan", 10, &SimBaxterPeripherals::onHeadPan, this);
  head_nod_sub_ = nh.subscribe("/robot/head/command_head_nod", 10, &SimBaxterPeripherals::onHeadNod, this);
  for (const auto& kv : io_.digital())
    digital_pubs_[kv.first] = nh.advertise<DigitalIOState>("/robot/digital_io/" + kv.first + "/state", 1, true);
  for (const auto& kv : io_.analog())
    analog_pubs_[kv.first] = nh.advertise<AnalogIOState>("/robot/analog_io/" + kv.first + "/state", 1, true);
  for (const std::string& nav : SimIo::navigatorNames())
    navigator_pubs_[nav] = nh.advertise<NavigatorState>("/robot/navigators/" + nav + "_navigator/state", 1, true);
  digital_states_pub_ = nh.advertise<DigitalIOStates>("/robot/digital_io_states", 1, true);
  analog_states_pub_ = nh.advertise<AnalogIOStates>("/robot/analog_io_states", 1, true);
  navigator_states_pub_ = nh.advertise<NavigatorStates>("/robot/navigators/navigator_states", 1, true);
  digital_command_sub_ =
      nh.subscribe("/robot/digital_io/command", 10, &SimBaxterPeripherals::onDigitalCommand, this);
  analog_command_sub_ = nh.subscribe("/robot/analog_io/command", 10, &SimBaxterPeripherals::onAnalogCommand, this);
  set_input_srv_ = nh.advertiseService("sim/set_input", &SimBaxterPeripherals::onSetInput, this);
  std::lock_guard<std::mutex> lock(mutex_);
  publishIoLocked();
}

void SimBaxterPeripherals::step(double dt, double now, bool enabled) {
  std::lock_guard<std::mutex> lock(mutex_);
  now_ = now;
  head_.step(dt, now, enabled);
}

void SimBaxterPeripherals::appendJointStates(sensor_msgs::JointState* js) {
  if (!report_head_pan_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  js->name.push_back("head_pan");
  js->position.push_back(head_.pan());
  js->velocity.push_back(head_.panVelocity());
  js->effort.push_back(0.0);
}

void SimBaxterPeripherals::publishFast(const ros::Time&) {
  HeadState s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s.pan = static_cast<float>(head_.pan());
    s.isTurning = head_.turning();
    s.isNodding = head_.nodding();
    s.isPanEnabled = head_.panEnabled();
  }
  head_state_pub_.publish(s);
}

void SimBaxterPeripherals::publishSlow(const ros::Time&) {
  std::lock_guard<std::mutex> lock(mutex_);
  publishIoLocked();
}

void SimBaxterPeripherals::publishIoLocked() {
  DigitalIOStates all_digital;
  for (const auto& kv : io_.digital()) {
    const DigitalIOState s = digitalState(kv.second);
    digital_pubs_.at(kv.first).publish(s);
    all_digital.names.push_back(kv.first);
    all_digital.states.push_back(s);
  }
  digital_states_pub_.publish(all_digital);
  AnalogIOStates all_analog;
  for (const auto& kv : io_.analog()) {
    AnalogIOState s;
    s.timestamp = ros::Time::now();
    s.value = kv.second.value;
    s.isInputOnly = kv.second.input_only;
    analog_pubs_.at(kv.first).publish(s);
    all_analog.names.push_back(kv.first);
    all_analog.states.push_back(s);
  }
  analog_states_pub_.publish(all_analog);
  NavigatorStates all_navigators;
  for (const std::string& nav : SimIo::navigatorNames()) {
    const SimNavigatorState n = io_.navigator(nav);
    NavigatorState s;
    s.button_names = kButtonNames;
    s.buttons.assign(n.buttons.begin(), n.buttons.end());
    s.wheel = static_cast<std::uint8_t>(n.wheel);
    s.light_names = kLightNames;
    s.lights.assign(n.lights.begin(), n.lights.end());
    navigator_pubs_.at(nav).publish(s);
    all_navigators.names.push_back(nav);
    all_navigators.states.push_back(s);
  }
  navigator_states_pub_.publish(all_navigators);
}

void SimBaxterPeripherals::onHeadPan(const HeadPanCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = head_.commandPan(msg->target, msg->speed_ratio, msg->enable_pan_request);
  if (!error.empty()) ROS_ERROR_THROTTLE(1.0, "sim_baxter: /robot/head/command_head_pan dropped: %s", error.c_str());
}

void SimBaxterPeripherals::onHeadNod(const std_msgs::Bool::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  head_.commandNod(msg->data, now_);
}

void SimBaxterPeripherals::onDigitalCommand(const DigitalOutputCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = io_.setDigitalOutput(msg->name, msg->value);
  if (!error.empty()) {
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: /robot/digital_io/command dropped: %s", error.c_str());
    return;
  }
  publishIoLocked();
}

void SimBaxterPeripherals::onAnalogCommand(const AnalogOutputCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = io_.setAnalogOutput(msg->name, msg->value);
  if (!error.empty()) {
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: /robot/analog_io/command dropped: %s", error.c_str());
    return;
  }
  publishIoLocked();
}

bool SimBaxterPeripherals::onSetInput(SetSimInput::Request& req, SetSimInput::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = io_.inject(req.name, req.value);
  res.success = error.empty();
  res.message = error.empty() ? req.name + " set to " + formatNumber(req.value) : error;
  if (res.success) publishIoLocked();
  return true;
}

}  // namespace baxter_pivoting
