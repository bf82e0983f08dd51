#!/usr/bin/python3
"""rostest: the planner started with config/planner_v21.yaml (v_max 21 rad/s, 380 actions)."""
import unittest

import rospy
import rostest

from baxter_pivoting.srv import PlanPivot, PlanPivotRequest


class PlannerV21Test(unittest.TestCase):
    def test_079_is_one_step(self):
        rospy.wait_for_service('/pivot/plan', timeout=30.0)
        plan = rospy.ServiceProxy('/pivot/plan', PlanPivot)
        v = rospy.get_param('/pivot/grid/velocities')
        self.assertEqual(v['max'], 21.0)
        count = int(round((v['max'] - v['min']) / v['step'])) + 1
        self.assertEqual(count * len(rospy.get_param('/pivot/planner/finger_distances')), 380)
        # One step, as the paper's one shot (max_steps 1; Q-learning has no other choice).
        for method in ('dp', 'q_learning'):
            r = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), method=method,
                                      max_steps=1))
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.steps_to_goal, 1, method)
            self.assertLessEqual(abs(r.predicted_angle - 0.79), 0.1)
            self.assertGreater(r.initial_velocity, 15.0)  # beyond the first set-up's limit
            self.assertLessEqual(r.initial_velocity, 21.0 + 1e-9)

    def test_keep_the_tool_first(self):
        """That one step needs the widest grip (18.7 mm: a 2.3 % loss of the tool at the 0.1 mm finger
        sd). With more steps allowed (max_steps 0 = any, or 2), dp answers the first of two at grips
        within /pivot/max_contact_loss (noise/keep_tool_first); a negative max_steps is refused."""
        rospy.wait_for_service('/pivot/plan', timeout=30.0)
        plan = rospy.ServiceProxy('/pivot/plan', PlanPivot)
        limit = rospy.get_param('/pivot/max_contact_loss')
        self.assertTrue(rospy.get_param('/pivot/planner/noise/keep_tool_first'))
        one = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), method='dp',
                                    max_steps=1))
        self.assertAlmostEqual(one.finger_distance, 0.0187)
        self.assertGreater(one.contact_loss_probability, limit)
        for max_steps in (0, 2):
            r = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), method='dp',
                                      max_steps=max_steps))
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.steps_to_goal, 2, r.message)
            self.assertLessEqual(r.contact_loss_probability, limit)
            self.assertIn("keep the tool", r.message)
            rest = plan(PlanPivotRequest(current_angle=r.predicted_angle, target_angle=0.79, gravity=float('nan'),
                                         method='dp', max_steps=1))
            self.assertTrue(rest.success, rest.message)
            self.assertEqual(rest.steps_to_goal, 1)
            self.assertLessEqual(rest.contact_loss_probability, limit)
        bad = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), max_steps=-2))
        self.assertFalse(bad.success)
        self.assertIn("max_steps", bad.message)


if __name__ == '__main__':
    rospy.init_node('test_planner_v21')
    rostest.rosrun('baxter_pivoting', 'test_planner_v21', PlannerV21Test)
