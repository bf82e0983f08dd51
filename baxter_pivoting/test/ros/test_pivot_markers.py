#!/usr/bin/python3
"""pivot_markers: from scripted /pivot/tool_angle, /pivot/sim/true_angle, /pivot/planned and
/pivot/friction, the markers on /pivot/markers show the tool along the measured and the true angle,
the goal region's sector exactly target +- tolerance, the landing ray at the predicted angle and the
estimate with its standard deviation; an undetected tag and a silent simulator remove their tools."""
import math
import threading
import unittest

import rospy
import rostest
from baxter_pivoting.msg import FrictionEstimate, PlanAnswered, ToolAngle
from std_msgs.msg import Float64
from visualization_msgs.msg import Marker, MarkerArray

from ros_wait import wait_until

PKG = 'baxter_pivoting'


def bar_angle(marker):
    """The direction from the pivot to the far end's midpoint of a tool outline."""
    p1, p2 = marker.points[1], marker.points[2]
    return math.atan2(0.5 * (p1.y + p2.y), 0.5 * (p1.x + p2.x))


class PivotMarkersTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.latest = {}
        cls.sub = rospy.Subscriber('/pivot/markers', MarkerArray, cls.on_markers, queue_size=5)
        cls.tool = rospy.Publisher('/pivot/tool_angle', ToolAngle, queue_size=1, latch=True)
        cls.true = rospy.Publisher('/pivot/sim/true_angle', Float64, queue_size=1)
        cls.planned = rospy.Publisher('/pivot/planned', PlanAnswered, queue_size=1, latch=True)
        cls.friction = rospy.Publisher('/pivot/friction', FrictionEstimate, queue_size=1, latch=True)
        wait_until(lambda: bool(cls.latest) or cls.sub.get_num_connections() > 0, 'the markers node', 30.0, cls.lock)

    @classmethod
    def on_markers(cls, msg):
        with cls.lock:
            for m in msg.markers:
                cls.latest[m.ns] = m

    def marker(self, ns, test, what, timeout=5.0):
        wait_until(lambda: ns in self.latest and test(self.latest[ns]), what, timeout, self.lock)
        with self.lock:
            return self.latest[ns]

    def test_tool_at_the_measured_angle_and_gone_when_undetected(self):
        self.tool.publish(ToolAngle(angle=0.5, detected=True, stationary=True, tag_id=0))
        m = self.marker('tool', lambda m: m.action == Marker.ADD and abs(bar_angle(m) - 0.5) < 1e-6,
                        'the tool marker at 0.5 rad')
        self.assertEqual(m.header.frame_id, 'pivot')
        self.assertEqual(len(m.points), 5, 'a closed outline')
        length = rospy.get_param('/pivot/tool/radius') * 2.0
        far = 0.5 * (m.points[1].x + m.points[2].x), 0.5 * (m.points[1].y + m.points[2].y)
        self.assertAlmostEqual(math.hypot(*far), length, places=6)
        self.tool.publish(ToolAngle(angle=float('nan'), detected=False, tag_id=-1))
        self.marker('tool', lambda m: m.action == Marker.DELETE, 'the tool marker removed')

    def test_true_tool_follows_the_simulator_and_times_out(self):
        deadline = rospy.get_time() + 0.5
        while rospy.get_time() < deadline:
            self.true.publish(Float64(data=-0.3))
            rospy.sleep(0.05)
        self.marker('true_tool', lambda m: m.action == Marker.ADD and abs(bar_angle(m) + 0.3) < 1e-6,
                    'the true tool at -0.3 rad')
        timeout = rospy.get_param('/pivot/pivot_markers/true_angle_timeout')
        self.marker('true_tool', lambda m: m.action == Marker.DELETE, 'the true tool removed', timeout=timeout + 3.0)

    def test_goal_sector_and_landing(self):
        self.planned.publish(PlanAnswered(current_angle=0.0, target_angle=0.79, tolerance=0.05, success=True,
                                          initial_velocity=10.0, finger_distance=0.0183, predicted_angle=0.8,
                                          predicted_stop_time=0.2, steps_to_goal=1, success_probability=0.9))
        goal = self.marker('goal', lambda m: len(m.points) > 0, 'the goal sector')
        self.assertEqual(goal.type, Marker.TRIANGLE_LIST)
        self.assertEqual(len(goal.points) % 3, 0)
        angles = [math.atan2(p.y, p.x) for p in goal.points if math.hypot(p.x, p.y) > 1e-9]
        self.assertAlmostEqual(min(angles), 0.74, places=6)
        self.assertAlmostEqual(max(angles), 0.84, places=6)
        landing = self.marker('landing', lambda m: len(m.points) == 2, 'the landing ray')
        self.assertAlmostEqual(math.atan2(landing.points[1].y, landing.points[1].x), 0.8, places=6)
        # A failed plan keeps its goal region but has no landing.
        self.planned.publish(PlanAnswered(target_angle=1.5, tolerance=0.1, success=False, predicted_angle=0.0))
        self.marker('landing', lambda m: m.action == Marker.DELETE, 'no landing for a failed plan')
        goal = self.marker('goal', lambda m: abs(max(math.atan2(p.y, p.x) for p in m.points) - 1.6) < 1e-6,
                           'the new goal sector')

    def test_friction_text(self):
        self.friction.publish(FrictionEstimate(mu=0.00568, xi=11.976, covariance=[1.6e-7, 0.0, 0.0, 0.36],
                                               identified=True, observations_used=5, converged=True))
        m = self.marker('friction', lambda m: 'xi' in m.text, 'the friction text')
        self.assertEqual(m.text, 'mu 0.00568 +- 0.0004 N m s/rad, xi 12 +- 0.6 N (identified, 5 observations)')


if __name__ == '__main__':
    rospy.init_node('test_pivot_markers')
    rostest.rosrun(PKG, 'pivot_markers', PivotMarkersTest)
