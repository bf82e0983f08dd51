#!/usr/bin/python3
"""tag_angle names what is missing: the camera transform, the camera, camera_info; it never
publishes an angle then; and it exits at start-up naming a bad parameter."""
import math
import subprocess
import unittest

import roslib.packages
import rospy
import rostest

from baxter_pivoting.msg import ToolAngle
from baxter_pivoting.srv import MeasureAngle

WAIT = 20.0


def measure(ns, timeout=1.0):
    rospy.wait_for_service("/%s/measure_angle" % ns, timeout=WAIT)
    return rospy.ServiceProxy("/%s/measure_angle" % ns, MeasureAngle)(timeout)


class TagAngleFailureTest(unittest.TestCase):
    def test_no_transform_is_named(self):
        msg = rospy.wait_for_message("/notf/tool_angle", ToolAngle, timeout=WAIT)
        self.assertFalse(msg.detected)
        self.assertTrue(math.isnan(msg.angle))
        res = measure("notf")
        self.assertFalse(res.success)
        self.assertIn("no transform", res.message)
        self.assertIn("notf_camera", res.message)
        self.assertIn("pivot", res.message)

    def test_no_camera_is_named(self):
        res = measure("blind")
        self.assertFalse(res.success)
        self.assertIn("no camera", res.message)
        self.assertIn("/blind/camera/image_raw", res.message)
        self.assertTrue(math.isnan(res.angle))

    def test_no_camera_info_is_named(self):
        # Let the camera connect and publish images first.
        rospy.wait_for_message("/noinfo/camera/image_raw", rospy.AnyMsg, timeout=WAIT)
        res = measure("noinfo", timeout=3.0)
        self.assertFalse(res.success)
        self.assertIn("camera_info", res.message)
        self.assertIn("/noinfo/camera/camera_info", res.message)

    def run_node(self, name):
        binary = roslib.packages.find_node("baxter_pivoting", "tag_angle")[0]
        return subprocess.run([binary, "__name:=" + name], capture_output=True, text=True, timeout=WAIT)

    def test_bad_parameters_stop_the_node_naming_them(self):
        for name, parameter in [("bad_id", "/bad_id/tag/id"), ("bad_family", "/bad_family/tag"),
                                ("bad_window", "/bad_window/stillness/window"),
                                ("not_configured", "/not_configured/tag/family")]:
            done = self.run_node(name)
            self.assertEqual(done.returncode, 1, "%s: %s" % (name, done.stderr))
            self.assertIn(parameter, done.stdout + done.stderr)


if __name__ == "__main__":
    rospy.init_node("test_tag_angle_failures")
    rostest.rosrun("baxter_pivoting", "test_tag_angle_failures", TagAngleFailureTest)
