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

    def run_with(self, ns, change):
        """Starts sim_baxter in namespace `ns` with sim.yaml changed by `change`; returns (status, output)."""
        sim = yaml.safe_load(yaml.safe_dump(self.sim))
        change(sim)
        rospy.set_param('/' + ns, self.shared)
        rospy.set_param('/%s/sim_baxter' % ns, sim)
        proc = subprocess.run([self.binary, '__ns:=/' + ns, '__name:=sim_baxter'], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=30, check=False)
        return proc.returncode, proc.stdout.decode(errors='replace')

    def test_physics_rate_below_500_hz(self):
        status, out = self.run_with('bad_rate', lambda s: s.update(physics_rate=100.0))
        self.assertEqual(status, 1, out)
        self.assertIn('physics_rate', out)

    def test_acceleration_list_of_wrong_length(self):
        status, out = self.run_with('bad_accel', lambda s: s['arm'].update(max_acceleration=[1.0] * 6))
        self.assertEqual(status, 1, out)
        self.assertIn('max_acceleration', out)

    def test_unknown_inertial_coupling(self):
        status, out = self.run_with('bad_coupling', lambda s: s.update(inertial_coupling='magic'))
        self.assertEqual(status, 1, out)
        self.assertIn('inertial_coupling', out)

    def test_unknown_tag_family(self):
        status, out = self.run_with('bad_tag', lambda s: s['tag'].update(family='tag99h99'))
        self.assertEqual(status, 1, out)
        self.assertIn('parameter tag', out)


if __name__ == '__main__':
    rospy.init_node('test_sim_baxter_bad_parameter')
    rostest.rosrun(PKG, 'sim_baxter_bad_parameter', SimBaxterBadParameter)
