#!/usr/bin/python3
"""sim_baxter's head, IO and navigators as Rethink's SDK 1.2 programs use them (clients written for
these tests, after baxter_interface's Head, DigitalIO, AnalogIO and Navigator): the head pans to
+-1 rad at the commanded speed and within its limits, tf follows head_pan, a nod is reported while
it lasts; the navigator lights are outputs whose state echoes /robot/digital_io/command; inputs
refuse commands and take a test's press through /pivot/sim/set_input; the torso fan follows
/robot/analog_io/command."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from baxter_core_msgs.msg import (AnalogIOState, AnalogIOStates, AnalogOutputCommand, DigitalIOState,
                                  DigitalIOStates, DigitalOutputCommand, HeadPanCommand, HeadState,
                                  NavigatorState)
from baxter_pivoting.srv import SetSimInput
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool

from ros_wait import wait_until

PKG = 'baxter_pivoting'
PAN_TOLERANCE = 0.1396263401  # baxter_interface.settings.HEAD_PAN_ANGLE_TOLERANCE
HEAD_PAN_LIMIT = 1.3963  # the URDF's head_pan limit


class Latest(object):
    """The latest message of each subscribed topic, and every message of one topic while recording."""

    def __init__(self):
        self.lock = threading.Lock()
        self.msgs = {}
        self.subs = []
        self.recorded = {}

    def follow(self, topic, cls):
        def cb(msg, topic=topic):
            with self.lock:
                self.msgs[topic] = msg
                if topic in self.recorded:
                    self.recorded[topic].append(msg)
        self.subs.append(rospy.Subscriber(topic, cls, cb, queue_size=100))

    def get(self, topic):
        with self.lock:
            return self.msgs.get(topic)

    def wait(self, topic, test, what, timeout=5.0):
        wait_until(lambda: topic in self.msgs and test(self.msgs[topic]), what, timeout, self.lock)
        return self.get(topic)


class SimPeripherals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.t = Latest()
        cls.t.follow('/robot/head/head_state', HeadState)
        cls.t.follow('/robot/joint_states', JointState)
        for name in ('left_outer_light', 'left_inner_light', 'left_lower_cuff', 'torso_left_itb_button0',
                     'right_upper_button'):
            cls.t.follow('/robot/digital_io/%s/state' % name, DigitalIOState)
        cls.t.follow('/robot/digital_io_states', DigitalIOStates)
        cls.t.follow('/robot/analog_io/torso_fan/state', AnalogIOState)
        cls.t.follow('/robot/analog_io_states', AnalogIOStates)
        for nav in ('left', 'right', 'torso_left', 'torso_right'):
            cls.t.follow('/robot/navigators/%s_navigator/state' % nav, NavigatorState)
        cls.pan_pub = rospy.Publisher('/robot/head/command_head_pan', HeadPanCommand, queue_size=10)
        cls.nod_pub = rospy.Publisher('/robot/head/command_head_nod', Bool, queue_size=10)
        cls.dio_pub = rospy.Publisher('/robot/digital_io/command', DigitalOutputCommand, queue_size=10)
        cls.aio_pub = rospy.Publisher('/robot/analog_io/command', AnalogOutputCommand, queue_size=10)
        rospy.wait_for_service('/pivot/sim/set_input', 30.0)
        cls.set_input = rospy.ServiceProxy('/pivot/sim/set_input', SetSimInput)
        cls.t.wait('/robot/head/head_state', lambda m: True, 'the head state', timeout=30.0)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)

    def pan_to(self, angle, speed, timeout=10.0):
        """Head.set_pan(angle, speed): re-sends the command at 100 Hz until within the SDK's tolerance."""
        msg = HeadPanCommand(target=angle, speed_ratio=speed, enable_pan_request=HeadPanCommand.REQUEST_PAN_ENABLE)
        start = rospy.get_time()
        deadline = start + timeout
        turning_seen = False
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            s = self.t.get('/robot/head/head_state')
            turning_seen = turning_seen or s.isTurning
            if abs(s.pan - angle) <= PAN_TOLERANCE:
                return rospy.get_time() - start, turning_seen
            self.pan_pub.publish(msg)
            rospy.sleep(0.01)
        self.fail('the head did not reach %.2f rad within %.0f s (pan %.3f)' % (angle, timeout, s.pan))

    def head_yaw(self):
        tr = self.tf.lookup_transform('torso', 'head', rospy.Time(0), rospy.Duration(2.0)).transform.rotation
        return 2.0 * math.atan2(tr.z, tr.w)

    def test_head_pans_to_plus_and_minus_one_radian(self):
        for angle in (1.0, -1.0):
            took, turning = self.pan_to(angle, 1.0)
            self.assertTrue(turning, 'isTurning never set while the head moved')
            s = self.t.wait('/robot/head/head_state', lambda m: not m.isTurning, 'the head to stop')
            self.assertAlmostEqual(s.pan, angle, delta=1e-3)
            self.assertTrue(s.isPanEnabled)
            js = self.t.wait('/robot/joint_states', lambda m: 'head_pan' in m.name, 'head_pan in joint_states')
            self.assertAlmostEqual(js.position[js.name.index('head_pan')], angle, delta=1e-3)
            wait_until(lambda: abs(self.head_yaw() - angle) < 0.01, 'tf torso -> head at %.1f rad' % angle, 5.0,
                       threading.Lock())

    def test_head_speed_follows_the_ratio(self):
        self.pan_to(0.0, 1.0)
        self.t.wait('/robot/head/head_state', lambda m: not m.isTurning, 'the head to stop')
        slow, _ = self.pan_to(1.0, 0.25)
        self.pan_to(0.0, 1.0)
        self.t.wait('/robot/head/head_state', lambda m: not m.isTurning, 'the head to stop')
        fast, _ = self.pan_to(1.0, 1.0)
        max_velocity = rospy.get_param('/pivot/sim_baxter/head/max_velocity')
        print('sim_peripherals: 0 -> 1 rad took %.2f s at ratio 0.25, %.2f s at 1 (max %.1f rad/s)' %
              (slow, fast, max_velocity))
        self.assertGreater(slow, 2.0 * fast)
        self.assertGreater(slow, (1.0 - PAN_TOLERANCE) / (0.25 * max_velocity) - 0.05)

    def test_head_stops_at_its_limit(self):
        # head_wobbler.py asks for angles up to 1.5 rad and waits to be within the tolerance.
        self.pan_to(1.5, 1.0)
        s = self.t.wait('/robot/head/head_state', lambda m: not m.isTurning, 'the head to stop')
        self.assertAlmostEqual(s.pan, HEAD_PAN_LIMIT, delta=1e-3)

    def test_head_nods_for_a_while(self):
        self.t.wait('/robot/head/head_state', lambda m: not m.isNodding, 'no nod')
        start = rospy.get_time()
        # Head.command_nod(): true until nodding, then false until the nod ends.
        while not self.t.get('/robot/head/head_state').isNodding:
            self.nod_pub.publish(True)
            rospy.sleep(0.01)
            self.assertLess(rospy.get_time() - start, 5.0, 'the nod never started')
        begun = rospy.get_time()
        while self.t.get('/robot/head/head_state').isNodding:
            self.nod_pub.publish(False)
            rospy.sleep(0.01)
            self.assertLess(rospy.get_time() - begun, 5.0, 'the nod never ended')
        lasted = rospy.get_time() - begun
        duration = rospy.get_param('/pivot/sim_baxter/head/nod_duration')
        self.assertGreater(lasted, 0.5 * duration)

    def test_lights_are_outputs_that_echo(self):
        topic = '/robot/digital_io/left_outer_light/state'
        s = self.t.wait(topic, lambda m: True, 'the light state')
        self.assertFalse(s.isInputOnly, 'a navigator light must be an output')
        for value in (True, False, True, False):
            self.dio_pub.publish(DigitalOutputCommand(name='left_outer_light', value=value))
            self.t.wait(topic, lambda m, v=value: m.state == (DigitalIOState.ON if v else DigitalIOState.OFF),
                        'left_outer_light %s' % value, timeout=2.0)
            nav = self.t.wait('/robot/navigators/left_navigator/state',
                              lambda m, v=value: m.lights[m.light_names.index('outer')] == v,
                              'the navigator to show the light %s' % value, timeout=2.0)
            self.assertFalse(nav.lights[nav.light_names.index('inner')])

    def test_inputs_refuse_commands_and_take_presses(self):
        topic = '/robot/digital_io/left_lower_cuff/state'
        s = self.t.wait(topic, lambda m: True, 'the cuff state')
        self.assertTrue(s.isInputOnly)
        self.dio_pub.publish(DigitalOutputCommand(name='left_lower_cuff', value=True))
        rospy.sleep(0.3)
        self.assertEqual(self.t.get(topic).state, DigitalIOState.UNPRESSED, 'an input followed a command')
        r = self.set_input('left_lower_cuff', 1.0)
        self.assertTrue(r.success, r.message)
        self.t.wait(topic, lambda m: m.state == DigitalIOState.PRESSED, 'the cuff pressed', timeout=2.0)
        r = self.set_input('left_lower_cuff', 0.0)
        self.assertTrue(r.success, r.message)
        self.t.wait(topic, lambda m: m.state == DigitalIOState.UNPRESSED, 'the cuff released', timeout=2.0)
        # A navigator button and its wheel.
        self.assertTrue(self.set_input('torso_left_itb_button0', 1.0).success)
        self.t.wait('/robot/navigators/torso_left_navigator/state', lambda m: m.buttons[0],
                    'the torso navigator button 0', timeout=2.0)
        self.assertTrue(self.set_input('torso_left_itb_button0', 0.0).success)
        self.assertTrue(self.set_input('right_itb_wheel', 17.0).success)
        self.t.wait('/robot/navigators/right_navigator/state', lambda m: m.wheel == 17, 'the wheel at 17',
                    timeout=2.0)
        # Refused, with a reason, changing nothing.
        for name, value in (('left_outer_light', 1.0), ('no_such_input', 1.0), ('left_lower_cuff', 0.5),
                            ('right_itb_wheel', 300.0)):
            r = self.set_input(name, value)
            self.assertFalse(r.success, '%s = %s was taken' % (name, value))
            self.assertTrue(r.message)
        self.assertEqual(self.t.get('/robot/navigators/right_navigator/state').wheel, 17)

    def test_torso_fan_follows_its_command(self):
        topic = '/robot/analog_io/torso_fan/state'
        s = self.t.wait(topic, lambda m: True, 'the fan state')
        self.assertFalse(s.isInputOnly)
        for value in (0, 50, 100, 0):
            self.aio_pub.publish(AnalogOutputCommand(name='torso_fan', value=value))
            self.t.wait(topic, lambda m, v=value: m.value == v, 'the fan at %d' % value, timeout=2.0)
        states = self.t.wait('/robot/analog_io_states', lambda m: 'torso_fan' in m.names, 'analog_io_states')
        self.assertIn('left_hand_range', states.names)

    def test_aggregate_states_name_every_component(self):
        s = self.t.wait('/robot/digital_io_states', lambda m: len(m.names) > 0, 'digital_io_states')
        for name in ('left_lower_cuff', 'right_shoulder_button', 'left_inner_light', 'torso_right_outer_light',
                     'right_itb_button2'):
            self.assertIn(name, s.names)
        self.assertEqual(len(s.names), len(s.states))


if __name__ == '__main__':
    rospy.init_node('test_sim_peripherals')
    rostest.rosrun(PKG, 'sim_peripherals', SimPeripherals)
