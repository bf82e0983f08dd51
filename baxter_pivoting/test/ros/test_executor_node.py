#!/usr/bin/python3
"""The executor node against a scripted Baxter: this test publishes /robot/state, the left arm's
joint states and gripper state (calibrating on command, or losing the first calibrate as a
not-yet-connected topic does), follows position and velocity commands instantly, and plays the tag
node (/pivot/measure_angle), the planner (/pivot/plan: by default it never answers;
/pivot/velocity_envelope: a flat table at velocity_limit()) and the estimator (/pivot/add_observation)."""
import math
import os
import re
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
from baxter_pivoting.msg import FrictionEstimate, PivotAction, PivotFeedback, PivotGoal, VelocityEnvelopeTable
from baxter_pivoting.srv import (AddObservation, AddObservationResponse, GetVelocityEnvelope,
                                 GetVelocityEnvelopeResponse, MeasureAngle, MeasureAngleResponse, PlanPivot,
                                 PlanPivotResponse)
from e2e_common import wait_done

PKG = "baxter_pivoting"
JOINTS = ["left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"]
# launch/pivot_frames.launch's left_gripper -> pivot transform (translation, quaternion x y z w).
GRIPPER_T_PIVOT = ((0.0, 0.0, -0.015), (-0.5, -0.5, -0.5, 0.5))


def rotate(q, v):
    """v turned by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    # v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(v[i] + 2.0 * w * ux[i] + 2.0 * uux[i] for i in range(3))


def transform(parent, child, translation, rotation):
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = translation
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
     t.transform.rotation.w) = rotation
    return t


def velocity_limit():
    """theta_dot_0 the scripted planner's envelope allows everywhere: the real planner's cap
    (executor_node.test sets it below what the joints deliver at 0 rad), less the envelope's margin."""
    return rospy.get_param("/pivot/envelope/max_velocity") * (1.0 - rospy.get_param("/pivot/envelope/margin"))


def flat_envelope(limit):
    """A table of `limit` rad/s both ways over the planner's angles (no stop or ramp columns)."""
    angles = [0.05 * i for i in range(36)]
    return VelocityEnvelopeTable(radius=rospy.get_param("/pivot/tool/radius"), angles=angles,
                                 max_positive=[limit] * len(angles), max_negative=[limit] * len(angles))


def plan_response(velocity, distance=0.0175, steps=1):
    return PlanPivotResponse(success=True, message="scripted", initial_velocity=velocity, finger_distance=distance,
                             predicted_angle=0.5, predicted_stop_time=0.2, held_at_stop=True, steps_to_goal=steps,
                             success_probability=0.9, mu=0.01, xi=1.0)


