"""Shared pieces of the end-to-end rostests: an action client with bounded waits that records the
feedback, and watchers of the arm and gripper on Baxter's own topics (never the simulator's ground
truth)."""
import threading
import time

import actionlib
import rospy
from actionlib.action_client import CommState
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import JointState

from baxter_core_msgs.msg import EndEffectorState
from baxter_pivoting.msg import PivotAction, PivotFeedback, PivotGoal

TERMINAL = {GoalStatus.SUCCEEDED: "succeeded", GoalStatus.ABORTED: "aborted", GoalStatus.PREEMPTED: "preempted",
            GoalStatus.REJECTED: "rejected", GoalStatus.RECALLED: "recalled"}


def wait_done(client, timeout):
    """SimpleActionClient.wait_for_result without its race (ros/actionlib#206): a transition that
    arrives before send_goal has stored the goal handle, as an immediate rejection can, is dropped
    by the simple client and its wait never ends; the goal handle's own state still says DONE."""
    deadline = time.time() + timeout
    while not rospy.is_shutdown():
        if client.wait_for_result(rospy.Duration(0.05)):
            return True
        if client.gh is not None and client.gh.get_comm_state() == CommState.DONE:
            return True
        if time.time() > deadline:
            return False
    return False


class PivotClient:
    def __init__(self, server="/pivot/pivot", wait=90.0):
        self.client = actionlib.SimpleActionClient(server, PivotAction)
        if not self.client.wait_for_server(rospy.Duration(wait)):
            raise RuntimeError("no action server %s after %.0f s" % (server, wait))
        self.feedback = []
        self.lock = threading.Lock()

    def send(self, target, tolerance=0.0, max_attempts=0, side="", on_feedback=None, **fields):
        """`fields`: further PivotGoal fields (target_pose, reach_mode)."""
        with self.lock:
            self.feedback = []

        def cb(fb):
            with self.lock:
                self.feedback.append(fb)
            if on_feedback is not None:
                on_feedback(fb)

        self.client.send_goal(PivotGoal(target_angle=target, tolerance=tolerance, max_attempts=max_attempts,
                                        side=side, **fields), feedback_cb=cb)

    def wait(self, timeout):
        """(state, result); state None when no result came within `timeout` (the goal is cancelled)."""
        if not wait_done(self.client, timeout):
            self.client.cancel_goal()
            wait_done(self.client, 10.0)
            return None, None
        return self.client.get_state(), self.client.get_result()

    def run(self, target, timeout, **kwargs):
        self.send(target, **kwargs)
        return self.wait(timeout)

    def status_text(self):
        return self.client.get_goal_status_text()

    def stages_seen(self):
        with self.lock:
            return [fb.stage for fb in self.feedback]


class ArmWatcher:
    """Latest joint velocities of one arm and the gripper's state, from /robot/... topics."""

    def __init__(self, side="left"):
        self.side = side
        self.lock = threading.Lock()
        self.speed = None
        self.joint_stamp = None
        self.gripper = None
        rospy.Subscriber("/robot/joint_states", JointState, self._joints, queue_size=10)
        rospy.Subscriber("/robot/end_effector/%s_gripper/state" % side, EndEffectorState, self._gripper,
                         queue_size=10)

    def _joints(self, msg):
        speeds = [abs(v) for n, v in zip(msg.name, msg.velocity)
                  if n.startswith(self.side + "_") and len(msg.velocity) == len(msg.name)]
        if len(speeds) == 7:
            with self.lock:
                self.speed = max(speeds)
                self.joint_stamp = rospy.get_time()

    def _gripper(self, msg):
        with self.lock:
            self.gripper = msg

    def arm_speed(self):
        with self.lock:
            return self.speed

    def gripper_state(self):
        with self.lock:
            return self.gripper

    def wait_until_still(self, threshold=1e-3, timeout=2.0):
        """True when the arm's fastest joint is below `threshold` rad/s within `timeout` s."""
        end = rospy.get_time() + timeout
        while rospy.get_time() < end and not rospy.is_shutdown():
            s = self.arm_speed()
            if s is not None and s < threshold:
                return True
            rospy.sleep(0.01)
        return False


def describe(state, result):
    name = TERMINAL.get(state, "no result" if state is None else str(state))
    return "%s: %s" % (name, result.message if result is not None else "")


STAGE = PivotFeedback
