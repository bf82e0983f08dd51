#!/usr/bin/python3
"""rostest for node `planner`: /pivot/plan answers good and bad requests and follows /pivot/friction."""
import math
import unittest

import rospy
import rostest

from baxter_pivoting.msg import FrictionEstimate, PlanAnswered
from baxter_pivoting.srv import PlanPivot, PlanPivotRequest

NAN = float('nan')


def request(current, target, tolerance=0.0, gravity=NAN, direction=0.0, method='', away=()):
    return PlanPivotRequest(current_angle=current, target_angle=target, tolerance=tolerance,
                            gravity=gravity, gravity_direction=direction, method=method,
                            explore_away_from=list(away))


class PlannerNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.wait_for_service('/pivot/plan', timeout=30.0)
        cls.plan = rospy.ServiceProxy('/pivot/plan', PlanPivot, persistent=True)
        cls.friction_pub = rospy.Publisher('/pivot/friction', FrictionEstimate, queue_size=1, latch=True)

    def test_1_one_step_to_052(self):
        for method in ('', 'dp', 'q_learning'):
            r = self.plan(request(0.0, 0.52, method=method))
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.steps_to_goal, 1, method)
            self.assertLessEqual(abs(r.predicted_angle - 0.52), 0.1, method)
            self.assertGreater(r.initial_velocity, 0.0)
            self.assertLess(r.initial_velocity, 15.0 + 1e-9)
            self.assertIn(round(r.finger_distance, 6), [0.0171, 0.0175, 0.0179, 0.0183, 0.0187])
            self.assertGreater(r.predicted_stop_time, 0.0)
            self.assertTrue(r.held_at_stop)
            self.assertGreater(r.success_probability, 0.0)
            self.assertAlmostEqual(r.mu, rospy.get_param('/pivot/initial_friction/mu'))
            self.assertAlmostEqual(r.xi, rospy.get_param('/pivot/initial_friction/xi'))

    def test_1b_every_answer_is_published_for_viewers(self):
        got = []
        sub = rospy.Subscriber('/pivot/planned', PlanAnswered, got.append)
        try:
            r = self.plan(request(0.1, 0.52, tolerance=0.04))
            deadline = rospy.get_time() + 5.0
            while rospy.get_time() < deadline and not any(abs(m.current_angle - 0.1) < 1e-12 for m in got):
                rospy.sleep(0.02)
            mine = [m for m in got if abs(m.current_angle - 0.1) < 1e-12]
            self.assertTrue(mine, 'no /pivot/planned message for the plan')
            m = mine[-1]
            self.assertEqual(m.success, r.success)
            self.assertAlmostEqual(m.target_angle, 0.52)
            self.assertAlmostEqual(m.tolerance, 0.04)
            self.assertAlmostEqual(m.predicted_angle, r.predicted_angle)
            self.assertAlmostEqual(m.initial_velocity, r.initial_velocity)
            self.assertAlmostEqual(m.finger_distance, r.finger_distance)
            self.assertEqual(m.steps_to_goal, r.steps_to_goal)
            # A request's tolerance 0 is reported as the configured delta.
            self.plan(request(0.2, 0.52))
            deadline = rospy.get_time() + 5.0
            while rospy.get_time() < deadline and not any(abs(m.current_angle - 0.2) < 1e-12 for m in got):
                rospy.sleep(0.02)
            last = [m for m in got if abs(m.current_angle - 0.2) < 1e-12][-1]
            self.assertAlmostEqual(last.tolerance, rospy.get_param('/pivot/planner/tolerance'))
            self.assertGreater(last.tolerance, 0.0)
        finally:
            sub.unregister()

    def test_2_multi_step_and_gravity(self):
        r = self.plan(request(0.0, 0.79))
        self.assertTrue(r.success, r.message)
        self.assertGreater(r.steps_to_goal, 1)
        self.assertIn('steps', r.message)
        vertical = self.plan(request(0.0, 0.79, gravity=-9.81))
        self.assertTrue(vertical.success, vertical.message)
        # The request's gravity is used: another action, or the same one predicted elsewhere.
        self.assertNotEqual((vertical.initial_velocity, vertical.finger_distance, round(vertical.predicted_angle, 4)),
                            (r.initial_velocity, r.finger_distance, round(r.predicted_angle, 4)))
        there = self.plan(request(0.5, 0.52))
        self.assertTrue(there.success)
        self.assertEqual(there.steps_to_goal, 0)

    def test_2b_contact_loss_probability(self):
        # The identification probe picks the distance: away from the closed gripper the widest grip
        # (18.7 mm), away from that the firmest (17.1 mm).
        sigma = rospy.get_param('/pivot/finger_sigma')
        d0 = rospy.get_param('/pivot/tool/d0')
        tail = lambda d: 0.5 * math.erfc((d0 - d) / sigma / math.sqrt(2.0))  # P(d + error >= d0)
        wide = self.plan(request(0.0, 0.52, away=[0.016]))
        firm = self.plan(request(0.0, 0.52, away=[0.0187]))
        self.assertTrue(wide.success, wide.message)
        self.assertTrue(firm.success, firm.message)
        self.assertAlmostEqual(wide.finger_distance, 0.0187)
        self.assertAlmostEqual(firm.finger_distance, 0.0171)
        for r in (wide, firm):
            self.assertGreaterEqual(r.contact_loss_probability, 0.0)
            self.assertLessEqual(r.contact_loss_probability, 1.0)
            self.assertAlmostEqual(r.contact_loss_probability, tail(r.finger_distance), delta=1e-9)
            # The lost mass never counts as a success.
            self.assertLessEqual(r.success_probability, 1.0 - r.contact_loss_probability + 1e-9)
        self.assertGreater(wide.contact_loss_probability, firm.contact_loss_probability)
        self.assertGreater(wide.contact_loss_probability, 0.01)  # 2 sigma: 2.3 % at the default 0.1 mm

    def test_3_bad_requests(self):
        cases = [
            (request(NAN, 0.52), 'current_angle must be finite'),
            (request(0.0, float('inf')), 'target_angle must be finite'),
            (request(-3.5, 0.52), 'current_angle must satisfy |x| <= pi'),
            (request(0.0, 3.0), 'outside the state range'),
            (request(0.0, 0.52, tolerance=-0.1), 'tolerance must be >= 0'),
            (request(0.0, 0.52, tolerance=5.0), 'wider than the state range'),
            (request(0.0, 0.52, method='sarsa'), "unknown method 'sarsa'"),
            (request(0.0, 0.52, gravity=30.0), 'g_p'),
            (request(0.0, 0.52, gravity=1.0, direction=NAN), 'direction'),
            (request(1.2, 0.3), 'unreachable'),
            (request(0.0, 0.52, gravity=-9.81, direction=7.0), 'gravity_direction must satisfy |x| <= 2 pi'),
            (request(0.0, 0.52, direction=1e300), 'gravity_direction must satisfy |x| <= 2 pi'),
            (request(0.0, 0.52, away=[0.0171, 0.0189]), 'explore_away_from entries must be finger distances in [0, d0'),
            (request(0.0, 0.52, away=[-0.001]), 'explore_away_from entries must be finger distances in [0, d0'),
        ]
        for req, expected in cases:
            r = self.plan(req)
            self.assertFalse(r.success, expected)
            self.assertIn(expected, r.message)
        # Still serving, with the same answer as before.
        self.assertTrue(self.plan(request(0.0, 0.52)).success)

    def test_4_new_friction_changes_the_answer(self):
        before = self.plan(request(0.0, 0.52))
        self.assertTrue(before.success)
        estimate = FrictionEstimate(mu=0.004, xi=8.0, covariance=[1e-8, 0.0, 0.0, 1e-2], rms=0.01,
                                    observations_used=3, observations_rejected=0, converged=True)
        estimate.header.stamp = rospy.Time.now()
        self.friction_pub.publish(estimate)
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        after = before
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            after = self.plan(request(0.0, 0.52))
            if abs(after.mu - 0.004) < 1e-12:
                break
            rospy.sleep(0.05)
        self.assertAlmostEqual(after.mu, 0.004)
        self.assertAlmostEqual(after.xi, 8.0)
        self.assertTrue(after.success, after.message)
        self.assertNotEqual((after.initial_velocity, after.finger_distance),
                            (before.initial_velocity, before.finger_distance))
        # An invalid estimate is ignored: the node keeps the last good one.
        self.friction_pub.publish(FrictionEstimate(mu=-1.0, xi=8.0))
        rospy.sleep(0.5)
        kept = self.plan(request(0.0, 0.52))
        self.assertAlmostEqual(kept.mu, 0.004)


if __name__ == '__main__':
    rospy.init_node('test_planner_node')
    rostest.rosrun('baxter_pivoting', 'test_planner_node', PlannerNodeTest)
