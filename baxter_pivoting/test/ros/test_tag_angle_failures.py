#!/usr/bin/python3
"""tag_angle names what is missing: the camera transform, the camera, camera_info; it never
publishes an angle then; and it exits at start-up naming a bad parameter."""
import math
import subprocess
import threading
import time
import unittest
import xmlrpc.client

import rosgraph

import roslib.packages
import rospy
import rostest

from sensor_msgs.msg import CameraInfo, Image

from baxter_pivoting.msg import ToolAngle
from baxter_pivoting.srv import MeasureAngle

WAIT = 20.0


def measure(ns, timeout=1.0):
    rospy.wait_for_service("/%s/measure_angle" % ns, timeout=WAIT)
    return rospy.ServiceProxy("/%s/measure_angle" % ns, MeasureAngle)(timeout)


def rss_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS for pid %d" % pid)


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

    def test_an_oversized_frame_is_refused_and_its_memory_released(self):
        # The case: one 4000x3000 frame left tag_angle 54 MB larger for good.
        image_pub = rospy.Publisher("/big/camera/image_raw", Image, queue_size=1)
        info_pub = rospy.Publisher("/big/camera/camera_info", CameraInfo, queue_size=1)
        angles = []
        sub = rospy.Subscriber("/big/tool_angle", ToolAngle, angles.append)
        deadline = time.time() + WAIT
        while (image_pub.get_num_connections() == 0 or info_pub.get_num_connections() == 0) and time.time() < deadline:
            time.sleep(0.05)
        rospy.wait_for_service("/big/measure_angle", timeout=WAIT)
        uri = rosgraph.Master("/test_tag_angle_failures").lookupNode("/big/tag_angle")
        pid = xmlrpc.client.ServerProxy(uri).getPid("/test_tag_angle_failures")[2]
        before = rss_kb(pid)
        width, height = 4000, 3000

        def publish_frames(count):
            for _ in range(count):
                stamp = rospy.Time.now()
                info = CameraInfo(width=width, height=height, distortion_model="plumb_bob", D=[0.0] * 5)
                info.header.stamp, info.header.frame_id = stamp, "big_camera"
                info.K = [2000.0, 0, 2000.0, 0, 2000.0, 1500.0, 0, 0, 1]
                info.P = [2000.0, 0, 2000.0, 0, 0, 2000.0, 1500.0, 0, 0, 0, 1, 0]
                img = Image(width=width, height=height, encoding="mono8", step=width, data=bytes(width * height))
                img.header = info.header
                info_pub.publish(info)
                image_pub.publish(img)
                time.sleep(0.4)

        # measure_angle answers from frames taken after the request: publish while it waits.
        publisher = threading.Thread(target=publish_frames, args=(6,))
        publisher.start()
        res = measure("big", timeout=2.0)
        publisher.join()
        sub.unregister()
        self.assertGreaterEqual(len(angles), 1, "the oversized frames were never answered")
        self.assertFalse(angles[-1].detected)
        self.assertFalse(res.success)
        self.assertIn("exceeds max_image_pixels", res.message)
        self.assertIn("4000x3000", res.message)
        time.sleep(2.5)  # the 1 Hz health timer trims the heap after an oversized frame
        grown_mb = (rss_kb(pid) - before) / 1024.0
        # Before: +54 MB after one frame. A 12 MB frame may stay queued in the subscriber.
        self.assertLess(grown_mb, 30.0, "tag_angle grew by %.1f MB after 3 oversized frames" % grown_mb)

    def run_node(self, name, ns=None):
        binary = roslib.packages.find_node("baxter_pivoting", "tag_angle")[0]
        args = [binary, "__name:=" + name] + (["__ns:=" + ns] if ns else [])
        return subprocess.run(args, capture_output=True, text=True, timeout=WAIT)

    def test_bad_parameters_stop_the_node_naming_them(self):
        for name, parameter in [("bad_id", "/bad_id/tag/id"), ("bad_family", "/bad_family/tag"),
                                ("bad_window", "/bad_window/stillness/window"),
                                ("not_configured", "/not_configured/tag/family")]:
            done = self.run_node(name)
            self.assertEqual(done.returncode, 1, "%s: %s" % (name, done.stderr))
            self.assertIn(parameter, done.stdout + done.stderr)
        # Without the shared tool in its namespace the node cannot place the tag on the tool.
        done = self.run_node("bare_tag", "/bare")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("/bare/tool/tag_offset", done.stdout + done.stderr)


if __name__ == "__main__":
    rospy.init_node("test_tag_angle_failures")
    rostest.rosrun("baxter_pivoting", "test_tag_angle_failures", TagAngleFailureTest)
