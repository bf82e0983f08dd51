#!/usr/bin/python3
"""End-to-end: pivoting while reaching a target gripper pose (Pivot.action's target_pose) on the
simulated Baxter with the real nodes.

Private parameter `scenario` picks the test case:
  combined  `goals` goals, each from the start pose (a plain goal for the tool's current angle puts
            the arm there) to the start pose's gripper moved by `offset` (m, base frame) and turned
            `yaw` rad about the vertical, tool 0 -> `target`: each ends within the tolerance and
            with the gripper within `position_tolerance` m / `orientation_tolerance` rad of the pose
            (measured through tf, not the executor's own result); at least
            `min_first_attempt_successes` in one attempt, each within `max_attempts`; with
            `several_attempts`, some goal needed more than one (later attempts start at the pose).
  limits    a pose out of the arm's reach is aborted before the arm moves, naming the binding limit;
            bad poses are rejected (NaN quaternion) or aborted (unknown frame) with the reason; a
            cancel during the reach stops the arm within a command cycle; a pose with the wrist
            pitch w1 at its upper limit, which stage 1 would pass, is aborted naming left_w1 when the
            goal must combine, and reached after a pivot at the start pose when it may fall back
            (stage 1 from the pose would pass it too); from a pose with w1 at its lower limit, which a
            reach's final segment would have to pass, the goal that may fall back reaches then pivots
            (stage 1 from the pose, away from the limit) and the gripper stays near the pose.
  tilted    a combined goal to a pose whose pivot plane is tilted by `tilt` rad (the approach axis
            tipped down, as e2e_gravity's start pose) while the start pose's is horizontal: every
            record carries the target plane's in-plane gravity (`expected_gravity` magnitude), the
            tool reaches `target` and the gripper the pose.
"""
import math
import sys
import threading
import unittest

import xml.etree.ElementTree as ElementTree

import rospy
import rostest
import tf2_ros
from baxter_core_msgs.msg import JointCommand
from sensor_msgs.msg import JointState
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped

import tool_reset
from e2e_common import STAGE, ArmWatcher, PivotClient, describe

PKG = "baxter_pivoting"


def quat_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def quat_angle(a, b):
    """Angle (rad) of the rotation between two unit quaternions."""
    dot = abs(sum(x * y for x, y in zip(a, b)))
    return 2.0 * math.acos(min(1.0, dot))


class Reach:
    """The gripper pose through tf (what robot_state_publisher says of the arm's joint states)."""

    def __init__(self):
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.base = rospy.get_param("/pivot/base_frame")
        self.gripper = rospy.get_param("/pivot/side") + "_gripper"

    def gripper_pose(self):
        rospy.sleep(0.3)  # joint states after the motion
        t = self.buffer.lookup_transform(self.base, self.gripper, rospy.Time(0), rospy.Duration(5.0)).transform
        return ((t.translation.x, t.translation.y, t.translation.z),
                (t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w))

    def pose_stamped(self, position, orientation, frame=None):
        p = PoseStamped()
        p.header.frame_id = frame or self.base
        p.pose.position.x, p.pose.position.y, p.pose.position.z = position
        p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z, p.pose.orientation.w = orientation
        return p

    def axis_of(self, frame, column):
        """A column of `frame`'s rotation in the base frame (its x, y or z axis)."""
        r = self.buffer.lookup_transform(self.base, frame, rospy.Time(0), rospy.Duration(5.0)).transform.rotation
        x, y, z, w = r.x, r.y, r.z, r.w
        m = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
        return [m[i][column] for i in range(3)]

    def turned(self, pose, axis, angle):
        """`pose` turned by `angle` about the base-frame unit `axis` through its origin."""
        s = math.sin(0.5 * angle)
        return pose[0], quat_multiply((axis[0] * s, axis[1] * s, axis[2] * s, math.cos(0.5 * angle)), pose[1])

    def moved(self, start, offset, yaw):
        (p, q) = start
        q_yaw = (0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))
        return tuple(a + b for a, b in zip(p, offset)), quat_multiply(q_yaw, q)


def to_start_pose(client, timeout=60.0):
    """A plain goal for the tool's current angle (about 0 after the reset): the executor returns the
    arm to the start pose and finds the target reached."""
    tool_reset.reset_tool_angle(0.0)
    state, result = client.run(0.0, timeout, max_attempts=1, tolerance=0.1)
    if state != GoalStatus.SUCCEEDED:
        raise RuntimeError("could not put the arm at the start pose: %s" % describe(state, result))


