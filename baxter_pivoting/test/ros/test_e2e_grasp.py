#!/usr/bin/python3
"""End-to-end: the grasp measured on the simulated Baxter (pivot_demo.launch).

Private parameters:
  world_r           m, the world's r (pivot_demo.launch world_r)
  world_tag_offset  m, the tag's place on the tool from its centre of mass (world_tag_offset)
  expect_measured   whether the tag can measure r here (false: the tag sits at the pivot)
  targets           rad, goals before and after the regrasp
  regrasp           m, the /pivot/sim/regrasp shift after the first goal (0: none)
  world_mu, world_xi  the estimate after the last goal must be within 20 % of these (optional)
Checks: measure_angle's tag place and r against the world's (within 3 mm, and within 3 of its own
sigmas); the executor's /pivot/grasp takes the measured r (or, without a measurement, keeps the
configured one naming why); every goal reached; after a regrasp the tag's place moves by the shift
and the next goal's grasp is the new one.
"""
import math
import sys
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from baxter_pivoting.msg import FrictionEstimate, Grasp
from baxter_pivoting.srv import MeasureAngle, Regrasp

from e2e_common import PivotClient, describe

PKG = "baxter_pivoting"


class E2EGrasp(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = PivotClient(wait=120.0)
        rospy.wait_for_service("/pivot/measure_angle", 60.0)
        cls.measure = rospy.ServiceProxy("/pivot/measure_angle", MeasureAngle)
        cls.grasp = None
        rospy.Subscriber("/pivot/grasp", Grasp, cls._on_grasp)

    @classmethod
    def _on_grasp(cls, msg):
        cls.grasp = msg

    def measured(self):
        for _ in range(5):
            m = self.measure(5.0)
            if m.success:
                return m
        self.fail("measure_angle: %s" % m.message)

    def check_tag(self, world_r, tag_offset, expect_measured):
        m = self.measured()
        rospy.loginfo("tag %.4f m along the tool: %s", m.tag_distance, m.grasp_message)
        self.assertLess(abs(m.tag_distance - (world_r + tag_offset)), 0.003, m.grasp_message)
        self.assertEqual(bool(m.grasp_measured), expect_measured, m.grasp_message)
        if expect_measured:
            self.assertLess(abs(m.grasp_radius - world_r), 0.003, m.grasp_message)
            self.assertGreater(m.grasp_radius_sigma, 0.0)
            self.assertLess(abs(m.grasp_radius - world_r), 3.0 * m.grasp_radius_sigma, m.grasp_message)
        else:
            self.assertTrue(math.isnan(m.grasp_radius))
            self.assertIn("min_tag_distance", m.grasp_message)
        return m

    def run_goal(self, target):
        state, result = self.client.run(target, 300.0)
        rospy.loginfo("goal %.3f: %s", target, describe(state, result))
        self.assertEqual(state, GoalStatus.SUCCEEDED, describe(state, result))
        return result

    def test_grasp(self):
        world_r = rospy.get_param("~world_r")
        tag_offset = rospy.get_param("~world_tag_offset")
        expect = rospy.get_param("~expect_measured", True)
        targets = rospy.get_param("~targets")
        shift = rospy.get_param("~regrasp", 0.0)
        configured_r = rospy.get_param("/pivot/tool/radius")
        self.check_tag(world_r, tag_offset, expect)
        self.run_goal(targets[0])
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while self.grasp is None and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        self.assertIsNotNone(self.grasp, "nothing on /pivot/grasp")
        rospy.loginfo("grasp: r %.4f (%s), d0 %.5f (%s): %s", self.grasp.radius, self.grasp.radius_source,
                      self.grasp.d0, self.grasp.d0_source, self.grasp.message)
        if expect and abs(world_r - configured_r) > 0.005:
            self.assertEqual(self.grasp.radius_source, "measured", self.grasp.message)
            self.assertLess(abs(self.grasp.radius - world_r), 0.003, self.grasp.message)
        if not expect:
            self.assertEqual(self.grasp.radius_source, "configured", self.grasp.message)
            self.assertAlmostEqual(self.grasp.radius, configured_r)
            self.assertIn("min_tag_distance", self.grasp.message)
        if shift:
            rospy.wait_for_service("/pivot/sim/regrasp", 10.0)
            bad = rospy.ServiceProxy("/pivot/sim/regrasp", Regrasp)(float("nan"))
            self.assertFalse(bad.success)
            out = rospy.ServiceProxy("/pivot/sim/regrasp", Regrasp)(shift)
            self.assertTrue(out.success, out.message)
            self.assertAlmostEqual(out.radius, world_r + shift, places=6)
            world_r += shift
            self.check_tag(world_r, tag_offset, expect)
        for target in targets[1:]:
            self.run_goal(target)
        if shift and expect:
            rospy.sleep(0.5)
            self.assertLess(abs(self.grasp.radius - world_r), 0.003, self.grasp.message)
            self.assertEqual(self.grasp.radius_source, "measured", self.grasp.message)
        if rospy.has_param("~world_mu"):
            est = rospy.wait_for_message("/pivot/friction", FrictionEstimate, 10.0)
            for name, value, truth in (("mu", est.mu, rospy.get_param("~world_mu")),
                                       ("xi", est.xi, rospy.get_param("~world_xi"))):
                rospy.loginfo("%s %.5g (world %.5g)", name, value, truth)
                self.assertLess(abs(value / truth - 1.0), 0.2, "%s %g vs the world's %g" % (name, value, truth))


if __name__ == "__main__":
    rospy.init_node("test_e2e_grasp")
    rostest.rosrun(PKG, "e2e_grasp", E2EGrasp, sys.argv)
