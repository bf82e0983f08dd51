#!/usr/bin/python3
"""End-to-end fault: the camera stops publishing in the middle of a goal. The tag node's images
pass through this test's relay (the launch remaps tag_angle's input to it); once the goal is past
its first measurement the relay stops, and the goal must abort with a message naming the failed
measurement, the arm stopped."""
import sys
import threading
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import CameraInfo, Image

from e2e_common import STAGE, ArmWatcher, PivotClient, describe

PKG = "baxter_pivoting"


class CameraRelay:
    def __init__(self, source, sink):
        self.on = True
        self.image_pub = rospy.Publisher(sink + "/image_raw", Image, queue_size=2)
        self.info_pub = rospy.Publisher(sink + "/camera_info", CameraInfo, queue_size=2)
        rospy.Subscriber(source + "/image_raw", Image, self.image, queue_size=2)
        rospy.Subscriber(source + "/camera_info", CameraInfo, self.info, queue_size=2)

    def image(self, msg):
        if self.on:
            self.image_pub.publish(msg)

    def info(self, msg):
        if self.on:
            self.info_pub.publish(msg)


class E2ECameraFault(unittest.TestCase):
    def test_camera_stops_mid_goal(self):
        relay = CameraRelay(rospy.get_param("~camera_source"), rospy.get_param("~camera_sink"))
        client = PivotClient(wait=120.0)
        arm = ArmWatcher(rospy.get_param("/pivot/side", "left"))
        stopped = threading.Event()

        def on_feedback(fb):
            # The first measurement is taken; cut the camera before the observation.
            if fb.stage == STAGE.STAGE_PLANNING and not stopped.is_set():
                relay.on = False
                stopped.set()

        client.send(0.79, max_attempts=3, on_feedback=on_feedback)
        state, result = client.wait(120.0)
        self.assertTrue(stopped.is_set(), "the goal never reached planning: %s" % describe(state, result))
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertFalse(result.success)
        self.assertIn("measure", result.message)
        self.assertTrue(arm.wait_until_still(threshold=2e-3, timeout=1.0),
                        "arm still moving at %s rad/s" % arm.arm_speed())


if __name__ == "__main__":
    rospy.init_node("test_e2e_camera_fault")
    rostest.rosrun(PKG, "e2e_camera_fault", E2ECameraFault, sys.argv)
