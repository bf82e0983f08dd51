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
        v = rospy.get_param('/pivot/planner/velocities')
        self.assertEqual(v['max'], 21.0)
        count = int(round((v['max'] - v['min']) / v['step'])) + 1
        self.assertEqual(count * len(rospy.get_param('/pivot/planner/finger_distances')), 380)
        for method in ('dp', 'q_learning'):
            r = plan(PlanPivotRequest(current_angle=0.0, target_angle=0.79, gravity=float('nan'), method=method))
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.steps_to_goal, 1, method)
            self.assertLessEqual(abs(r.predicted_angle - 0.79), 0.1)
            self.assertGreater(r.initial_velocity, 15.0)  # beyond the first set-up's limit
            self.assertLessEqual(r.initial_velocity, 21.0 + 1e-9)


if __name__ == '__main__':
    rospy.init_node('test_planner_v21')
    rostest.rosrun('baxter_pivoting', 'test_planner_v21', PlannerV21Test)