class E2ECombined(unittest.TestCase):
    def test_combined_goals(self):
        client = PivotClient(wait=120.0)
        reach = Reach()
        target = rospy.get_param("~target")
        goals = rospy.get_param("~goals", 1)
        offset = rospy.get_param("~offset")
        yaw = rospy.get_param("~yaw")
        max_attempts = rospy.get_param("~max_attempts", 4)
        timeout = rospy.get_param("~goal_timeout", 120.0)
        min_first = rospy.get_param("~min_first_attempt_successes", goals)
        pos_tol = rospy.get_param("~position_tolerance", 0.01)
        rot_tol = rospy.get_param("~orientation_tolerance", 0.05)
        self.assertAlmostEqual(math.sqrt(sum(x * x for x in offset)), 0.3, delta=0.01)
        delta = rospy.get_param("/pivot/executor/default_tolerance")
        first = 0
        most_attempts = 0
        for i in range(goals):
            to_start_pose(client)
            tool_reset.reset_tool_angle(0.0)
            if rospy.get_param("~reset_friction", False):
                tool_reset.reset_friction_to_prior()
            start = reach.gripper_pose()
            goal_p, goal_q = reach.moved(start, offset, yaw)
            state, result = client.run(target, timeout, max_attempts=max_attempts,
                                       target_pose=reach.pose_stamped(goal_p, goal_q), reach_mode=0)
            rospy.loginfo("goal %d: %s", i + 1, describe(state, result))
            self.assertEqual(state, GoalStatus.SUCCEEDED, "goal %d: %s" % (i + 1, describe(state, result)))
            self.assertTrue(result.success)
            self.assertTrue(result.combined, "goal %d fell back: %s" % (i + 1, result.reach_limit))
            self.assertLessEqual(abs(result.final_angle - target), delta + 1e-9)
            self.assertLessEqual(result.attempts, max_attempts)
            # The reach was reported, and the arm really is at the pose (tf, not the result).
            self.assertIn(STAGE.STAGE_REACHING, client.stages_seen())
            end_p, end_q = reach.gripper_pose()
            dist = math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, goal_p)))
            ang = quat_angle(end_q, goal_q)
            rospy.loginfo("goal %d: %d attempt(s), final angle %.4f, gripper %.4f m / %.4f rad from the pose "
                          "(result: %.4f m / %.4f rad)", i + 1, result.attempts, result.final_angle, dist, ang,
                          result.pose_position_error, result.pose_orientation_error)
            self.assertLess(dist, pos_tol)
            self.assertLess(ang, rot_tol)
            self.assertAlmostEqual(result.pose_position_error, dist, delta=0.003)
            if result.attempts == 1:
                first += 1
            most_attempts = max(most_attempts, result.attempts)
        self.assertGreaterEqual(first, min_first, "%d of %d goals in one attempt" % (first, goals))
        if rospy.get_param("~several_attempts", False):
            self.assertGreaterEqual(most_attempts, 2, "every goal took one attempt: the scenario did not test later ones")


