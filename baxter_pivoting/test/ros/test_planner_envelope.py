#!/usr/bin/python3
"""rostest: the planner node with /pivot/envelope enabled plans within the envelope (12 rad/s cap), and
serves that table per grasp on /pivot/velocity_envelope (the one the executor drives stage 1 by)."""
import math
import unittest

import rospy
import rostest

from baxter_pivoting.srv import GetVelocityEnvelope, PlanPivot, PlanPivotRequest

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

    def test_serves_the_table_it_plans_within(self):
        rospy.wait_for_service('/pivot/velocity_envelope', timeout=60.0)
        envelope = rospy.ServiceProxy('/pivot/velocity_envelope', GetVelocityEnvelope)
        plan = rospy.ServiceProxy('/pivot/plan', PlanPivot)
        margin = rospy.get_param('/pivot/envelope/margin')
        r0 = rospy.get_param('/pivot/tool/radius')
        configured = envelope(0.0)
        self.assertTrue(configured.success, configured.message)
        t = configured.envelope
        self.assertAlmostEqual(t.radius, r0)
        self.assertGreater(len(t.angles), 10)
        for column in (t.max_positive, t.max_negative, t.stop_deceleration_positive, t.ramp_acceleration_positive):
            self.assertEqual(len(column), len(t.angles))
        self.assertLessEqual(max(t.max_positive), CAP * (1.0 - margin) + 1e-9)
        self.assertGreater(min(t.max_positive), 0.0)
        # The configured r asked by its value is the same table.
        self.assertEqual(envelope(r0).envelope.max_positive, t.max_positive)
        # A longer grasp: its own table, and its plans lie within it at their start angle.
        longer = envelope(r0 + 0.03)
        self.assertTrue(longer.success, longer.message)
        self.assertAlmostEqual(longer.envelope.radius, r0 + 0.03)
        self.assertNotEqual(longer.envelope.stop_deceleration_positive, t.stop_deceleration_positive)
        for start in (0.0, 0.3, 0.6):
            p = plan(PlanPivotRequest(current_angle=start, target_angle=1.2, gravity=float('nan'), method='dp',
                                      grasp_radius=r0 + 0.03))
            self.assertTrue(p.success, p.message)
            i = min(range(len(longer.envelope.angles)), key=lambda k: abs(longer.envelope.angles[k] - start))
            self.assertLessEqual(abs(p.initial_velocity), longer.envelope.max_positive[i] * (1 + 1e-6) + 1e-6, p.message)
        # Bad grasps: refused with the reason, and the service serves on.
        for bad in (-0.01, float('nan'), 2.0):
            answer = envelope(bad)
            self.assertFalse(answer.success)
            self.assertIn("r must lie in", answer.message)
            self.assertEqual(len(answer.envelope.angles), 0)
        self.assertTrue(envelope(0.0).success)
        self.assertTrue(math.isfinite(envelope(0.0).envelope.max_negative[0]))


if __name__ == '__main__':
    rospy.init_node('test_planner_envelope')
    rostest.rosrun('baxter_pivoting', 'test_planner_envelope', PlannerEnvelopeTest)
