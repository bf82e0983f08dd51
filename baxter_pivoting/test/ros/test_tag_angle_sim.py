#!/usr/bin/python3
"""tag_angle on the simulated Baxter's camera.

Default: over a sweep of still tool angles in 0..1.75 rad (set with /pivot/sim/set_tool_angle),
measure_angle matches /pivot/sim/true_angle; `stationary` is false while the tool turns and true
after it stops. With --out-of-view (the launch moved the camera away from the tag): tool_angle
reports no detection and no angle, and measure_angle fails cleanly."""
import math
import sys
import threading
import unittest

import rospy
import rostest
from std_msgs.msg import Float64

from baxter_pivoting.msg import ToolAngle
from ros_wait import wait_until
from baxter_pivoting.srv import MeasureAngle, SetToolAngle

WAIT = 30.0      # s, bound on every wait for the system (the simulator starts in a few seconds)
ACCURACY = 0.01  # rad per still measurement (the bench's goal: 0.005 mean, 0.02 max)


class SimFixture(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.true_angle = None
        cls.messages = []
        rospy.Subscriber("/pivot/sim/true_angle", Float64, cls.on_truth)
        rospy.Subscriber("/pivot/tool_angle", ToolAngle, cls.on_angle)
        rospy.wait_for_service("/pivot/measure_angle", timeout=WAIT)
        rospy.wait_for_service("/pivot/sim/set_tool_angle", timeout=WAIT)
        cls.measure = rospy.ServiceProxy("/pivot/measure_angle", MeasureAngle)
        cls.set_angle = rospy.ServiceProxy("/pivot/sim/set_tool_angle", SetToolAngle)
        cls.wait_for(lambda: cls.true_angle is not None and len(cls.messages) > 0, "the first camera frames")

    @classmethod
    def on_truth(cls, msg):
        with cls.lock:
            cls.true_angle = msg.data

    @classmethod
    def on_angle(cls, msg):
        with cls.lock:
            cls.messages.append(msg)

    @classmethod
    def wait_for(cls, condition, what, timeout=WAIT):
        wait_until(condition, what, timeout, lock=cls.lock, period=0.01)

    def put_tool_at(self, angle):
        res = self.set_angle(angle)
        self.assertTrue(res.success, res.message)
        self.wait_for(lambda: abs(self.true_angle - angle) < 1e-6, "the true angle %.3f" % angle)


class TagAngleSimTest(SimFixture):
    def test_a_still_sweep_matches_true_angle(self):
        for k in range(8):
            angle = 0.25 * k  # 0 .. 1.75 rad
            self.put_tool_at(angle)
            res = self.measure(5.0)
            self.assertTrue(res.success, "at %.2f rad: %s" % (angle, res.message))
            with self.lock:
                truth = self.true_angle
            rospy.loginfo("sim still at %.4f rad: measured %.5f (spread %.5f, %d samples)", truth, res.angle,
                          res.spread, res.samples)
            self.assertLess(abs(res.angle - truth), ACCURACY, "measured %.4f, true %.4f" % (res.angle, truth))
            self.assertGreaterEqual(res.samples, 5)

    def test_b_stationary_false_while_turning_true_after(self):
        self.put_tool_at(0.2)
        self.wait_for(lambda: self.messages[-1].stationary, "a still tool at 0.2 rad", timeout=5.0)
        with self.lock:
            start = len(self.messages)
        # Turn the tool at 1 rad/s: 0.02 rad every 20 ms up to 1.2 rad.
        angle = 0.2
        rate = rospy.Rate(50)
        while angle < 1.2 - 1e-9 and not rospy.is_shutdown():
            angle = min(1.2, angle + 0.02)
            self.set_angle(angle)
            rate.sleep()
        with self.lock:
            end = len(self.messages)
            during = [m for m in self.messages[start:end] if m.detected and 0.3 < m.angle < 1.1]
        self.assertGreater(len(during), 5, "frames measured while turning")
        self.assertFalse(any(m.stationary for m in during), "stationary while the tool turned")
        self.wait_for(lambda: self.messages[-1].stationary, "stationary after the stop", timeout=5.0)
        with self.lock:
            last = self.messages[-1]
        self.assertLess(abs(last.angle - 1.2), ACCURACY)


class TagAngleSimOutOfViewTest(SimFixture):
    def test_not_detected_and_measure_fails_cleanly(self):
        self.put_tool_at(0.5)
        with self.lock:
            start = len(self.messages)
        self.wait_for(lambda: len(self.messages) > start + 10, "frames")
        with self.lock:
            seen = self.messages[start:]
        self.assertFalse(any(m.detected for m in seen))
        self.assertTrue(all(math.isnan(m.angle) and m.tag_id == -1 and not m.stationary for m in seen))
        res = self.measure(1.0)
        self.assertFalse(res.success)
        self.assertIn("not seen", res.message)
        self.assertTrue(math.isnan(res.angle))


if __name__ == "__main__":
    rospy.init_node("test_tag_angle_sim")
    out_of_view = "--out-of-view" in sys.argv
    rostest.rosrun("baxter_pivoting", "test_tag_angle_sim_out_of_view" if out_of_view else "test_tag_angle_sim",
                   TagAngleSimOutOfViewTest if out_of_view else TagAngleSimTest)
