"""The simulator's test hook that puts the tool back at a start angle between goals (tests only;
the executor never uses it)."""
import rospy

from baxter_pivoting.srv import SetToolAngle


def reset_tool_angle(angle, service="/pivot/sim/set_tool_angle", timeout=10.0):
    rospy.wait_for_service(service, timeout=timeout)
    answer = rospy.ServiceProxy(service, SetToolAngle)(angle=angle)
    if not answer.success:
        raise RuntimeError("%s refused %.3f: %s" % (service, angle, answer.message))
