#!/usr/bin/python3
"""tag_angle's dynamic_reconfigure servers against the rendering test camera: detector/decimation
and stillness/* come back as set or clamped to config/schema.yaml's range, the parameter server holds
what the server answered, a jump_threshold not above threshold is refused, and a change is in force
from the next measure_angle request (the window restarts), not in the one already waiting."""
import sys
import threading
import time
import unittest

import rospy
import rostest
from dynamic_reconfigure.client import Client
from std_msgs.msg import Bool, Float64

from baxter_pivoting.srv import MeasureAngle

PKG = "baxter_pivoting"
WAIT = 20.0
RATE = 15.0  # Hz, tag_angle_reconfigure.test's camera


class TagAngleReconfigure(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.loaded_stillness = rospy.get_param("/pivot/tag_angle/stillness")
        cls.loaded_decimation = rospy.get_param("/pivot/tag_angle/detector/decimation")
        cls.target = rospy.Publisher("/pivot/tag_test_camera/target_angle", Float64, queue_size=1, latch=True)
        cls.visible = rospy.Publisher("/pivot/tag_test_camera/tag_visible", Bool, queue_size=1, latch=True)
        cls.visible.publish(Bool(True))
        cls.target.publish(Float64(0.3))
        rospy.wait_for_service("/pivot/measure_angle", timeout=WAIT)
        cls.measure = rospy.ServiceProxy("/pivot/measure_angle", MeasureAngle)
        cls.detector = Client("/pivot/tag_angle/detector", timeout=WAIT)
        cls.stillness = Client("/pivot/tag_angle/stillness", timeout=WAIT)
        deadline = time.time() + WAIT
        while not cls.measure(1.0).success and time.time() < deadline:
            rospy.sleep(0.2)

    def tearDown(self):
        self.detector.update_configuration({"decimation": self.loaded_decimation})
        self.stillness.update_configuration(self.loaded_stillness)
        self.measure(5.0)  # takes the restored settings

    def test_values_reported_and_clamped(self):
        c = self.detector.update_configuration({"decimation": 1.5})
        self.assertAlmostEqual(c["decimation"], 1.5)
        self.assertAlmostEqual(rospy.get_param("/pivot/tag_angle/detector/decimation"), 1.5)
        self.assertAlmostEqual(self.detector.update_configuration({"decimation": 0.5})["decimation"], 1.0)
        self.assertAlmostEqual(self.detector.update_configuration({"decimation": 20.0})["decimation"], 8.0)
        c = self.stillness.update_configuration({"window": 100.0, "min_samples": 1, "place_jump": 0.0})
        self.assertAlmostEqual(c["window"], 60.0)
        self.assertEqual(c["min_samples"], 2)
        self.assertAlmostEqual(c["place_jump"], 1e-4)
        self.assertAlmostEqual(rospy.get_param("/pivot/tag_angle/stillness/window"), 60.0)
        self.assertEqual(rospy.get_param("/pivot/tag_angle/stillness/min_samples"), 2)
        c = self.stillness.update_configuration({"threshold": 5.0, "jump_threshold": 10.0})
        self.assertAlmostEqual(c["threshold"], 1.0)
        self.assertAlmostEqual(c["jump_threshold"], 3.141592653589793)

    def test_jump_threshold_not_above_threshold_is_refused(self):
        before = self.stillness.get_configuration(WAIT)
        c = self.stillness.update_configuration({"threshold": 0.5, "jump_threshold": 0.3, "window": 0.5})
        self.assertAlmostEqual(c["threshold"], before["threshold"])
        self.assertAlmostEqual(c["jump_threshold"], before["jump_threshold"])
        self.assertAlmostEqual(c["window"], before["window"])  # refused as a whole
        self.assertAlmostEqual(rospy.get_param("/pivot/tag_angle/stillness/jump_threshold"), before["jump_threshold"])

    def test_stillness_applies_from_the_next_request(self):
        # min_samples 30 at 15 Hz: the next request restarts the window and answers from >= 30
        # frames, ~2 s later. A threshold below the camera noise set while it waits does not touch
        # it; the request after that cannot see the tool still and says by which threshold.
        self.stillness.update_configuration({"min_samples": 30})
        answers = []
        start = time.time()
        waiting = threading.Thread(target=lambda: answers.append((self.measure(8.0), time.time() - start)))
        waiting.start()
        rospy.sleep(0.7)
        self.stillness.update_configuration({"threshold": 1e-6})
        waiting.join(WAIT)
        self.assertTrue(answers)
        res, took = answers[0]
        self.assertTrue(res.success, res.message)
        self.assertGreaterEqual(res.samples, 30)
        self.assertGreater(took, 25 / RATE)
        res = self.measure(1.5)
        self.assertFalse(res.success)
        self.assertIn("tool never still", res.message)
        self.assertIn("threshold 1e-06 rad", res.message)
        self.assertIn("at least 30 frames", res.message)
        self.stillness.update_configuration(self.loaded_stillness)
        res = self.measure(5.0)
        self.assertTrue(res.success, res.message)
        self.assertLess(res.samples, 20)

    def test_decimation_applies_from_the_next_request(self):
        for decimation in (1.0, 3.0):
            self.assertAlmostEqual(self.detector.update_configuration({"decimation": decimation})["decimation"],
                                   decimation)
            res = self.measure(5.0)
            self.assertTrue(res.success, "decimation %.1f: %s" % (decimation, res.message))
            self.assertAlmostEqual(res.angle, 0.3, delta=0.02)
        # At 8 the test camera's tag (~46 px) is ~6 px in the decimated image: lost, from the next
        # request on (a frame still in flight may detect with the old detector).
        self.detector.update_configuration({"decimation": 8.0})
        res = self.measure(2.0)
        self.assertFalse(res.success, res.message)
        self.assertIn("tag not seen", res.message)


if __name__ == "__main__":
    rospy.init_node("test_tag_angle_reconfigure")
    rostest.rosrun(PKG, "tag_angle_reconfigure", TagAngleReconfigure, sys.argv)
