#!/usr/bin/python3
"""End-to-end fault: a helper node (the planner or the friction estimator) is SIGKILLed in the
middle of a goal on pivot_demo.launch. The goal must abort with a message naming the node, the
master and the executor must live on, the node must respawn (the estimator with its observations
restored from its file), and the next goal must succeed.

Parameters: ~node (e.g. /pivot/planner), ~kill_stage (the feedback stage at which it is killed),
~expect (a fragment the abort message must hold), ~expect_next (one the next goal's result must hold,
e.g. that it delivered a kept observation), ~target, ~goal_timeout."""
import os
import signal
import sys
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

import tool_reset
from baxter_pivoting.msg import FrictionEstimate
from baxter_pivoting.srv import PlanPivot
from e2e_common import PivotClient, describe

PKG = "baxter_pivoting"
CALLER = "/e2e_fault_kill_node"


def node_pid(name):
    """The pid of a registered node, None when it is not registered or does not answer."""
    try:
        uri = rosgraph.Master(CALLER).lookupNode(name)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(CALLER)
        return pid if code == 1 else None
    except (rosgraph.MasterError, OSError, xmlrpc.client.Error):
        return None


def alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except OSError:
        return False


def latest_friction(timeout=30.0):
    return rospy.wait_for_message("/pivot/friction", FrictionEstimate, timeout=timeout)


class E2EFaultKillNode(unittest.TestCase):
    def test_a_killed_helper_aborts_the_goal_respawns_and_the_next_goal_succeeds(self):
        node = rospy.get_param("~node")
        kill_stage = rospy.get_param("~kill_stage")
        expect = rospy.get_param("~expect")
        expect_next = rospy.get_param("~expect_next", "")
        target = rospy.get_param("~target", 0.79)
        timeout = rospy.get_param("~goal_timeout", 180.0)
        client = PivotClient(wait=120.0)

        # A first goal: the stack works, and the estimator holds observations to restore.
        tool_reset.reset_tool_angle(0.0)
        state, result = client.run(target, timeout, max_attempts=5)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "warm-up goal: " + describe(state, result))
        before = latest_friction()
        self.assertGreaterEqual(before.observations_used, 1)

        victim = node_pid(node)
        executor = node_pid("/pivot/executor")
        self.assertIsNotNone(victim, "%s is not running" % node)
        self.assertIsNotNone(executor, "the executor is not running")
        killed = threading.Event()

        def on_feedback(fb):
            if fb.stage == kill_stage and not killed.is_set():
                os.kill(victim, signal.SIGKILL)
                killed.set()
                rospy.loginfo("killed %s (pid %d) at stage %s", node, victim, fb.stage_name)

        tool_reset.reset_tool_angle(0.0)
        client.send(target, max_attempts=3, on_feedback=on_feedback)
        state, result = client.wait(timeout)
        self.assertTrue(killed.is_set(), "the goal never reached stage %d: %s" % (kill_stage, describe(state, result)))
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertIn(expect, result.message)

        # The master and the executor live on (the executor is the same process).
        self.assertTrue(rosgraph.Master(CALLER).is_online(), "the master died with %s" % node)
        self.assertEqual(node_pid("/pivot/executor"), executor, "the executor died or restarted")
        self.assertTrue(alive(executor))

        # The node comes back as a new process.
        deadline = time.time() + 60.0
        while time.time() < deadline and node_pid(node) in (None, victim):
            time.sleep(0.2)
        respawned = node_pid(node)
        self.assertNotIn(respawned, (None, victim), "%s did not respawn" % node)
        rospy.wait_for_service("/pivot/plan", timeout=60.0)
        rospy.wait_for_service("/pivot/add_observation", timeout=60.0)
        # The estimate survived: the estimator restored its observations, the planner took the
        # latched estimate (the aborted goal added none).
        after = latest_friction()
        self.assertEqual(after.observations_used, before.observations_used, after.message)
        self.assertAlmostEqual(after.mu / before.mu, 1.0, places=6)
        answer = rospy.ServiceProxy("/pivot/plan", PlanPivot)(current_angle=0.0, target_angle=target,
                                                              gravity=float("nan"))
        deadline = time.time() + 10.0
        while abs(answer.mu - after.mu) > 1e-12 * after.mu and time.time() < deadline:
            time.sleep(0.2)  # a just-respawned planner may still be taking the latched estimate
            answer = rospy.ServiceProxy("/pivot/plan", PlanPivot)(current_angle=0.0, target_angle=target,
                                                                  gravity=float("nan"))
        self.assertAlmostEqual(answer.mu, after.mu, delta=1e-12 * after.mu)

        # And the next goal works.
        tool_reset.reset_tool_angle(0.0)
        state, result = client.run(target, timeout, max_attempts=5)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "goal after the respawn: " + describe(state, result))
        self.assertIn(expect_next, result.message)


if __name__ == "__main__":
    rospy.init_node("e2e_fault_kill_node")
    rostest.rosrun(PKG, "e2e_fault_kill_node", E2EFaultKillNode, sys.argv)