class ScriptedBaxter:
    def __init__(self):
        self.lock = threading.Lock()
        self.q = [0.0] * 7
        self.qd = [0.0] * 7
        self.enabled = True
        self.publish_joints = True
        self.commands = []
        self.gripper_commands = []
        self.calibrated = True
        self.calibrate_losses = 0   # calibrate commands to lose (as a topic not yet connected does)
        self.calibrated_at = None   # when the calibration in progress ends
        self.echo = ("", "", 0)     # the last command handled: command, sender, sequence
        self.plan = None            # None: /pivot/plan never answers; else req -> PlanPivotResponse
        self.envelope = None        # None: flat_envelope(velocity_limit()); else req -> GetVelocityEnvelopeResponse
        self.envelope_requests = []
        self.measure = None         # None: the tool at rest at 0; else () -> MeasureAngleResponse
        self.observations = []
        self.identified = False     # what the scripted estimator answers each observation with
        self.tip_published = False
        self.state_pub = rospy.Publisher("/robot/state", AssemblyState, queue_size=1)
        self.joint_pub = rospy.Publisher("/robot/joint_states", JointState, queue_size=1)
        self.gripper_pub = rospy.Publisher("/robot/end_effector/left_gripper/state", EndEffectorState, queue_size=1)
        self.props_pub = rospy.Publisher("/robot/end_effector/left_gripper/properties", EndEffectorProperties,
                                         queue_size=1, latch=True)
        self.props_pub.publish(EndEffectorProperties(id=65538, ui_type=EndEffectorProperties.ELECTRIC_GRIPPER))
        rospy.Subscriber("/robot/limb/left/joint_command", JointCommand, self.on_command, queue_size=100)
        rospy.Subscriber("/robot/end_effector/left_gripper/command", EndEffectorCommand, self.on_gripper,
                         queue_size=100)
        rospy.Service("/pivot/measure_angle", MeasureAngle, self.on_measure)
        rospy.Service("/pivot/plan", PlanPivot, self.on_plan)
        rospy.Service("/pivot/velocity_envelope", GetVelocityEnvelope, self.on_envelope)
        rospy.Service("/pivot/add_observation", AddObservation, self.on_observation)
        # The pivot frame level with the base: the horizontal plane (Debian ships no
        # static_transform_publisher binary, so the test broadcasts it). The gripper hangs off the
        # pivot frame (publish_tip), so that a test can make it appear late.
        self.tf = tf2_ros.StaticTransformBroadcaster()
        self.frames = [transform("base", "pivot", (0.75, 0.45, 0.0), (0.0, 0.0, 0.0, 1.0))]
        self.tf.sendTransform(self.frames)
        self.timer = rospy.Timer(rospy.Duration(0.01), self.tick)

    def publish_tip(self):
        """left_gripper -> pivot as launch/pivot_frames.launch sets it (published as its inverse)."""
        with self.lock:
            if self.tip_published:
                return
            self.tip_published = True
        t, q = GRIPPER_T_PIVOT
        q_inv = (-q[0], -q[1], -q[2], q[3])
        t_inv = tuple(-c for c in rotate(q_inv, t))
        self.frames.append(transform("pivot", "left_gripper", t_inv, q_inv))
        self.tf.sendTransform(self.frames)

    def on_plan(self, req):
        with self.lock:
            plan = self.plan
        if plan is None:
            while not rospy.is_shutdown():
                time.sleep(0.1)
            return PlanPivotResponse(success=False, message="shutting down")
        return plan(req)

    def on_envelope(self, req):
        with self.lock:
            self.envelope_requests.append(req.grasp_radius)
            envelope = self.envelope
        if envelope is None:
            return GetVelocityEnvelopeResponse(success=True, message="scripted", envelope=flat_envelope(velocity_limit()))
        return envelope(req)

    def on_measure(self, req):
        with self.lock:
            measure = self.measure
        if measure is None:
            return MeasureAngleResponse(success=True, message="", angle=0.0, spread=0.001, samples=10)
        return measure()

    def on_observation(self, req):
        with self.lock:
            self.observations.append(req.observation)
            identified = self.identified
        return AddObservationResponse(success=True, message="scripted",
                                      estimate=FrictionEstimate(mu=0.01, xi=1.0, converged=True, identified=identified))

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
            if msg.command == EndEffectorCommand.CMD_CALIBRATE and self.calibrate_losses > 0:
                self.calibrate_losses -= 1
                return
            self.echo = (msg.command, msg.sender, msg.sequence)
            if msg.command == EndEffectorCommand.CMD_CALIBRATE:
                self.calibrated, self.calibrated_at = False, time.time() + 0.5

    def tick(self, _):
        with self.lock:
            self.q = [q + 0.01 * qd for q, qd in zip(self.q, self.qd)]
            enabled, joints = self.enabled, self.publish_joints
            q, qd = list(self.q), list(self.qd)
            if self.calibrated_at is not None and time.time() >= self.calibrated_at:
                self.calibrated, self.calibrated_at = True, None
            calibrated, echo = self.calibrated, self.echo
        self.state_pub.publish(AssemblyState(ready=True, enabled=enabled))
        if joints:
            self.joint_pub.publish(JointState(name=JOINTS, position=q, velocity=qd, effort=[0.0] * 7))
        self.gripper_pub.publish(EndEffectorState(id=65538, enabled=1, calibrated=int(calibrated), ready=int(calibrated),
                                                  position=0.0, command=echo[0], command_sender=echo[1],
                                                  command_sequence=echo[2]))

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
            self.robot.calibrated, self.robot.calibrate_losses, self.robot.calibrated_at = True, 0, None
            self.robot.plan = None
            self.robot.measure = None
            self.robot.envelope = None
        rospy.sleep(0.3)

    def wait_for_hold(self):
        """The hold command and the action result travel on different connections, so the result may
        arrive first: wait for the position hold, bounded."""
        deadline = time.time() + 2.0
        while self.robot.last_command().mode != JointCommand.POSITION_MODE and time.time() < deadline:
            time.sleep(0.01)
        self.assertEqual(self.robot.last_command().mode, JointCommand.POSITION_MODE)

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
        pose = rospy.get_param("/pivot/start_pose/left")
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

    def test_long_echoed_string_is_cut(self):
        state, result = self.run_goal(PivotGoal(target_angle=0.5, side="x" * 10000), 10.0)
        self.assertEqual(state, GoalStatus.REJECTED)
        self.assertIn("side", result.message)
        self.assertIn("10000 characters", result.message)
        self.assertLess(len(result.message), 400, result.message[:500])

    def test_goal_waits_for_a_calibration_whose_first_command_was_lost(self):
        # A goal sent right after start-up: the first calibrate goes out before the gripper's
        # command topic is connected and is lost. The executor must see it unanswered, send it
        # again, and wait for the calibration (0.5 s here) within timeouts/gripper.
        with self.robot.lock:
            self.robot.calibrated, self.robot.calibrate_losses = False, 1
        rospy.sleep(0.3)  # the executor has seen the uncalibrated state
        planning = threading.Event()

        def fb(f):
            if f.stage == PivotFeedback.STAGE_PLANNING:
                planning.set()

        self.client.send_goal(PivotGoal(target_angle=0.5), feedback_cb=fb)
        deadline = time.time() + 15.0
        while not planning.is_set() and time.time() < deadline and not wait_done(self.client, 0.0):
            time.sleep(0.02)
        if not planning.is_set():
            self.fail("the goal ended before planning: %s" % (self.client.get_result() or "no result").message)
        self.client.cancel_goal()
        self.assertTrue(wait_done(self.client, 5.0))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        with self.robot.lock:
            calibrates = [c for c in self.robot.gripper_commands if c.command == EndEffectorCommand.CMD_CALIBRATE]
            self.assertTrue(self.robot.calibrated)
        self.assertGreaterEqual(len(calibrates), 2)

    def test_cancel_arriving_while_planning_names_planning(self):
        # The cancel arrives after the planner's answer, while the goal thread still prepares the
        # pivot (here: waits for the gripper's tf, which appears 0.3 s later); the stage that
        # starts next must not be named as the one cancelled.
        self.assertFalse(self.robot.tip_published, "this test needs the gripper frame to appear late")
        velocity = velocity_limit() / 2.0

        def plan(req):
            if req.explore_away_from:  # the identification probe, the last request: cancel after it
                threading.Timer(0.05, self.client.cancel_goal).start()
                threading.Timer(0.3, self.robot.publish_tip).start()
            return plan_response(velocity)

        with self.robot.lock:
            self.robot.plan = plan
            first = len(self.robot.commands)
        state, result = self.run_goal(PivotGoal(target_angle=0.5), 30.0)
        self.assertEqual(state, GoalStatus.PREEMPTED, result.message)
        self.assertIn("cancelled during planning", result.message)
        self.wait_for_hold()
        with self.robot.lock:  # stage 1 never started: no velocity but the stop's zeros
            moving = [c for c in self.robot.commands[first:]
                      if c.mode == JointCommand.VELOCITY_MODE and any(v != 0.0 for v in c.command)]
        self.assertEqual(moving, [])

    def scripted_pivot(self, velocity, after):
        """The planner answers `velocity`; measurements give 0 until a velocity command was seen,
        then `after()`."""
        self.robot.publish_tip()
        with self.robot.lock:
            first = len(self.robot.commands)

        def measure():
            with self.robot.lock:
                moved = any(c.mode == JointCommand.VELOCITY_MODE for c in self.robot.commands[first:])
            if not moved:
                return MeasureAngleResponse(success=True, message="", angle=0.0, spread=0.001, samples=10)
            return after()

        with self.robot.lock:
            self.robot.plan = lambda req: plan_response(velocity)
            self.robot.measure = measure

    def test_lost_tool_is_counted_and_named(self):
        limit = velocity_limit()
        self.scripted_pivot(limit / 2.0, lambda: MeasureAngleResponse(
            success=False, message="tag not seen: no detection in 40 frames within 1 s"))
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=3), 60.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("tool lost: no tag after the pivot", result.message)
        self.assertIn("tag not seen", result.message)
        # The pivot was executed: it counts, and its record says what was commanded.
        self.assertEqual(result.attempts, 1)
        self.assertEqual(len(result.records), 1)
        record = result.records[0]
        self.assertEqual(record.attempt, 1)
        self.assertAlmostEqual(record.finger_distance, 0.0175)
        self.assertGreater(record.initial_velocity, 0.5 * limit / 2.0)
        self.assertTrue(math.isnan(record.observed_angle))
        self.assertFalse(record.reached)
        self.wait_for_hold()

    def test_plan_at_the_velocity_limit_is_accepted(self):
        # The planner's grid may hold the envelope's limit a rounding above it: that is the limit.
        limit = velocity_limit()
        with self.robot.lock:
            seen = len(self.robot.observations)
        self.scripted_pivot(math.nextafter(limit, math.inf), lambda: MeasureAngleResponse(
            success=True, message="", angle=0.5, spread=0.001, samples=10))
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 60.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.attempts, 1)
        with self.robot.lock:
            observations = self.robot.observations[seen:]
        self.assertEqual(len(observations), 1)
        self.assertGreater(observations[0].initial_velocity, 0.8 * limit)

    def test_stage1_follows_the_planners_envelope(self):
        # Each goal fetches the planner's table for the grasp in use (the configured r here) and
        # checks the plan against it: a plan above a table the planner halved is refused, naming it.
        half = velocity_limit() / 2.0
        with self.robot.lock:
            self.robot.envelope = lambda req: GetVelocityEnvelopeResponse(success=True, message="scripted",
                                                                          envelope=flat_envelope(half))
            asked = len(self.robot.envelope_requests)
        self.scripted_pivot(1.5 * half, lambda: MeasureAngleResponse(success=True, message="", angle=0.5, spread=0.001,
                                                                     samples=10))
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 30.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("velocity envelope", result.message)
        delivers = re.search(r"at most ([0-9.eE+-]+) rad/s", result.message)
        self.assertTrue(delivers, result.message)
        self.assertAlmostEqual(float(delivers.group(1)), half, delta=1e-3 * half)
        with self.robot.lock:
            requests = self.robot.envelope_requests[asked:]
        self.assertTrue(requests, "the goal never asked the planner for its envelope")
        self.assertAlmostEqual(requests[0], rospy.get_param("/pivot/tool/radius"), places=9)
        # A planner with no table for the grasp: the goal aborts naming it, before anything moves.
        with self.robot.lock:
            self.robot.envelope = lambda req: GetVelocityEnvelopeResponse(success=False, message="scripted refusal")
        state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 30.0)
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("no velocity envelope", result.message)
        self.assertIn("scripted refusal", result.message)

    def test_unidentified_friction_asks_for_the_closest_landing(self):
        # While the estimate is not identified the executor asks the planner for the closest landing
        # of a target the estimate cannot reach, and pivots with it (steps_to_goal -1); once the
        # estimator says identified, an unreachable target is the planner's failure again.
        limit = velocity_limit()
        self.scripted_pivot(limit / 2.0, lambda: MeasureAngleResponse(
            success=True, message="", angle=0.5, spread=0.001, samples=10))
        requests = []

        def plan(req):
            with self.robot.lock:
                requests.append(req)
            return plan_response(limit / 2.0, steps=-1)

        with self.robot.lock:
            self.robot.plan = plan
            self.robot.identified = True  # the answer to this goal's observation
        try:
            state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 60.0)
            self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
            self.assertEqual(result.attempts, 1)
            with self.robot.lock:
                asked = list(requests)
                del requests[:]
            self.assertGreaterEqual(len(asked), 1)
            self.assertTrue(all(r.closest_if_unreachable for r in asked), [r.closest_if_unreachable for r in asked])
            self.assertTrue(any(r.explore_away_from for r in asked), "no identification probe while unidentified")
            self.scripted_pivot(limit / 2.0, lambda: MeasureAngleResponse(
                success=True, message="", angle=0.5, spread=0.001, samples=10))
            with self.robot.lock:
                self.robot.plan = plan
            state, result = self.run_goal(PivotGoal(target_angle=0.5, max_attempts=1), 60.0)
            with self.robot.lock:
                asked = list(requests)
            self.assertGreaterEqual(len(asked), 1)
            self.assertFalse(any(r.closest_if_unreachable for r in asked))
            self.assertFalse(any(r.explore_away_from for r in asked))
        finally:
            with self.robot.lock:
                self.robot.identified = False

    def start_executor_with(self, name, key, value):
        """Runs a second executor whose private parameters are the first one's plus key: value."""
        rospy.set_param("/pivot/" + name, rospy.get_param("/pivot/executor"))
        rospy.set_param("/pivot/%s/%s" % (name, key), value)
        exe = subprocess.check_output(["catkin_find", "--first-only", "--libexec", PKG, "executor"]).decode().strip()
        proc = subprocess.run([exe, "__name:=" + name, "__ns:=/pivot"], env=dict(os.environ), capture_output=True,
                              timeout=30)
        rospy.delete_param("/pivot/" + name)
        return proc.returncode, (proc.stdout + proc.stderr).decode()

    def test_bad_parameter_stops_the_node_naming_it(self):
        code, output = self.start_executor_with("bad_executor", "command_rate", 20.0)
        self.assertEqual(code, 1)
        self.assertIn("command_rate", output)

    def test_unknown_parameter_stops_the_node_naming_it(self):
        # A misspelt key would otherwise leave the yaml's value in force without a word.
        code, output = self.start_executor_with("typo_executor", "stage1/max_inital_velocity", 21.0)
        self.assertEqual(code, 1, output[-2000:])
        self.assertIn("unknown parameter(s) /pivot/typo_executor/stage1/max_inital_velocity", output)


if __name__ == "__main__":
    rospy.init_node("test_executor_node")
    rostest.rosrun(PKG, "executor_node", ExecutorNode, sys.argv)