def pose_at_wrist_limit(reach, margin=0.02, upper=True):
    """The gripper pose of the start pose with w1 `margin` rad below its upper limit (the direction
    stage 1 turns it for a pivot towards larger angles; `upper` false: above its lower limit), found
    by moving the arm there in position mode and reading tf; the arm stays there."""
    side = rospy.get_param("/pivot/side")
    names = [side + "_" + j for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
    state = rospy.wait_for_message("/robot/joint_states", JointState, timeout=5.0)
    q = [state.position[state.name.index(n)] for n in names]
    urdf = ElementTree.fromstring(rospy.get_param("/robot_description"))
    limit = [j.find("limit") for j in urdf.iter("joint") if j.get("name") == side + "_w1"][0]
    q[5] = float(limit.get("upper")) - margin if upper else float(limit.get("lower")) + margin
    pub = rospy.Publisher("/robot/limb/%s/joint_command" % side, JointCommand, queue_size=10)
    end = rospy.get_time() + 6.0
    rate = rospy.Rate(100)
    while rospy.get_time() < end and not rospy.is_shutdown():
        pub.publish(JointCommand(mode=JointCommand.POSITION_MODE, command=q, names=names))
        rate.sleep()
    pose = reach.gripper_pose()
    pub.unregister()
    return pose


class E2EReachLimits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = PivotClient(wait=120.0)
        cls.reach = Reach()
        cls.arm = ArmWatcher(rospy.get_param("/pivot/side"))
        to_start_pose(cls.client)

    def test_1_unreachable_pose_is_aborted_naming_the_limit_before_the_arm_moves(self):
        start = self.reach.gripper_pose()
        far_p, far_q = self.reach.moved(start, (1.2, 0.0, 0.0), 0.0)
        state, result = self.client.run(0.52, 60.0, max_attempts=1, target_pose=self.reach.pose_stamped(far_p, far_q),
                                        reach_mode=0)
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertFalse(result.success)
        self.assertIn("pose unreachable", result.reach_limit)
        self.assertIn("pose unreachable", result.message)
        self.assertFalse(result.combined)
        self.assertEqual(result.attempts, 0)
        end_p, _ = self.reach.gripper_pose()
        self.assertLess(math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, start[0]))), 0.005)

    def test_2_bad_poses_are_refused_with_the_reason(self):
        start = self.reach.gripper_pose()
        state, result = self.client.run(0.52, 20.0, target_pose=self.reach.pose_stamped(
            start[0], (float("nan"), 0.0, 0.0, 1.0)))
        self.assertEqual(state, GoalStatus.REJECTED, describe(state, result))
        self.assertIn("orientation", result.message)
        state, result = self.client.run(0.52, 20.0, target_pose=self.reach.pose_stamped(start[0], start[1]),
                                        reach_mode=7)
        self.assertEqual(state, GoalStatus.REJECTED, describe(state, result))
        self.assertIn("reach_mode 7", result.message)
        state, result = self.client.run(0.52, 20.0, target_pose=self.reach.pose_stamped(start[0], start[1],
                                                                                        frame="no_such_frame"))
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertIn("no_such_frame", result.message)

    def test_3_cancel_during_the_reach_stops_the_arm(self):
        start = self.reach.gripper_pose()
        goal_p, goal_q = self.reach.moved(start, (-0.1, 0.2, 0.2), 0.5)
        cancelled = threading.Event()
        moving_at_cancel = []

        def on_feedback(fb):
            # Cancel once the approach is under way (the arm moving), not at its first cycle.
            if fb.stage == STAGE.STAGE_REACHING and not cancelled.is_set() and (self.arm.arm_speed() or 0.0) > 0.05:
                moving_at_cancel.append(self.arm.arm_speed())
                cancelled.set()
                self.client.client.cancel_goal()

        tool_reset.reset_tool_angle(0.0)
        self.client.send(0.52, max_attempts=1, on_feedback=on_feedback,
                         target_pose=self.reach.pose_stamped(goal_p, goal_q), reach_mode=0)
        state, result = self.client.wait(120.0)
        self.assertTrue(cancelled.is_set(), "the reach was never reported moving: %s" % describe(state, result))
        self.assertEqual(state, GoalStatus.PREEMPTED, describe(state, result))
        self.assertIn("reaching", result.message)
        self.assertEqual(result.attempts, 0)
        # The arm stops: the approach runs in velocity mode, and the zero command that follows the cancel
        # takes effect at once (the joints brake at their limits, a few hundredths of a second).
        self.assertTrue(self.arm.wait_until_still(threshold=2e-3, timeout=1.0),
                        "arm still moving at %s rad/s (%s at the cancel)" % (self.arm.arm_speed(), moving_at_cancel))
        rospy.sleep(0.5)
        self.assertLess(self.arm.arm_speed(), 2e-3)
        # Stopped on the way, short of the pose.
        self.assertGreater(result.pose_position_error, 0.05)

    def test_4_a_pose_at_the_wrist_limit_names_it_and_falls_back_when_allowed(self):
        goal_p, goal_q = pose_at_wrist_limit(self.reach)
        to_start_pose(self.client)
        start = self.reach.gripper_pose()
        # Must combine: aborted before the arm moves, naming the joint and the limit.
        state, result = self.client.run(0.52, 60.0, max_attempts=1, target_pose=self.reach.pose_stamped(goal_p, goal_q),
                                        reach_mode=0)
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertIn("left_w1", result.reach_limit)
        self.assertIn("position limit", result.reach_limit)
        self.assertIn("left_w1", result.message)
        self.assertEqual(result.attempts, 0)
        end_p, _ = self.reach.gripper_pose()
        self.assertLess(math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, start[0]))), 0.005)
        # May fall back: pivot at the start pose, then reach the pose.
        tool_reset.reset_tool_angle(0.0)
        tool_reset.reset_friction_to_prior()
        state, result = self.client.run(0.52, 180.0, max_attempts=4, target_pose=self.reach.pose_stamped(goal_p, goal_q),
                                        reach_mode=1)
        self.assertEqual(state, GoalStatus.SUCCEEDED, describe(state, result))
        self.assertFalse(result.combined)
        self.assertIn("left_w1", result.reach_limit)
        # Stage 1 from the pose would pass w1's limit too: the pivot happened at the start pose.
        self.assertEqual(result.fallback, "pivot then reach")
        self.assertLessEqual(abs(result.final_angle - 0.52), rospy.get_param("/pivot/executor/default_tolerance"))
        end_p, end_q = self.reach.gripper_pose()
        self.assertLess(math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, goal_p))), 0.01)
        self.assertLess(quat_angle(end_q, goal_q), 0.05)

    def test_5_at_the_lower_wrist_limit_it_reaches_then_pivots_there(self):
        # Stage 1 turns w1 up: a reach would have to come into this pose from below w1's lower limit,
        # but stage 1 from the pose turns away from it. The arm is already there (the grasp).
        to_start_pose(self.client)
        start_p, _ = self.reach.gripper_pose()
        goal_p, goal_q = pose_at_wrist_limit(self.reach, upper=False)
        # Pivoting at the start pose would take the gripper this far from the pose.
        detour = math.sqrt(sum((a - b) ** 2 for a, b in zip(start_p, goal_p)))
        self.assertGreater(detour, 0.3)
        tool_reset.reset_tool_angle(0.0)
        state, result = self.client.run(0.52, 60.0, max_attempts=1, target_pose=self.reach.pose_stamped(goal_p, goal_q),
                                        reach_mode=0)
        self.assertEqual(state, GoalStatus.ABORTED, describe(state, result))
        self.assertIn("left_w1", result.reach_limit)
        self.assertIn("position limit", result.reach_limit)
        self.assertEqual(result.fallback, "")
        # May fall back: pivoting there needs a fraction of the moves of a pivot at the start pose.
        tool_reset.reset_tool_angle(0.0)
        tool_reset.reset_friction_to_prior()
        farthest = [0.0]

        def on_feedback(fb):
            if fb.pose_distance == fb.pose_distance:  # not NaN
                farthest[0] = max(farthest[0], fb.pose_distance)

        self.client.send(0.52, max_attempts=4, on_feedback=on_feedback,
                         target_pose=self.reach.pose_stamped(goal_p, goal_q), reach_mode=1)
        state, result = self.client.wait(180.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, describe(state, result))
        self.assertFalse(result.combined)
        self.assertIn("left_w1", result.reach_limit)
        self.assertEqual(result.fallback, "reach then pivot")
        self.assertLessEqual(abs(result.final_angle - 0.52), rospy.get_param("/pivot/executor/default_tolerance"))
        # The arm stayed near the pose: only stage 1's excursion (~0.2 m) and back, never the detour.
        rospy.loginfo("reach then pivot: the gripper went at most %.3f m from the pose (the start pose is %.3f m away)",
                      farthest[0], detour)
        self.assertLess(farthest[0], 0.6 * detour, "the gripper went %.3f m from the pose" % farthest[0])
        for r in result.records:
            self.assertTrue(r.observed_angle == r.observed_angle)
        end_p, end_q = self.reach.gripper_pose()
        self.assertLess(math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, goal_p))), 0.01)
        self.assertLess(quat_angle(end_q, goal_q), 0.05)
        to_start_pose(self.client)


