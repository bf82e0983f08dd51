#!/usr/bin/python3
"""The executor node against a scripted Baxter: this test publishes /robot/state, the left arm's
joint states and gripper state, follows position and velocity commands instantly, answers
/pivot/measure_angle, and offers a /pivot/plan that never answers."""
import os
import subprocess
import sys
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import JointState

from baxter_core_msgs.msg import (AssemblyState, EndEffectorCommand, EndEffectorProperties, EndEffectorState,
                                  JointCommand)
from baxter_pivoting.msg import PivotAction, PivotFeedback, PivotGoal
from baxter_pivoting.srv import MeasureAngle, MeasureAngleResponse, PlanPivot
from e2e_common import wait_done

PKG = "baxter_pivoting"
JOINTS = ["left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"]


class ScriptedBaxter:
    def __init__(self):
        self.lock = threading.Lock()
        self.q = [0.0] * 7
        self.qd = [0.0] * 7
        self.enabled = True
        self.publish_joints = True
        self.commands = []
        self.gripper_commands = []
        self.state_pub = rospy.Publisher("/robot/state", AssemblyState, queue_size=1)
        self.joint_pub = rospy.Publisher("/robot/joint_states", JointState, queue_size=1)
        self.gripper_pub = rospy.Publisher("/robot/end_effector/left_gripper/state", EndEffectorState, queue_size=1)
        self.props_pub = rospy.Publisher("/robot/end_effector/left_gripper/properties", EndEffectorProperties,
                                         queue_size=1, latch=True)
        self.props_pub.publish(EndEffectorProperties(id=65538, ui_type=EndEffectorProperties.ELECTRIC_GRIPPER))
        rospy.Subscriber("/robot/limb/left/joint_command", JointCommand, self.on_command, queue_size=100)
        rospy.Subscriber("/robot/end_effector/left_gripper/command", EndEffectorCommand, self.on_gripper,
                         queue_size=100)
        rospy.Service("/pivot/measure_angle", MeasureAngle, lambda req: MeasureAngleResponse(
            success=True, message="", angle=0.0, spread=0.001, samples=10))
        rospy.Service("/pivot/plan", PlanPivot, self.never_answer)
        # The pivot frame level with the base: the horizontal plane (Debian ships no
        # static_transform_publisher binary, so the test broadcasts it).
        self.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "base"
        t.child_frame_id = "pivot"
        t.transform.translation.x, t.transform.translation.y = 0.75, 0.45
        t.transform.rotation.w = 1.0
        self.tf.sendTransform(t)
        self.timer = rospy.Timer(rospy.Duration(0.01), self.tick)

    def never_answer(self, req):
        while not rospy.is_shutdown():
            time.sleep(0.1)

    def on_command(self, msg):
        with self.lock:
            self.commands.append(msg)
            for name, value in zip(msg.names, msg.command):
                i = JOINTS.index(name)
                if msg.mode == JointCommand.POSITION_MODE:
                    self.q[i], self.qd[i] = value, 0.0
                elif msg.mode == JointCommand.VELOCITY_MODE:
                    self.qd[i] = value

    def on_gripper(self, msg):
        with self.lock:
            self.gripper_commands.append(msg)

    def tick(self, _):
        with self.lock:
            self.q = [q + 0.01 * qd for q, qd in zip(self.q, self.qd)]
            enabled, joints = self.enabled, self.publish_joints
            q, qd = list(self.q), list(self.qd)
        self.state_pub.publish(AssemblyState(ready=True, enabled=enabled))
        if joints:
            self.joint_pub.publish(JointState(name=JOINTS, position=q, velocity=qd, effort=[0.0] * 7))
        self.gripper_pub.publish(EndEffectorState(id=65538, enabled=1, calibrated=1, ready=1, position=0.0))

    def last_command(self):
        with self.lock:
            return self.commands[-1] if self.commands else None


class ExecutorNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.robot = ScriptedBaxter()
        cls.client = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "no /pivot/pivot"

    def run_goal(self, goal, timeout=20.0, feedback_cb=None):
        self.client.send_goal(goal, feedback_cb=feedback_cb)
        self.assertTrue(wait_done(self.client, timeout), "no result in %.0f s" % timeout)
        return self.client.get_state(), self.client.get_result()

    def setUp(self):
        with self.robot.lock:
            self.robot.enabled = True
            self.robot.publish_joints = True
        rospy.sleep(0.3)

    def test_bad_goals_rejected_with_reason(self):
        for goal, words in ((PivotGoal(target_angle=float("nan")), ["target_angle", "finite"]),
                            (PivotGoal(target_angle=2.5), ["outside"]),
                            (PivotGoal(target_angle=-0.5), ["outside"]),
                            (PivotGoal(target_angle=0.5, tolerance=-0.01), ["tolerance"]),
                            (PivotGoal(target_angle=0.5, tolerance=float("inf")), ["tolerance"]),
                            (PivotGoal(target_angle=0.5, max_attempts=100000), ["max_attempts"]),
                            (PivotGoal(target_angle=0.5, side="right"), ["side", "right"])):
            state, result = self.run_goal(goal, 10.0)
            self.assertEqual(state, GoalStatus.REJECTED, str(goal))
            for w in words:
                self.assertIn(w, result.message)

    def test_disabled_robot_aborts(self):
        with self.robot.lock:
            self.robot.enabled = False
        rospy.sleep(0.2)
        state, result = self.run_goal(PivotGoal(target_angle=0.5), 10.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("disabled", result.message)
        self.assertFalse(result.success)

    def test_planner_not_answering_aborts_and_stops_the_arm(self):
        with self.robot.lock:  # away from the start pose, so that the reset has to move the arm
            self.robot.q = [0.0] * 7
        rospy.sleep(0.3)  # the executor must see the new joint states before the goal's first hold
        with self.robot.lock:
            first = len(self.robot.commands)
        start = rospy.get_time()
        state, result = self.run_goal(PivotGoal(target_angle=0.5), 30.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("planner", result.message)
        self.assertIn("did not answer", result.message)
        self.assertIn("planning", result.message)
        # The arm was brought to the start pose first, and is left in position hold (the hold and
        # the result travel on different connections: wait for it, bounded).
        deadline = time.time() + 2.0
        while self.robot.last_command().mode != JointCommand.POSITION_MODE and time.time() < deadline:
            time.sleep(0.01)
        self.assertEqual(self.robot.last_command().mode, JointCommand.POSITION_MODE)
        pose = rospy.get_param("/pivot/executor/start_pose/left")
        with self.robot.lock:
            for q, p in zip(self.robot.q, pose):
                self.assertAlmostEqual(q, p, delta=0.02)
            commands = self.robot.commands[first:]
        self.assertLess(rospy.get_time() - start, 25.0)
        # The return to the start pose is position mode, streamed along a smooth trajectory: many
        # small steps, never one jump (the whole move is ~1.7 rad on e1), ending on the start pose
        # itself. A step covers reset/max_velocity over one 10 ms cycle, or over a few when a busy
        # machine delays the loop: bounded by 20 cycles' worth. (After the abort the arm is stopped.)
        arrived = [i for i, c in enumerate(commands)
                   if c.mode == JointCommand.POSITION_MODE and max(abs(q - p) for q, p in zip(c.command, pose)) < 1e-9]
        self.assertTrue(arrived, "no position command on the start pose")
        reset = commands[:arrived[0] + 1]
        self.assertTrue(all(c.mode == JointCommand.POSITION_MODE for c in reset), sorted(set(c.mode for c in reset)))
        self.assertGreater(len(reset), 100, "%d commands, first %s" % (len(reset), [list(c.command) for c in commands[:3]]))
        max_velocity = rospy.get_param("/pivot/executor/reset/max_velocity")
        steps = [max(abs(a - b) for a, b in zip(c1.command, c0.command)) for c0, c1 in zip(reset, reset[1:])]
        self.assertLess(max(steps), 20 * 0.01 * max_velocity)

    def test_second_goal_rejected_and_cancel_preempts(self):
        planning = threading.Event()

        def fb(f):
            if f.stage == PivotFeedback.STAGE_PLANNING:
                planning.set()

        self.client.send_goal(PivotGoal(target_angle=0.5), feedback_cb=fb)
        deadline = time.time() + 15.0
        while not planning.is_set() and time.time() < deadline:
            time.sleep(0.02)
        self.assertTrue(planning.is_set())
        other = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
        self.assertTrue(other.wait_for_server(rospy.Duration(5.0)))
        other.send_goal(PivotGoal(target_angle=0.3))
        self.assertTrue(wait_done(other, 5.0))
        self.assertEqual(other.get_state(), GoalStatus.REJECTED)
        self.assertIn("already active", other.get_result().message)
        self.client.cancel_goal()
        self.assertTrue(wait_done(self.client, 5.0))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertIn("cancelled during planning", self.client.get_result().message)
        # The tool is gripped again and the arm holds. The hold command and the action result
        # travel on different connections, so the result may arrive first: wait for it, bounded.
        deadline = time.time() + 2.0
        while self.robot.last_command().mode != JointCommand.POSITION_MODE and time.time() < deadline:
            time.sleep(0.01)
        self.assertEqual(self.robot.last_command().mode, JointCommand.POSITION_MODE)
        with self.robot.lock:
            last_go = [c for c in self.robot.gripper_commands if c.command == "go"][-1]
        self.assertIn('"position": 0', last_go.args)

    def test_joint_states_stopping_aborts(self):
        def stop_joints_when_planning(f):
            if f.stage == PivotFeedback.STAGE_PLANNING:
                with self.robot.lock:
                    self.robot.publish_joints = False

        state, result = self.run_goal(PivotGoal(target_angle=0.5), 20.0, stop_joints_when_planning)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("joint states stopped", result.message)

    def test_bad_parameter_stops_the_node_naming_it(self):
        rospy.set_param("/pivot/bad_executor", rospy.get_param("/pivot/executor"))
        rospy.set_param("/pivot/bad_executor/command_rate", 20.0)
        exe = subprocess.check_output(["catkin_find", "--first-only", "--libexec", PKG, "executor"]).decode().strip()
        env = dict(os.environ)
        proc = subprocess.run([exe, "__name:=bad_executor", "__ns:=/pivot"], env=env, capture_output=True,
                              timeout=30)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("command_rate", (proc.stdout + proc.stderr).decode())


if __name__ == "__main__":
    rospy.init_node("test_executor_node")
    rostest.rosrun(PKG, "executor_node", ExecutorNode, sys.argv)
