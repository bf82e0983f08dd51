#!/usr/bin/python3
"""rostest: every <node pkg=... type=...> and <test> of every launch and test file in this package
names an executable that exists in the workspace, so a launch file never refers to a program Debian
does not ship (tf2_ros's static_transform_publisher, for one) or a test node renamed by the build.
`if`-guarded nodes are checked too: a node that a launch arg switches on must start as well as one
that always does. A package that is not installed at all (rviz, desktop only) is an optional
dependency and is skipped; an installed package without the named program is a failure."""
import glob
import os
import unittest
import xml.etree.ElementTree as ET

import rospkg
import rospy
import rostest
from catkin.find_in_workspaces import find_in_workspaces


def package_installed(pkg):
    try:
        rospkg.RosPack().get_path(pkg)
        return True
    except rospkg.ResourceNotFound:
        return False


def executable_exists(pkg, exe):
    for path in find_in_workspaces(search_dirs=['libexec'], project=pkg, path=exe, first_matching_workspace_only=False):
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return True
    try:
        pkg_dir = rospkg.RosPack().get_path(pkg)
    except rospkg.ResourceNotFound:
        return False
    for root, _, files in os.walk(pkg_dir):
        if exe in files and os.access(os.path.join(root, exe), os.X_OK):
            return True
    return False


class LaunchExecutablesTest(unittest.TestCase):
    def test_every_node_type_exists(self):
        pkg_dir = rospkg.RosPack().get_path('baxter_pivoting')
        files = sorted(glob.glob(os.path.join(pkg_dir, 'launch', '*.launch')) +
                       glob.glob(os.path.join(pkg_dir, 'test', 'ros', '*.test')))
        self.assertGreater(len(files), 10)
        checked, missing = 0, []
        for path in files:
            for element in ET.parse(path).getroot().iter():
                if element.tag not in ('node', 'test'):
                    continue
                pkg, exe = element.get('pkg'), element.get('type')
                if not pkg or not exe or '$(' in pkg + exe:
                    continue
                if not package_installed(pkg):
                    continue
                checked += 1
                if not executable_exists(pkg, exe):
                    missing.append('%s: %s/%s' % (os.path.basename(path), pkg, exe))
        self.assertGreater(checked, 20)
        self.assertEqual(missing, [], 'launch/test files name executables that do not exist: %s' % missing)


if __name__ == '__main__':
    rospy.init_node('test_launch_executables')
    rostest.rosrun('baxter_pivoting', 'test_launch_executables', LaunchExecutablesTest)
