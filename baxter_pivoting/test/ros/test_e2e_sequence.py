#!/usr/bin/python3
"""End-to-end: a session of goals through /pivot/pivot on the simulated Baxter, one after the
other, with no reset of the tool between them (the simulator's set_tool_angle is never called):
each goal starts where the previous one left the tool, so a target below it needs downward pivots.

Private parameters (lists of the same length, one entry per goal):
  targets           rad
  tolerances        rad (0 = the executor's default)
  max_attempts      per goal (0 = the executor's default)
  exact_attempts    the goal must take exactly this many attempts (0 = any)
  world_mu, world_xi  (optional) after goal estimate_after (1 = the first; default), the estimate
                    must be within 20 % of these
  goal_timeout      s per goal
A goal whose target lies below the tool's angle must start with a downward pivot (theta_dot_0 < 0),
and every record's start must be the previous goal's final angle or a later attempt's observation:
nothing moved the tool but the pivots.
"""
import math
import sys
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from baxter_pivoting.msg import FrictionEstimate

from e2e_common import PivotClient, describe

PKG = "baxter_pivoting"


class E2ESequence(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = PivotClient(wait=120.0)

    def test_sequence(self):
        targets = rospy.get_param("~targets")
        n = len(targets)
        tolerances = rospy.get_param("~tolerances", [0.0] * n)
        max_attempts = rospy.get_param("~max_attempts", [0] * n)
        exact = rospy.get_param("~exact_attempts", [0] * n)
        timeout = rospy.get_param("~goal_timeout", 240.0)
        self.assertTrue(len(tolerances) == len(max_attempts) == len(exact) == n, "the lists differ in length")
        default_tolerance = rospy.get_param("/pivot/executor/default_tolerance")
        previous = None  # the tool's angle after the previous goal
        records = 0  # attempts so far, in every goal
        for i, target in enumerate(targets):
            state, result = self.client.run(target, timeout, tolerance=tolerances[i], max_attempts=max_attempts[i])
            rospy.loginfo("goal %d (%.3f rad): %s", i + 1, target, describe(state, result))
            for r in (result.records if result else []):
                rospy.loginfo("  attempt %d: %.4f -> %.4f rad (predicted %.4f), theta_dot_0 %.3f, d %.4f, mu %.5g xi %.5g",
                              r.attempt, r.start_angle, r.observed_angle, r.predicted_angle, r.initial_velocity,
                              r.finger_distance, r.mu, r.xi)
            self.assertEqual(state, GoalStatus.SUCCEEDED, "goal %d: %s" % (i + 1, describe(state, result)))
            tol = tolerances[i] if tolerances[i] > 0 else default_tolerance
            self.assertLessEqual(abs(result.final_angle - target), tol + 1e-9)
            self.assertEqual(result.attempts, len(result.records))
            records += len(result.records)
            if exact[i]:
                self.assertEqual(result.attempts, exact[i], "goal %d took %d attempt(s), the scenario needs %d"
                                 % (i + 1, result.attempts, exact[i]))
            first = result.records[0]
            if previous is not None:
                # No reset: the tool is where the last goal left it (tag noise and the return to
                # the start pose with the tool gripped move it by millimetres at most).
                self.assertLess(abs(first.start_angle - previous), 0.03,
                                "goal %d started at %.4f rad, the previous ended at %.4f" % (i + 1, first.start_angle,
                                                                                            previous))
                if target + tol < previous:
                    self.assertLess(first.initial_velocity, 0.0, "goal %d (below the tool) began with an upward pivot"
                                    % (i + 1))
            for a, b in zip(result.records, result.records[1:]):
                self.assertLess(abs(b.start_angle - a.observed_angle), 0.03)
            previous = result.final_angle
            if i + 1 == rospy.get_param("~estimate_after", 1) and rospy.has_param("~world_mu"):
                estimate = rospy.wait_for_message("/pivot/friction", FrictionEstimate, timeout=10.0)
                rospy.loginfo("after goal %d: estimate mu %.5g xi %.5g (sd %.2g, %.2g), rms %.4f, %d observations",
                              i + 1, estimate.mu, estimate.xi, math.sqrt(max(estimate.covariance[0], 0.0)),
                              math.sqrt(max(estimate.covariance[3], 0.0)), estimate.rms, estimate.observations_used)
                # Every attempt so far was used, the fit explains them and fixes both coefficients.
                self.assertEqual(estimate.observations_used, records)
                self.assertLess(estimate.rms, 0.5 * default_tolerance)
                self.assertTrue(estimate.identified, estimate.message)
                for name, est in (("mu", estimate.mu), ("xi", estimate.xi)):
                    truth = rospy.get_param("~world_" + name)
                    self.assertTrue(math.isfinite(est) and est > 0, "%s estimate %r" % (name, est))
                    self.assertLessEqual(abs(est - truth), 0.2 * truth, "%s %.5g not within 20 %% of %.5g after goal %d"
                                         % (name, est, truth, i + 1))


if __name__ == "__main__":
    rospy.init_node("test_e2e_sequence")
    rostest.rosrun(PKG, "e2e_sequence", E2ESequence, sys.argv)
