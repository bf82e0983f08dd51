#!/usr/bin/python3
"""A single-node launch file fills in the shared parameters it needs only where they are absent:
it never overwrites what the running stack set (test/ros/planner_shared_params.test)."""
import os
import subprocess
import sys
import time
import unittest

import rosgraph
import rospy
import rostest

from baxter_pivoting.srv import PlanPivot

# bench/pivot_bench.py: stopping a launch's process group, shared with the benches that start ROS.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
from pivot_bench import stop_group  # noqa: E402

PKG = "baxter_pivoting"
WAIT = 60.0
STACK = {"/pivot/initial_friction/mu": 0.1, "/pivot/initial_friction/xi": 1.0, "/pivot/side": "right",
         "/pivot/tool/static_friction": 2.5}


def wait_node(name, timeout=WAIT):
    master = rosgraph.Master("/test_planner_shared_params")
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            master.lookupNode(name)
            return True
        except rosgraph.MasterError:
            time.sleep(0.1)
    return False


class SharedParams(unittest.TestCase):
    def launch(self, launch_file):
        proc = subprocess.Popen(["roslaunch", PKG, launch_file], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                env=dict(os.environ), start_new_session=True)
        self.addCleanup(self.stop, proc)
        return proc

    @staticmethod
    def stop(proc):
        stop_group(proc, 30.0)

    def assert_stack_kept(self, launch_file):
        for name, value in STACK.items():
            self.assertEqual(rospy.get_param(name), value, "%s overwrote %s" % (launch_file, name))
        # What the stack had not set is filled in from config/tool.yaml.
        self.assertAlmostEqual(rospy.get_param("/pivot/tool/d0"), 0.0189)
        self.assertAlmostEqual(rospy.get_param("/pivot/tool/mass"), 0.024)

    def test_planner_launch_keeps_the_stacks_friction_and_side(self):
        self.launch("planner.launch")
        rospy.wait_for_service("/pivot/plan", timeout=WAIT)
        self.assert_stack_kept("planner.launch")
        # The planner itself started from the stack's friction, not tool.yaml's.
        answer = rospy.ServiceProxy("/pivot/plan", PlanPivot)(current_angle=0.0, target_angle=0.52,
                                                              gravity=float("nan"))
        self.assertAlmostEqual(answer.mu, 0.1)
        self.assertAlmostEqual(answer.xi, 1.0)

    def test_estimator_and_tag_angle_launches_keep_them_too(self):
        self.launch("friction_estimator.launch")
        rospy.wait_for_service("/pivot/add_observation", timeout=WAIT)
        self.assert_stack_kept("friction_estimator.launch")
        self.launch("tag_angle.launch")
        self.assertTrue(wait_node("/pivot/tag_angle"), "tag_angle did not start")
        rospy.wait_for_service("/pivot/measure_angle", timeout=WAIT)
        self.assert_stack_kept("tag_angle.launch")


if __name__ == "__main__":
    rospy.init_node("test_planner_shared_params")
    rostest.rosrun(PKG, "planner_shared_params", SharedParams)
