#!/usr/bin/python3
"""sim_baxter on either URDF: the pivot sits where config/gripper.yaml's finger geometry puts it
(not where the URDF's fingers end), /robot/joint_states names only joints the URDF has (so
robot_state_publisher has nothing to warn about), and the efforts and endpoint wrench come from the
arm model: gravity torques (none about the vertical s0), the held tool's weight on its gripper.
Private parameter ~expect_fingers: whether the URDF under test has finger joints."""
import threading
import unittest
import xml.etree.ElementTree as ET

import rospy
import rostest
import tf2_ros
from baxter_core_msgs.msg import EndpointState
from sensor_msgs.msg import JointState

from ros_wait import wait_until

PKG = 'baxter_pivoting'


class SimRobotModel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.joints = None
        cls.endpoint = {}
        cls.side = rospy.get_param('/pivot/side', 'left')
        cls.other = 'right' if cls.side == 'left' else 'left'
        cls.expect_fingers = rospy.get_param('~expect_fingers')
        cls.urdf_joints = set(j.get('name') for j in ET.fromstring(rospy.get_param('/robot_description')).iter('joint'))
        cls.subs = [rospy.Subscriber('/robot/joint_states', JointState, cls.on_joints)]
        for side in ('left', 'right'):
            cls.subs.append(rospy.Subscriber('/robot/limb/%s/endpoint_state' % side, EndpointState,
                                             lambda m, side=side: cls.on_endpoint(side, m)))
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        wait_until(lambda: cls.joints is not None and len(cls.endpoint) == 2, 'sim_baxter state', 30.0, cls.lock)

    @classmethod
    def on_joints(cls, msg):
        with cls.lock:
            cls.joints = msg

    @classmethod
    def on_endpoint(cls, side, msg):
        with cls.lock:
            cls.endpoint[side] = msg

    def lookup(self, parent, child):
        t = self.tf_buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(10.0))
        return t.transform.translation

    def test_pivot_comes_from_the_finger_geometry(self):
        g = rospy.get_param('/pivot/gripper')
        expected = g['gripper_base'] + g['finger_base'] + g['finger_length'] - g['contact_depth']
        self.assertAlmostEqual(expected, 0.1427, places=6)  # extended_narrow, 15 mm behind the tips
        p = self.lookup('%s_hand' % self.side, 'pivot')
        self.assertAlmostEqual(p.x, 0.0, places=6)
        self.assertAlmostEqual(p.y, 0.0, places=6)
        self.assertAlmostEqual(p.z, expected, places=6)
        # The URDF's own tip is elsewhere without fingers (0.025 m past the hand) and 15 mm past
        # the pivot with them; the pivot does not follow it.
        tip = self.lookup('%s_hand' % self.side, '%s_gripper' % self.side)
        self.assertAlmostEqual(tip.z, 0.1577 if self.expect_fingers else 0.025, places=6)

    def test_joint_states_name_only_urdf_joints(self):
        with self.lock:
            names = list(self.joints.name)
        self.assertEqual(len(names), len(set(names)))
        unknown = [n for n in names if n not in self.urdf_joints]
        self.assertEqual(unknown, [], 'joints robot_state_publisher does not know')
        fingers = [n for n in names if 'finger' in n]
        if self.expect_fingers:
            self.assertEqual(sorted(fingers), ['l_gripper_l_finger_joint', 'r_gripper_l_finger_joint'])
        else:
            self.assertEqual(fingers, [])
        # Both URDFs have Baxter's head_pan joint: the head's pan is reported with the arms.
        head = [n for n in names if n.startswith('head')]
        self.assertEqual(head, ['head_pan'])
        self.assertEqual(len(names), 14 + len(fingers) + len(head))

    def test_efforts_hold_the_arm_against_gravity(self):
        with self.lock:
            js = self.joints
        effort = dict(zip(js.name, js.effort))
        velocity = dict(zip(js.name, js.velocity))
        self.assertTrue(all(abs(velocity['%s_%s' % (self.side, j)]) < 1e-9 for j in ('s0', 's1', 'e1')),
                        'the arm should be at rest in its start pose')
        for side in ('left', 'right'):
            # s0 turns about the vertical: gravity never loads it; s1 carries the whole arm.
            self.assertLess(abs(effort['%s_s0' % side]), 1e-6)
            self.assertGreater(abs(effort['%s_s1' % side]), 5.0)
            self.assertLess(abs(effort['%s_s1' % side]), 100.0, 'beyond s1\'s 100 N m effort limit')

    def test_endpoint_wrench_is_the_held_tools_weight(self):
        with self.lock:
            held, free = self.endpoint[self.side].wrench, self.endpoint[self.other].wrench
        mass = rospy.get_param('/pivot/sim_baxter/world/tool/mass')  # the world's tool, not the belief
        self.assertAlmostEqual(held.force.z, -mass * 9.81, places=6)
        self.assertAlmostEqual(held.force.x, 0.0, places=9)
        self.assertGreater(abs(held.torque.x) + abs(held.torque.y), 1e-4, 'the weight hangs off the tip')
        self.assertEqual((free.force.x, free.force.y, free.force.z), (0.0, 0.0, 0.0))


if __name__ == '__main__':
    rospy.init_node('test_sim_robot_model')
    rostest.rosrun(PKG, 'sim_robot_model', SimRobotModel)
