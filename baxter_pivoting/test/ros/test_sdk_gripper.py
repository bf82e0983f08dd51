#!/usr/bin/python3
"""sim_baxter's gripper against a client that behaves like baxter_interface 1.2: blocking calls
re-send the identical command at 100 Hz. Calibrate completes within calibration_time + latency +
0.5 s, go 50 reaches 50 % within the expected travel time, and an opening go on a gripping gripper
clears `gripping` at once. Durations are taken from the state messages' own stamps (the simulator's
clock), so they measure the simulated gripper, not how busy the test machine is."""
import unittest

import rospy
import rostest

from sdk_client import SdkLikeGripper, acked

PKG = 'baxter_pivoting'
MARGIN = 0.5  # s, the allowance on top of the gripper's own times


def stamp(s):
    return s.timestamp.to_sec()


class SdkGripper(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        side = rospy.get_param('/pivot/side', 'left')
        cls.gripper = SdkLikeGripper(side)
        if not cls.gripper.wait_for_state(20.0):
            raise AssertionError('no gripper state from sim_baxter')
        cls.cal_time = rospy.get_param('/pivot/sim_baxter/gripper/calibration_time')
        cls.latency = rospy.get_param('/pivot/sim_baxter/gripper/latency')
        cls.max_speed = rospy.get_param('/pivot/sim_baxter/gripper/max_speed')

    def calibrate(self):
        """Gripper.calibrate(): clear_calibration, then calibrate until calibrated and ready."""
        g = self.gripper
        ok, _, _ = g.command('clear_calibration', test=lambda s: s.calibrated == 0, timeout=2.0)
        self.assertTrue(ok, 'clear_calibration was not taken')
        ok, states, msg = g.command('calibrate', test=lambda s: s.calibrated == 1 and s.ready == 1, timeout=5.0)
        return ok, states, msg

    def test_1_calibrate_completes_while_resent(self):
        ok, states, msg = self.calibrate()
        self.assertTrue(ok, 'calibrate() with 100 Hz re-sends did not complete within 5 s')
        echoed = acked(states, msg)
        self.assertTrue(echoed, 'the state never echoed the calibrate command')
        done = [s for s in echoed if s.calibrated == 1 and s.ready == 1]
        self.assertTrue(done)
        took = stamp(done[0]) - stamp(echoed[0])
        print('sdk_gripper: calibrate took %.3f s (calibration_time %.2f s)' % (took, self.cal_time))
        self.assertLessEqual(took, self.cal_time + self.latency + MARGIN,
                             'calibration took %.2f s (calibration_time %.2f s)' % (took, self.cal_time))
        self.assertGreaterEqual(took, self.cal_time - 0.1, 'calibrated before calibration_time: not simulated?')

    def test_2_go_50_reaches_50_percent(self):
        g = self.gripper
        if g.latest().calibrated != 1:
            self.assertTrue(self.calibrate()[0])
        # The SDK's defaults (configure velocity 50 %) as Gripper() sends them at construction.
        ok, _, _ = g.command('configure', '{"velocity": 50.0, "moving_force": 40.0, "holding_force": 30.0, '
                             '"dead_zone": 5.0}', timeout=2.0)
        self.assertTrue(ok)
        start = g.latest().position
        # The SDK's test holds within the 5 % dead zone; the states of the next 0.6 s show the rest.
        ok, states, msg = g.command('go', '{"position": 50.0}',
                                    test=lambda s: abs(s.position - 50.0) < 5.0 or s.gripping == 1, timeout=5.0,
                                    linger=0.6)
        self.assertTrue(ok, 'command_position(50, block=True) failed with 100 Hz re-sends')
        echoed = acked(states, msg)
        self.assertTrue(echoed)
        self.assertAlmostEqual(g.latest().position, 50.0, delta=0.5)
        arrived = [s for s in echoed if abs(s.position - 50.0) < 0.5]
        self.assertTrue(arrived, 'the fingers never reached 50 %')
        expected = self.latency + abs(50.0 - start) / (self.max_speed * 0.5)
        took = stamp(arrived[0]) - stamp(echoed[0])
        print('sdk_gripper: go 50 took %.3f s (expected %.3f s)' % (took, expected))
        self.assertLessEqual(took, expected + MARGIN, 'go 50 took %.2f s, expected %.2f s' % (took, expected))

    def test_3_opening_go_clears_gripping(self):
        g = self.gripper
        if g.latest().calibrated != 1:
            self.assertTrue(self.calibrate()[0])
        ok, _, _ = g.command('go', '{"position": 0.0}', test=lambda s: s.gripping == 1 and s.moving == 0,
                             timeout=5.0)
        self.assertTrue(ok, 'closing on the tool did not report gripping')
        ok, states, msg = g.command('go', '{"position": 100.0}',
                                    test=lambda s: abs(s.position - 100.0) < 5.0 or s.gripping == 1, timeout=5.0)
        echoed = acked(states, msg)
        self.assertTrue(echoed)
        self.assertEqual(echoed[0].gripping, 0, 'the first state after the opening go still reports gripping')
        self.assertTrue(ok)
        self.assertGreater(g.latest().position, 95.0, 'open(block=True) returned before the fingers opened')
        # Leave the tool held for whatever runs next.
        g.command('go', '{"position": 0.0}', test=lambda s: s.moving == 0, timeout=5.0)

    def test_4_action_server_resends_reach_the_target(self):
        """The SDK's gripper action server (and MoveIt-style gripper control) re-sends go at 20 Hz,
        each time with a new sequence: the fingers must start after one latency and arrive."""
        g = self.gripper
        if g.latest().calibrated != 1:
            self.assertTrue(self.calibrate()[0])
        ok, _, _ = g.command('go', '{"position": 0.0}', test=lambda s: s.moving == 0, timeout=5.0)
        self.assertTrue(ok)
        start_position = g.latest().position
        start = g.latest().timestamp.to_sec()
        deadline = rospy.get_time() + 5.0
        rate = rospy.Rate(20)
        arrived = None
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            s = g.latest()
            if abs(s.position - 100.0) < 0.5:
                arrived = s
                break
            g.command('go', '{"position": 100.0}', block=False)  # a new sequence every time
            rate.sleep()
        self.assertIsNotNone(arrived, 'the fingers stopped at %.2f %% with go re-sent at 20 Hz' % g.latest().position)
        expected = self.latency + abs(100.0 - start_position) / (self.max_speed * 0.5)
        took = stamp(arrived) - start
        print('sdk_gripper: go 100 re-sent at 20 Hz took %.3f s (expected %.3f s)' % (took, expected))
        self.assertLessEqual(took, expected + MARGIN)
        g.command('go', '{"position": 0.0}', test=lambda s: s.moving == 0, timeout=5.0)


if __name__ == '__main__':
    rospy.init_node('test_sdk_gripper')
    rostest.rosrun(PKG, 'sdk_gripper', SdkGripper)
