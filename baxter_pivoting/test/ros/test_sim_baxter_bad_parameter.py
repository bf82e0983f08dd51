#!/usr/bin/python3
"""sim_baxter with a bad parameter exits at start-up with status 1 and a message naming it."""
import os
import subprocess
import unittest

import roslib.packages
import rospkg
import rospy
import rostest
import yaml

PKG = 'baxter_pivoting'


class SimBaxterBadParameter(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.binary = roslib.packages.find_node(PKG, 'sim_baxter')[0]
        config = os.path.join(rospkg.RosPack().get_path(PKG), 'config')
        with open(os.path.join(config, 'sim.yaml')) as f:
            cls.sim = yaml.safe_load(f)
        cls.shared = {}
        for name in ('tool.yaml', 'robot.yaml'):
            with open(os.path.join(config, name)) as f:
                cls.shared.update(yaml.safe_load(f))

    def run_with(self, ns, change, change_shared=lambda shared: None):
        """Starts sim_baxter in namespace `ns` with sim.yaml changed by `change` (and the shared
        tool.yaml + robot.yaml by `change_shared`); returns (status, output)."""
        sim = yaml.safe_load(yaml.safe_dump(self.sim))
        change(sim)
        shared = yaml.safe_load(yaml.safe_dump(self.shared))
        change_shared(shared)
        rospy.set_param('/' + ns, shared)
        rospy.set_param('/%s/sim_baxter' % ns, sim)
        proc = subprocess.run([self.binary, '__ns:=/' + ns, '__name:=sim_baxter'], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=30, check=False)
        return proc.returncode, proc.stdout.decode(errors='replace')

    def test_physics_rate_below_500_hz(self):
        status, out = self.run_with('bad_rate', lambda s: s.update(physics_rate=100.0))
        self.assertEqual(status, 1, out)
        self.assertIn('physics_rate', out)

    def test_acceleration_list_of_wrong_length(self):
        status, out = self.run_with('bad_accel', lambda s: s['world']['arm'].update(max_acceleration=[1.0] * 6))
        self.assertEqual(status, 1, out)
        self.assertIn('world/arm/max_acceleration', out)

    def test_unknown_coupling(self):
        status, out = self.run_with('bad_coupling', lambda s: s['world'].update(coupling='magic'))
        self.assertEqual(status, 1, out)
        self.assertIn('world/coupling', out)

    def test_unknown_physics(self):
        status, out = self.run_with('bad_physics', lambda s: s['world'].update(physics='bullet'))
        self.assertEqual(status, 1, out)
        self.assertIn('world/physics', out)

    def test_bad_mujoco_pad_shape(self):
        status, out = self.run_with('bad_pad', lambda s: s['world']['mujoco']['pad'].update(shape='cone'))
        self.assertEqual(status, 1, out)
        self.assertIn('world/mujoco/pad/shape', out)

    def test_mujoco_world_too_short_a_tool(self):
        # Read and checked when MuJoCo builds the world: the tool must reach past the pads.
        def change(s):
            s['world']['physics'] = 'mujoco'
            s['world']['mujoco']['tool']['length'] = 0.1
        status, out = self.run_with('bad_mujoco_tool', change)
        self.assertEqual(status, 1, out)
        self.assertIn('world/mujoco/tool/length', out)

    def test_negative_world_radius(self):
        status, out = self.run_with('bad_radius', lambda s: s['world']['tool'].update(radius=-0.084))
        self.assertEqual(status, 1, out)
        self.assertIn('world/tool/radius', out)

    def test_misspelt_key(self):
        status, out = self.run_with('misspelt', lambda s: s['world']['gripper'].update(finger_ofset=0.0001))
        self.assertEqual(status, 1, out)
        self.assertIn('/misspelt/sim_baxter/world/gripper/finger_ofset', out)

    def test_replaced_key(self):
        # The old place of the true friction: refused, not silently ignored.
        status, out = self.run_with('old_key', lambda s: s.update(true_friction={'mu': 0.1, 'xi': 5.0}))
        self.assertEqual(status, 1, out)
        self.assertIn('/old_key/sim_baxter/true_friction', out)

    def test_no_tool_physics_from_the_shared_parameters(self):
        # sim_baxter builds its world without /pivot/tool or /pivot/gripper/closed_distance: with them
        # gone it gets as far as a bad tag (which it checks after the world and the pivot frame).
        def drop_tool_physics(shared):
            del shared['tool']
            del shared['gripper']['closed_distance']
        status, out = self.run_with('no_tool', lambda s: s['tag'].update(family='tag99h99'), drop_tool_physics)
        self.assertEqual(status, 1, out)
        self.assertIn('parameter tag', out)
        self.assertNotIn('/no_tool/tool', out)

    def test_unknown_tag_family(self):
        status, out = self.run_with('bad_tag', lambda s: s['tag'].update(family='tag99h99'))
        self.assertEqual(status, 1, out)
        self.assertIn('parameter tag', out)


if __name__ == '__main__':
    rospy.init_node('test_sim_baxter_bad_parameter')
    rostest.rosrun(PKG, 'sim_baxter_bad_parameter', SimBaxterBadParameter)