class E2EReachTilted(unittest.TestCase):
    def test_gravity_of_the_target_plane(self):
        client = PivotClient(wait=120.0)
        reach = Reach()
        to_start_pose(client)
        tool_reset.reset_tool_angle(0.0)
        tool_reset.reset_friction_to_prior()
        target = rospy.get_param("~target")
        start = reach.gripper_pose()
        # Tip the approach axis (pivot x) down: a turn about the pivot frame's y axis.
        pivot_y = reach.axis_of(rospy.get_param("/pivot/pivot_frame"), 1)
        goal_p, goal_q = reach.turned(reach.moved(start, rospy.get_param("~offset"), 0.0), pivot_y,
                                      rospy.get_param("~tilt"))
        state, result = client.run(target, 240.0, max_attempts=rospy.get_param("~max_attempts", 4),
                                   target_pose=reach.pose_stamped(goal_p, goal_q), reach_mode=0)
        rospy.loginfo("tilted: %s; g_p %s", describe(state, result),
                      [round(r.gravity, 3) for r in (result.records if result else [])])
        self.assertEqual(state, GoalStatus.SUCCEEDED, describe(state, result))
        self.assertTrue(result.combined)
        self.assertGreaterEqual(len(result.records), 1)
        for r in result.records:
            self.assertAlmostEqual(abs(r.gravity), rospy.get_param("~expected_gravity"), delta=0.15)
        end_p, end_q = reach.gripper_pose()
        self.assertLess(math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, goal_p))), 0.01)
        self.assertLess(quat_angle(end_q, goal_q), 0.05)


if __name__ == "__main__":
    rospy.init_node("test_e2e_reach")
    scenario = rospy.get_param("~scenario")
    case = {"combined": E2ECombined, "limits": E2EReachLimits, "tilted": E2EReachTilted}[scenario]
    rostest.rosrun(PKG, "e2e_reach_" + scenario, case, sys.argv)
