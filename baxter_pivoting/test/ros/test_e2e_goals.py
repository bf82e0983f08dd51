#!/usr/bin/python3
"""End-to-end: goals through /pivot/pivot on the simulated Baxter with the real nodes.

Private parameters say what the scenario expects:
  target, tolerance (0 = default), goals (how many, each from theta0 ~ 0), max_attempts
  min_first_attempt_successes  goals that must succeed in their first attempt
  min_attempts                 every goal must need at least this many attempts (a multi-step target)
  world_mu, world_xi           (optional) the simulated tool's friction: check the estimate
  expected_gravity             (optional) g_p every attempt record must carry (the tilted gripper)
  goal_timeout                 s per goal
Between goals the simulator's test hook puts the tool back near 0 (~reset_service, a
baxter_pivoting/ResetTool-like std_srvs service named by the sim); the executor itself never reads
ground truth.
"""
import math
import sys
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from baxter_pivoting.msg import FrictionEstimate

import tool_reset

from e2e_common import PivotClient, describe

PKG = "baxter_pivoting"


class E2EGoals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = PivotClient(wait=120.0)

    def reset_tool(self):
        tool_reset.reset_tool_angle(rospy.get_param("~start_angle", 0.0))

    results = None  # the goals' results, for test_2_estimate

    def test_1_goals(self):
        target = rospy.get_param("~target")
        tolerance = rospy.get_param("~tolerance", 0.0)
        goals = rospy.get_param("~goals", 1)
        max_attempts = rospy.get_param("~max_attempts", 0)
        timeout = rospy.get_param("~goal_timeout", 120.0)
        min_first = rospy.get_param("~min_first_attempt_successes", 0)
        min_attempts = rospy.get_param("~min_attempts", 1)
        first_attempt_successes = 0
        results = []
        for i in range(goals):
            if i > 0:
                self.reset_tool()
            if rospy.get_param("~reset_friction", False):
                tool_reset.reset_friction_to_prior()
            state, result = self.client.run(target, timeout, tolerance=tolerance, max_attempts=max_attempts)
            rospy.loginfo("goal %d: %s", i + 1, describe(state, result))
            for r in (result.records if result else []):
                rospy.loginfo("  attempt %d: %.4f -> %.4f rad (predicted %.4f), theta_dot_0 %.3f, d %.4f, mu %.5g xi %.5g",
                              r.attempt, r.start_angle, r.observed_angle, r.predicted_angle, r.initial_velocity,
                              r.finger_distance, r.mu, r.xi)
            self.assertEqual(state, GoalStatus.SUCCEEDED, "goal %d: %s" % (i + 1, describe(state, result)))
            self.assertTrue(result.success)
            self.assertGreaterEqual(len(result.records), 1)
            self.assertEqual(result.attempts, len(result.records))
            if max_attempts:
                self.assertLessEqual(result.attempts, max_attempts)
            self.assertGreaterEqual(result.attempts, min_attempts,
                                    "goal %d reached in %d attempt(s); the scenario needs >= %d"
                                    % (i + 1, result.attempts, min_attempts))
            tol = tolerance if tolerance > 0 else rospy.get_param("/pivot/executor/default_tolerance")
            self.assertLessEqual(abs(result.final_angle - target), tol + 1e-9)
            last = result.records[-1]
            self.assertTrue(last.reached)
            self.assertAlmostEqual(last.observed_angle, result.final_angle, places=9)
            if rospy.has_param("~expected_gravity"):
                for r in result.records:
                    self.assertAlmostEqual(r.gravity, rospy.get_param("~expected_gravity"), delta=0.15)
            if result.attempts == 1:
                first_attempt_successes += 1
            results.append(result)
        type(self).results = results
        self.assertGreaterEqual(first_attempt_successes, min_first,
                                "%d of %d goals succeeded in one attempt" % (first_attempt_successes, goals))

    def test_2_estimate(self):
        """The friction estimate learned from the attempts: within 20 % of the simulated tool's.

        Only possible because the executor varies the finger distance while the estimate is not
        identified (attempts at one distance leave a direction of (mu, xi) to the prior, which from
        the wrong guess says xi ~ 1). Also: the estimator used every attempt, its fit explains them,
        and the initial guess's own prediction of the first attempt was far off.
        """
        self.assertTrue(type(self).results, "no goal succeeded, so there is no final estimate")
        records = [r for result in type(self).results for r in result.records]
        estimate = rospy.wait_for_message("/pivot/friction", FrictionEstimate, timeout=10.0)
        self.assertEqual(estimate.observations_used, len(records))
        tolerance = rospy.get_param("/pivot/executor/default_tolerance")
        self.assertLess(estimate.rms, 0.5 * tolerance)
        first_error = abs(records[0].predicted_angle - records[0].observed_angle)
        self.assertGreater(first_error, 3.0 * max(estimate.rms, 0.01),
                           "the guess predicted the first attempt within %.3f rad" % first_error)
        self.assertGreater(len(set(r.finger_distance for r in records)), 1, "every attempt at one finger distance")
        self.assertTrue(estimate.identified, estimate.message)
        summary = "final estimate mu %.5g xi %.5g (sd %.2g, %.2g; true %.5g, %.5g), rms %.4f after %d attempt(s)" % (
            estimate.mu, estimate.xi, math.sqrt(max(estimate.covariance[0], 0.0)),
            math.sqrt(max(estimate.covariance[3], 0.0)), rospy.get_param("~world_mu"), rospy.get_param("~world_xi"),
            estimate.rms, len(records))
        rospy.loginfo(summary)
        for name, est in (("mu", estimate.mu), ("xi", estimate.xi)):
            truth = rospy.get_param("~world_" + name)
            self.assertTrue(math.isfinite(est) and est > 0, "%s estimate %r" % (name, est))
            self.assertLessEqual(abs(est - truth), 0.2 * truth, "%s not within 20 %%: %s" % (name, summary))


if __name__ == "__main__":
    rospy.init_node("test_e2e_goals")
    if not rospy.has_param("~world_mu"):
        del E2EGoals.test_2_estimate  # only scenarios that name the true friction check the estimate
    rostest.rosrun(PKG, "e2e_goals", E2EGoals, sys.argv)
