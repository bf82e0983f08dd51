#!/usr/bin/python3
"""What Rethink's joint trajectory action server (SDK 1.2) needs from sim_baxter, and a minimal
stand-in for it (control_msgs is not packaged for Debian 12, so no FollowJointTrajectory action):
- every digital input an SDK program waits for at start-up is published, repeatedly, typed
  baxter_core_msgs/DigitalIOState with the robot's md5, released and input-only;
- a trajectory follower written here like the stock server -- it waits for
  /robot/digital_io/<side>_lower_cuff/state (and gives up with the stock message), then drives
  joint_command at 100 Hz -- makes the arm follow a trajectory in raw position mode (the stock
  default 'position_w_id') and in velocity mode (a P controller on the position error, Kp = 2, the
  stock default)."""
import threading
import unittest

import rospy
import rostest
from baxter_core_msgs.msg import DigitalIOState, JointCommand
from sensor_msgs.msg import JointState

PKG = 'baxter_pivoting'
DIGITAL_IO_MD5 = '29d0be3859dae81a66b28f167ecec98c'
INPUTS = ('lower_cuff', 'upper_button', 'lower_button', 'shoulder_button')
JOINTS = ('s0', 's1', 'e0', 'e1', 'w0', 'w1', 'w2')


class TrajectoryFollower(object):
    """The stock server's start-up and control loop, reduced to what touches the robot's topics."""

    def __init__(self, side, mode):
        self.side, self.mode = side, mode
        self.names = ['%s_%s' % (side, j) for j in JOINTS]
        self.lock = threading.Lock()
        self.positions = None
        self.cuff = None
        self.joint_sub = rospy.Subscriber('/robot/joint_states', JointState, self._on_joints, queue_size=5)
        self.cuff_sub = rospy.Subscriber('/robot/digital_io/%s_lower_cuff/state' % side, DigitalIOState,
                                         self._on_cuff, queue_size=5)
        self.pub = rospy.Publisher('/robot/limb/%s/joint_command' % side, JointCommand, queue_size=1,
                                   tcp_nodelay=True)
        # baxter_interface.DigitalIO waits 2 s for the first state, then raises.
        if not self._wait(lambda: self.cuff is not None, 2.0):
            raise IOError('Failed to get current digital_io state from /robot/digital_io/%s_lower_cuff'
                          % side)
        if not self._wait(lambda: self.positions is not None and self.pub.get_num_connections() > 0, 5.0):
            raise IOError('no joint states / joint_command subscriber')

    def _wait(self, cond, timeout):
        deadline = rospy.get_time() + timeout
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            with self.lock:
                if cond():
                    return True
            rospy.sleep(0.01)
        return False

    def _on_joints(self, msg):
        pos = dict(zip(msg.name, msg.position))
        if all(n in pos for n in self.names):
            with self.lock:
                self.positions = [pos[n] for n in self.names]

    def _on_cuff(self, msg):
        with self.lock:
            self.cuff = msg.state == DigitalIOState.PRESSED

    def current(self):
        with self.lock:
            return list(self.positions)

    def _send(self, values):
        if self.mode == 'velocity':
            cmd = JointCommand(mode=JointCommand.VELOCITY_MODE, names=self.names, command=values)
        else:
            cmd = JointCommand(mode=JointCommand.RAW_POSITION_MODE, names=self.names, command=values)
        self.pub.publish(cmd)

    def execute(self, points, duration, settle=3.0, kp=2.0):
        """Follows `points` (joint lists, evenly spaced over `duration` s, linear in between).
        Returns (largest path error, final error), in rad, over all joints."""
        start = rospy.get_time()
        rate = rospy.Rate(100)
        worst = 0.0
        segments = len(points) - 1
        while not rospy.is_shutdown():
            t = min(rospy.get_time() - start, duration)
            u = t / duration * segments
            k = min(int(u), segments - 1)
            f = u - k
            desired = [a + (b - a) * f for a, b in zip(points[k], points[k + 1])]
            error = [d - c for d, c in zip(desired, self.current())]
            worst = max(worst, max(abs(e) for e in error))
            if self.cuff:
                break  # the stock server gives the arm back to the user when the cuff is squeezed
            self._send([kp * e for e in error] if self.mode == 'velocity' else desired)
            if t >= duration:
                if max(abs(e) for e in error) < 0.005 or rospy.get_time() - start > duration + settle:
                    break
            rate.sleep()
        final = max(abs(d - c) for d, c in zip(points[-1], self.current()))
        # exit_control_mode(): hold where the arm is, in position mode.
        self.pub.publish(JointCommand(mode=JointCommand.POSITION_MODE, names=self.names, command=self.current()))
        return worst, final


class SdkTrajectory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.side = rospy.get_param('/pivot/side', 'left')

    def test_digital_inputs_have_the_robots_type_and_md5(self):
        for side in ('left', 'right'):
            for name in INPUTS:
                topic = '/robot/digital_io/%s_%s/state' % (side, name)
                seen = []
                sub = rospy.Subscriber(topic, rospy.AnyMsg, lambda m, seen=seen: seen.append(m))
                deadline = rospy.get_time() + 10.0
                while len(seen) < 3 and rospy.get_time() < deadline and not rospy.is_shutdown():
                    rospy.sleep(0.02)
                sub.unregister()
                self.assertGreaterEqual(len(seen), 3, '%s: not published repeatedly' % topic)
                header = seen[0]._connection_header
                self.assertEqual(header['type'], 'baxter_core_msgs/DigitalIOState', topic)
                self.assertEqual(header['md5sum'], DIGITAL_IO_MD5, topic)
                state = DigitalIOState()
                state.deserialize(seen[-1]._buff)
                self.assertEqual(state.state, DigitalIOState.UNPRESSED, topic)
                self.assertTrue(state.isInputOnly, topic)

    def follow(self, mode, delta):
        server = TrajectoryFollower(self.side, mode)
        q0 = server.current()
        mid = list(q0)
        goal = list(q0)
        for i, d in delta.items():
            mid[i] += d / 2.0
            goal[i] += d
        worst, final = server.execute([q0, mid, goal], duration=2.0)
        moved = max(abs(g - c) for g, c in zip(goal, q0))
        return worst, final, moved

    def test_position_mode_follows(self):
        worst, final, moved = self.follow('position', {3: 0.25, 5: -0.2})
        self.assertGreater(moved, 0.2)
        self.assertLess(final, 0.01, 'raw position mode did not reach the goal')
        self.assertLess(worst, 0.1, 'raw position mode strayed from the path')

    def test_velocity_mode_follows(self):
        worst, final, moved = self.follow('velocity', {1: -0.2, 6: 0.3})
        self.assertGreater(moved, 0.2)
        self.assertLess(final, 0.01, 'velocity mode did not reach the goal')
        # A P controller lags a ramp by rate / Kp: 0.15 rad/s / 2 = 0.075 rad.
        self.assertLess(worst, 0.15, 'velocity mode strayed from the path')

    def test_follower_refuses_without_the_cuff(self):
        # The stand-in waits for the cuff as the stock server does: no such side, no cuff, no start.
        with self.assertRaises(IOError):
            TrajectoryFollower('middle', 'position')


if __name__ == '__main__':
    rospy.init_node('test_sdk_trajectory')
    rostest.rosrun(PKG, 'sdk_trajectory', SdkTrajectory)
