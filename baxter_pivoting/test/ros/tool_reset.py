"""The simulator's test hook that puts the tool back at a start angle between goals (tests only;
the executor never uses it)."""
import rospy

from baxter_pivoting.srv import ResetFriction, SetToolAngle


def reset_tool_angle(angle, service="/pivot/sim/set_tool_angle", timeout=10.0):
    rospy.wait_for_service(service, timeout=timeout)
    answer = rospy.ServiceProxy(service, SetToolAngle)(angle=angle)
    if not answer.success:
        raise RuntimeError("%s refused %.3f: %s" % (service, angle, answer.message))


def reset_friction_to_prior(service="/pivot/reset_friction", timeout=10.0):
    """Forget the observations: the estimator (and, through /pivot/friction, the planner) goes back
    to the configured prior, /pivot/initial_friction."""
    rospy.wait_for_service(service, timeout=timeout)
    answer = rospy.ServiceProxy(service, ResetFriction)(mu=0.0, xi=0.0)
    if not answer.success:
        raise RuntimeError("%s: %s" % (service, answer.message))
    rospy.sleep(0.5)  # the planner takes the estimate from the latched /pivot/friction
