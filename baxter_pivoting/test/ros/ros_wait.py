"""Bounded waiting for the Python rostests: poll a condition under the lock that guards its state."""
import rospy


def wait_until(condition, what, timeout, lock, period=0.02):
    """Returns once condition() holds; raises AssertionError naming `what` after `timeout` s."""
    deadline = rospy.get_time() + timeout
    while not rospy.is_shutdown() and rospy.get_time() < deadline:
        with lock:
            if condition():
                return
        rospy.sleep(period)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))
