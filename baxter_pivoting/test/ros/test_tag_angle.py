#!/usr/bin/python3
"""tag_angle against a rendering camera: measured angles match the ground truth over a sweep of
still tool angles, `stationary` is false while the tool turns and true after it stops, and
measure_angle fails cleanly when the tag is out of view.

The camera is the simulated Baxter's when the launch file provides it, or the package's
tag_test_camera (same topics: camera/image_raw, camera/camera_info, sim/true_angle)."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import Bool, Float64

from baxter_pivoting.msg import ToolAngle
from ros_wait import wait_until
from baxter_pivoting.srv import MeasureAngle

WAIT = 20.0          # s, bound on every wait for the system
ACCURACY = 0.01      # rad per still measurement (the bench's goal is 0.005 mean, 0.02 max)


class TagAngleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.true_angle = None
        cls.messages = []  # (received, ToolAngle, true angle then)
        rospy.Subscriber("/pivot/sim/true_angle", Float64, cls.on_truth)
        rospy.Subscriber("/pivot/tool_angle", ToolAngle, cls.on_angle)
        cls.target = rospy.Publisher(rospy.get_param("~target_topic", "/pivot/tag_test_camera/target_angle"),
                                     Float64, queue_size=1, latch=True)
        cls.visible = rospy.Publisher(rospy.get_param("~visible_topic", "/pivot/tag_test_camera/tag_visible"),
                                      Bool, queue_size=1, latch=True)
        rospy.wait_for_service("/pivot/measure_angle", timeout=WAIT)
        cls.measure = rospy.ServiceProxy("/pivot/measure_angle", MeasureAngle)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.wait_for(lambda: cls.true_angle is not None and len(cls.messages) > 0, "first frames")

    @classmethod
    def on_truth(cls, msg):
        with cls.lock:
            cls.true_angle = msg.data

    @classmethod
    def on_angle(cls, msg):
        with cls.lock:
            cls.messages.append((rospy.get_time(), msg, cls.true_angle))

    @classmethod
    def wait_for(cls, condition, what, timeout=WAIT):
        wait_until(condition, what, timeout, lock=cls.lock, period=0.02)

    def turn_to(self, angle):
        self.visible.publish(Bool(True))
        self.target.publish(Float64(angle))
        self.wait_for(lambda: self.true_angle is not None and abs(self.true_angle - angle) < 1e-9,
                      "the tool at %.3f rad" % angle)

    def test_a_still_sweep_matches_ground_truth(self):
        for angle in [0.0, 0.35, 0.7, 1.05, 1.4, 1.75]:
            self.turn_to(angle)
            res = self.measure(5.0)
            self.assertTrue(res.success, "at %.2f rad: %s" % (angle, res.message))
            rospy.loginfo("still at %.4f rad: measured %.5f (spread %.5f, %d samples)", angle, res.angle, res.spread,
                          res.samples)
            self.assertLess(abs(res.angle - angle), ACCURACY, "measured %.4f for %.4f" % (res.angle, angle))
            self.assertGreaterEqual(res.samples, 5)
            self.assertLessEqual(res.spread, rospy.get_param("/pivot/tag_angle/stillness/threshold"))

    def test_b_stationary_false_while_turning_true_after(self):
        self.turn_to(0.2)
        self.wait_for(lambda: self.messages[-1][1].stationary, "a still tool at 0.2 rad")
        with self.lock:
            start = len(self.messages)
        self.target.publish(Float64(1.6))  # 1.4 rad at 1 rad/s
        self.wait_for(lambda: abs(self.true_angle - 1.6) < 1e-9, "the end of the turn")
        with self.lock:
            during = [m for _, m, truth in self.messages[start:] if m.detected and 0.25 < m.angle < 1.55]
        self.assertGreater(len(during), 5, "frames measured while turning")
        self.assertFalse(any(m.stationary for m in during), "stationary while the tool turned")
        self.assertTrue(any(m.spread > rospy.get_param("/pivot/tag_angle/stillness/threshold") for m in during))
        self.wait_for(lambda: self.messages[-1][1].stationary, "stationary after the stop", timeout=5.0)
        with self.lock:
            last = self.messages[-1][1]
        self.assertLess(abs(last.angle - 1.6), ACCURACY)
        self.assertEqual(last.tag_id, rospy.get_param("/pivot/tag_angle/tag/id"))

    def test_c_measure_fails_cleanly_out_of_view(self):
        self.turn_to(0.5)
        self.visible.publish(Bool(False))
        self.wait_for(lambda: not self.messages[-1][1].detected, "a frame without the tag")
        with self.lock:
            last = self.messages[-1][1]
        self.assertTrue(math.isnan(last.angle), "an angle was made up: %f" % last.angle)
        self.assertFalse(last.stationary)
        self.assertEqual(last.tag_id, -1)
        res = self.measure(1.0)
        self.assertFalse(res.success)
        self.assertIn("not seen", res.message)
        self.assertTrue(math.isnan(res.angle))
        # Back in view the node measures again: the failure left no state behind.
        self.visible.publish(Bool(True))
        res = self.measure(5.0)
        self.assertTrue(res.success, res.message)
        self.assertLess(abs(res.angle - 0.5), ACCURACY)

    def test_d_tool_frame_and_tag_pose_for_rviz(self):
        self.turn_to(0.9)
        self.wait_for(lambda: self.messages[-1][1].stationary, "a still tool at 0.9 rad")
        pose = rospy.wait_for_message("/pivot/tag_pose", PoseStamped, timeout=WAIT)
        self.assertEqual(pose.header.frame_id, "pivot_camera")
        self.assertGreater(pose.pose.position.z, 0.2)  # in front of the camera, about 0.35 m away
        t = self.tf_buffer.lookup_transform("pivot", "tool", rospy.Time(0), rospy.Duration(WAIT)).transform
        self.assertLess(abs(2.0 * math.atan2(t.rotation.z, t.rotation.w) - 0.9), ACCURACY)
        self.assertLess(math.hypot(t.rotation.x, t.rotation.y), 1e-9)  # a rotation about the pivot axis only
        tag = self.tf_buffer.lookup_transform("pivot", "tool_tag", rospy.Time(0), rospy.Duration(WAIT)).transform
        # The tag is 6 cm along the tool (tag_test_camera's tag_radius) at 0.9 rad.
        self.assertLess(math.hypot(tag.translation.x - 0.06 * math.cos(0.9), tag.translation.y - 0.06 * math.sin(0.9)),
                        0.005)

    def test_e_bad_timeout_rejected(self):
        res = self.measure(-1.0)
        self.assertFalse(res.success)
        self.assertIn("timeout", res.message)


if __name__ == "__main__":
    rospy.init_node("test_tag_angle")
    rostest.rosrun("baxter_pivoting", "test_tag_angle", TagAngleTest)
