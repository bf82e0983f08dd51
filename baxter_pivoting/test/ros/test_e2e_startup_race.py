#!/usr/bin/python3
"""End-to-end: the first goal, sent the moment the action server appears, while the simulated
gripper is still uncalibrated (it starts so and calibrating takes calibration_time). The executor
must calibrate and wait for the gripper's `calibrated` within timeouts/gripper: the goal may not
abort during its start-up checks. Its target is the tool's own angle, so it succeeds after the
first measurement.

On the whole stack the server now comes up late enough (after the envelope) for the gripper's
command topic to be connected: the executor of before the fix passed this 5 times in 5. The lost
first calibrate itself is tested on the scripted robot (executor_node.test,
test_goal_waits_for_a_calibration_whose_first_command_was_lost), which that executor failed with
the reported "aborted during start-up checks: the gripper did not report calibrated after
calibrate"."""
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from baxter_core_msgs.msg import EndEffectorState
from baxter_pivoting.msg import PivotAction, PivotGoal

from e2e_common import wait_done

PKG = "baxter_pivoting"


class E2EStartupRace(unittest.TestCase):
    def test_goal_at_server_start(self):
        side = rospy.get_param("/pivot/side", "left")
        states = []
        rospy.Subscriber("/robot/end_effector/%s_gripper/state" % side, EndEffectorState,
                         lambda m: states.append((time.time(), m.calibrated)))
        client = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
        # Poll fast: the goal must go out within a few tens of ms of the server's appearance.
        deadline = time.time() + 120.0
        while not client.wait_for_server(rospy.Duration(0.01)):
            self.assertLess(time.time(), deadline, "no action server /pivot/pivot after 120 s")
        sent = time.time()
        client.send_goal(PivotGoal(target_angle=rospy.get_param("~target"), tolerance=0.1, max_attempts=1))
        self.assertTrue(wait_done(client, rospy.get_param("~goal_timeout")), "no result in time")
        state, result = client.get_state(), client.get_result()
        uncalibrated_after_send = any(t >= sent and c != EndEffectorState.STATE_TRUE for t, c in list(states))
        rospy.loginfo("startup race: goal sent %.3f s after the first gripper state; gripper uncalibrated after "
                      "the goal: %s; state %d, %s", sent - states[0][0] if states else float("nan"),
                      uncalibrated_after_send, state, result.message if result else "(no result)")
        # The race is only exercised when the goal found the gripper uncalibrated.
        self.assertTrue(uncalibrated_after_send or not states,
                        "the gripper was calibrated before the goal was sent: the race was not exercised")
        self.assertEqual(state, GoalStatus.SUCCEEDED, "goal %d: %s" % (state, result.message if result else ""))
        self.assertNotIn("start-up checks", result.message)


if __name__ == "__main__":
    rospy.init_node("e2e_startup_race")
    rostest.rosrun(PKG, "e2e_startup_race", E2EStartupRace)
