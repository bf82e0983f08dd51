#!/usr/bin/python3
"""The executor's dynamic_reconfigure servers against the scripted Baxter of test_executor_node.py:
default_tolerance, default_max_attempts (/pivot/executor) and grasp/measure (/pivot/executor/grasp)
come back as set, or clamped to config/schema.yaml's range (and to limits/*), the parameter server
holds what the server answered, and a change shows in the next goal, not in the one under way."""
import sys
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from dynamic_reconfigure.client import Client

from baxter_pivoting.msg import Grasp, PivotAction, PivotGoal
from baxter_pivoting.srv import MeasureAngleResponse, PlanPivotResponse
from test_executor_node import ExecutorNode, ScriptedBaxter, plan_response, velocity_limit

PKG = "baxter_pivoting"
WAIT = 30.0
MEASURED_R = 0.07  # m: what the scripted tag says of the grasp (the configured tool/radius is 0.084)


class ExecutorReconfigure(unittest.TestCase):
    # test_executor_node.py's fixture: its scripted robot and helpers (not its tests).
    setUp = ExecutorNode.setUp
    run_goal = ExecutorNode.run_goal
    wait_for_hold = ExecutorNode.wait_for_hold
    scripted_pivot = ExecutorNode.scripted_pivot

    @classmethod
    def setUpClass(cls):
        cls.robot = ScriptedBaxter()
        cls.client = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
        assert cls.client.wait_for_server(rospy.Duration(WAIT)), "no /pivot/pivot"
        cls.executor = Client("/pivot/executor", timeout=WAIT)
        cls.grasp = Client("/pivot/executor/grasp", timeout=WAIT)
        cls.loaded = {"default_tolerance": rospy.get_param("/pivot/executor/default_tolerance"),
                      "default_max_attempts": rospy.get_param("/pivot/executor/default_max_attempts")}
        cls.grasps = []
        rospy.Subscriber("/pivot/grasp", Grasp, lambda m: cls.grasps.append(m))

    def tearDown(self):
        self.executor.update_configuration(self.loaded)
        self.grasp.update_configuration({"measure": True})

    def pivot_to(self, angle_after):
        """The planner answers; the tool is at 0 until the arm moved, then at `angle_after`."""
        limit = velocity_limit()
        self.scripted_pivot(limit / 2.0, lambda: MeasureAngleResponse(success=True, message="", angle=angle_after,
                                                                     spread=0.001, samples=10))

    def test_values_reported_and_clamped(self):
        c = self.executor.update_configuration({"default_tolerance": 0.05, "default_max_attempts": 3})
        self.assertAlmostEqual(c["default_tolerance"], 0.05)
        self.assertEqual(c["default_max_attempts"], 3)
        self.assertAlmostEqual(rospy.get_param("/pivot/executor/default_tolerance"), 0.05)
        self.assertEqual(rospy.get_param("/pivot/executor/default_max_attempts"), 3)
        self.assertEqual(self.executor.get_configuration(WAIT)["default_max_attempts"], 3)
        # Below the schema's range: dynamic_reconfigure clamps to its minimum.
        c = self.executor.update_configuration({"default_tolerance": 0.0, "default_max_attempts": 0})
        self.assertAlmostEqual(c["default_tolerance"], 1e-4)
        self.assertEqual(c["default_max_attempts"], 1)
        # Above it: the schema's maximum (1.0, 100), then the loader's other condition, limits/*.
        c = self.executor.update_configuration({"default_tolerance": 5.0, "default_max_attempts": 1000})
        self.assertAlmostEqual(c["default_tolerance"], rospy.get_param("/pivot/executor/limits/max_tolerance"))
        self.assertEqual(c["default_max_attempts"], rospy.get_param("/pivot/executor/limits/max_attempts"))
        self.assertAlmostEqual(rospy.get_param("/pivot/executor/default_tolerance"), c["default_tolerance"])
        c = self.grasp.update_configuration({"measure": False})
        self.assertFalse(c["measure"])
        self.assertFalse(rospy.get_param("/pivot/executor/grasp/measure"))

    def test_default_tolerance_applies_from_the_next_goal(self):
        # A goal without a tolerance (0) takes the default at its acceptance: a change while it plans
        # leaves it alone, the next goal has the new one. The tool lands 0.05 rad short of 0.5.
        self.pivot_to(0.45)
        changed = threading.Event()

        def plan(req):
            self.executor.update_configuration({"default_tolerance": 0.01})
            changed.set()
            return plan_response(velocity_limit() / 2.0)

        with self.robot.lock:
            self.robot.plan = plan
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 60.0)
        self.assertTrue(changed.is_set())
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertIn("+- 0.1)", result.message)  # the default loaded: 0.1
        self.wait_for_hold()
        self.pivot_to(0.45)
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 60.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("not within 0.01 rad of 0.5", result.message)
        self.wait_for_hold()

    def test_default_max_attempts_applies_to_the_next_goal(self):
        self.executor.update_configuration({"default_max_attempts": 2})
        self.pivot_to(0.2)  # never within 0.1 of 0.5
        state, result = self.run_goal(PivotGoal(target_angle=0.5), 90.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertEqual(result.attempts, 2, result.message)
        self.assertIn("after 2 attempt(s)", result.message)
        self.wait_for_hold()

    def grasp_goal(self):
        """A goal whose tag measures r = MEASURED_R and whose planner refuses: the radius it planned with."""
        self.robot.publish_tip()
        asked = []

        def plan(req):
            asked.append(req.grasp_radius)
            return PlanPivotResponse(success=False, message="scripted refusal")

        with self.robot.lock:
            self.robot.plan = plan
            self.robot.measure = lambda: MeasureAngleResponse(
                success=True, message="", angle=0.0, spread=0.001, samples=10, grasp_measured=True,
                grasp_radius=MEASURED_R, grasp_radius_sigma=0.0005, grasp_message="scripted", tag_distance=0.05)
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 90.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertTrue(asked, result.message)
        self.wait_for_hold()
        return asked[-1]

    def test_grasp_measure_applies_from_the_next_goal(self):
        configured = rospy.get_param("/pivot/tool/radius")
        self.assertAlmostEqual(self.grasp_goal(), MEASURED_R)  # measured and trusted (on, as loaded)
        self.grasp.update_configuration({"measure": False})
        self.assertAlmostEqual(self.grasp_goal(), configured)  # off: the configured tool, whatever the tag says
        deadline = time.time() + 5.0
        while (not self.grasps or self.grasps[-1].radius_source != "configured") and time.time() < deadline:
            time.sleep(0.05)
        self.assertEqual(self.grasps[-1].radius_source, "configured")
        self.assertAlmostEqual(self.grasps[-1].radius, configured)
        self.grasp.update_configuration({"measure": True})
        self.assertAlmostEqual(self.grasp_goal(), MEASURED_R)  # on again: measured again


if __name__ == "__main__":
    rospy.init_node("test_executor_reconfigure")
    rostest.rosrun(PKG, "executor_reconfigure", ExecutorReconfigure, sys.argv)
