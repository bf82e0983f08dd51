#!/usr/bin/python3
"""rostest: the planner node with /pivot/envelope enabled plans within the envelope (12 rad/s cap)."""
import unittest

import rospy
import rostest

from baxter_pivoting.srv import PlanPivot, PlanPivotRequest

CAP = 12.0  # planner_envelope.test: /pivot/envelope/max_velocity


class PlannerEnvelopeTest(unittest.TestCase):
    def test_plans_within_the_envelope(self):
        rospy.wait_for_service('/pivot/plan', timeout=60.0)  # the envelope is computed at start-up
        plan = rospy.ServiceProxy('/pivot/plan', PlanPivot)
        self.assertEqual(rospy.get_param('/pivot/grid/velocities/max'), 21.0)
        for start in (0.0, 0.3):
            r = plan(PlanPivotRequest(current_angle=start, target_angle=0.79, gravity=float('nan'), method='dp'))
            self.assertTrue(r.success, r.message)
            self.assertLessEqual(abs(r.initial_velocity), CAP + 1e-9, r.message)
        # From 0 the grid's one-step action (> 15 rad/s) is beyond the envelope: two steps.
        r = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), method='dp'))
        self.assertGreaterEqual(r.steps_to_goal, 2, r.message)

    def test_unreachable_names_the_envelope(self):
        rospy.wait_for_service('/pivot/plan', timeout=60.0)
        plan = rospy.ServiceProxy('/pivot/plan', PlanPivot)
        # A target behind the tool with a forward-only grid is unreachable; the message also says
        # what the envelope leaves from there.
        r = plan(PlanPivotRequest(current_angle=1.0, target_angle=0.2, gravity=float('nan'), method='dp'))
        self.assertFalse(r.success)
        self.assertIn('velocity envelope', r.message)


if __name__ == '__main__':
    rospy.init_node('test_planner_envelope')
    rostest.rosrun('baxter_pivoting', 'test_planner_envelope', PlannerEnvelopeTest)
