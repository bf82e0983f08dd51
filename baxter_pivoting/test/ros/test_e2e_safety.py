#!/usr/bin/python3
"""End-to-end safety of /pivot/pivot on the simulated Baxter: bad goals and a second goal are
rejected with a reason; a cancel during stage 1 ends the goal preempted, naming the stage, with the
arm stopped and the tool gripped."""
import math
import sys
import threading
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from e2e_common import STAGE, ArmWatcher, PivotClient, describe

PKG = "baxter_pivoting"


class E2ESafety(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = PivotClient(wait=120.0)
        cls.arm = ArmWatcher(rospy.get_param("/pivot/side", "left"))

    def expect_rejected(self, target, words, **kwargs):
        state, result = self.client.run(target, 10.0, **kwargs)
        self.assertEqual(state, GoalStatus.REJECTED, describe(state, result))
        reason = (result.message if result is not None else "") or self.client.status_text()
        for w in words:
            self.assertIn(w, reason)
        return reason

    def test_1_bad_goals_are_rejected_with_a_reason(self):
        self.expect_rejected(float("nan"), ["target_angle", "finite"])
        self.expect_rejected(10.0, ["target_angle", "outside"])
        self.expect_rejected(0.5, ["tolerance", ">= 0"], tolerance=-0.1)
        self.expect_rejected(0.5, ["side"], side="middle")

    def test_2_cancel_in_stage_1_stops_the_arm_and_grips(self):
        cancelled = threading.Event()

        def on_feedback(fb):
            if fb.stage == STAGE.STAGE_ACCELERATING and not cancelled.is_set():
                cancelled.set()
                self.client.client.cancel_goal()

        # While this goal runs, a second one must be rejected.
        second = PivotClient(wait=10.0)
        self.client.send(0.52, max_attempts=1, on_feedback=on_feedback)
        rospy.sleep(0.5)
        state2, result2 = second.run(0.3, 10.0)
        self.assertEqual(state2, GoalStatus.REJECTED, describe(state2, result2))
        self.assertIn("already active", result2.message or second.status_text())

        state, result = self.client.wait(120.0)
        self.assertTrue(cancelled.is_set(), "stage 1 was never reported: %s" % describe(state, result))
        self.assertEqual(state, GoalStatus.PREEMPTED, describe(state, result))
        self.assertIn("stage 1", result.message)
        self.assertFalse(result.success)
        # Stopped: the arm's joints come to rest (finite deceleration, so allow the stop itself).
        self.assertTrue(self.arm.wait_until_still(threshold=2e-3, timeout=1.0),
                        "arm still moving at %s rad/s" % self.arm.arm_speed())
        # Still stopped a moment later: no velocity command keeps it going.
        rospy.sleep(0.5)
        self.assertLess(self.arm.arm_speed(), 2e-3)
        # Gripped: the fingers went back to the grip position and squeeze the tool.
        end = rospy.get_time() + 2.0
        g = None
        while rospy.get_time() < end:
            g = self.arm.gripper_state()
            if g is not None and g.gripping == 1 and not g.moving:
                break
            rospy.sleep(0.02)
        self.assertIsNotNone(g)
        self.assertEqual(g.gripping, 1, "gripper not gripping after the cancel (position %.1f %%)" % g.position)
        self.assertLessEqual(g.position, rospy.get_param("/pivot/gripper/grip_percent") + 1.0)

        # And the executor takes a new goal afterwards (it is no longer busy).
        state3, result3 = self.client.run(10.0, 10.0)
        self.assertEqual(state3, GoalStatus.REJECTED)
        self.assertNotIn("already active", result3.message)


if __name__ == "__main__":
    rospy.init_node("test_e2e_safety")
    rostest.rosrun(PKG, "e2e_safety", E2ESafety, sys.argv)
