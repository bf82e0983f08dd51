"""Clients that behave like Rethink's baxter_interface 1.2 (written for these tests, not copied):
a blocking gripper command re-sends the identical EndEffectorCommand on every 100 Hz cycle of its
wait, first until the state echoes its sender and sequence, then until its test holds."""
import threading

import rospy
from baxter_core_msgs.msg import EndEffectorCommand, EndEffectorState


class SdkLikeGripper(object):
    def __init__(self, side, name='sdk_test'):
        self.lock = threading.Lock()
        self.state = None
        self.history = []  # (state) in arrival order, while recording
        self.recording = False
        self.sequence = 0
        self.name = name
        ns = '/robot/end_effector/%s_gripper/' % side
        self.pub = rospy.Publisher(ns + 'command', EndEffectorCommand, queue_size=10)
        self.sub = rospy.Subscriber(ns + 'state', EndEffectorState, self._on_state, queue_size=50)

    def _on_state(self, msg):
        with self.lock:
            self.state = msg
            if self.recording:
                self.history.append(msg)

    def latest(self):
        with self.lock:
            return self.state

    def wait_for_state(self, timeout):
        deadline = rospy.get_time() + timeout
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            if self.latest() is not None and self.pub.get_num_connections() > 0:
                return True
            rospy.sleep(0.01)
        return False

    def command(self, cmd, args='', test=lambda s: True, timeout=5.0, block=True, linger=0.0):
        """Gripper.command(): returns (test result, the states seen meanwhile and for `linger` s
        after it returned, the message sent)."""
        self.sequence = (self.sequence + 1) % 0x7FFFFFFF
        msg = EndEffectorCommand(id=self.latest().id, command=cmd, args=args,
                                 sender='/%s_%s' % (self.name, cmd), sequence=self.sequence)
        with self.lock:
            self.history = []
            self.recording = True
        self.pub.publish(msg)
        ok = True
        if block:
            ok = False
            acked = False
            deadline = rospy.get_time() + timeout
            rate = rospy.Rate(100)
            while not rospy.is_shutdown() and rospy.get_time() < deadline:
                s = self.latest()
                if not acked:
                    acked = s.command_sender == msg.sender and s.command_sequence in (msg.sequence, 0)
                if acked and test(s):
                    ok = True
                    break
                self.pub.publish(msg)  # the identical message, as the SDK does
                rate.sleep()
        if linger > 0.0:
            rospy.sleep(linger)
        with self.lock:
            self.recording = False
            seen = list(self.history)
        return ok, seen, msg


def acked(states, msg):
    """The states that echo `msg` (sender and sequence), in order."""
    return [s for s in states if s.command_sender == msg.sender and s.command_sequence == msg.sequence]
