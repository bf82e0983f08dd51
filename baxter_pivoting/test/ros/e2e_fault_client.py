#!/usr/bin/python3
"""scripts/pivot_client notices a server that dies mid-goal: with the action server SIGKILLed at
stage 1, the client says the server went away and exits 3 long before its 600 s timeout
(test/ros/e2e_fault_client.test). The server is a stand-in (e2e_fault_stub_executor.py) that this
test starts and kills itself."""
import os
import signal
import subprocess
import sys
import time
import unittest

import roslib.packages
import rospy
import rostest

from baxter_pivoting.msg import PivotActionFeedback, PivotFeedback

PKG = "baxter_pivoting"
EXIT_NO_SERVER = 3


def script(name):
    return [p for p in roslib.packages.find_node(PKG, name) if p.endswith(name)][0]


class ClientNoticesADeadServer(unittest.TestCase):
    def test_the_client_exits_3_soon_after_the_server_is_killed_at_stage_1(self):
        here = os.path.dirname(os.path.abspath(__file__))
        server = subprocess.Popen(["/usr/bin/python3", os.path.join(here, "e2e_fault_stub_executor.py")])
        self.addCleanup(lambda: server.poll() is None and server.kill())
        stage1 = []
        rospy.Subscriber("/pivot/pivot/feedback", PivotActionFeedback,
                         lambda m: stage1.append(m) if m.feedback.stage == PivotFeedback.STAGE_ACCELERATING else None)
        client = subprocess.Popen(["/usr/bin/python3", script("pivot_client"), "0.79", "--timeout", "600"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.addCleanup(lambda: client.poll() is None and client.kill())
        deadline = time.time() + 60.0
        while not stage1 and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(stage1, "the goal never reached stage 1")
        server.send_signal(signal.SIGKILL)
        server.wait(timeout=10.0)
        killed = time.time()
        try:
            out, err = client.communicate(timeout=120.0)  # far below the 600 s it waited before
        except subprocess.TimeoutExpired:
            self.fail("pivot_client still waiting 120 s after the server was killed")
        delay = time.time() - killed
        rospy.loginfo("pivot_client exited %d, %.2f s after the server was killed", client.returncode, delay)
        self.assertEqual(client.returncode, EXIT_NO_SERVER, out + err)
        self.assertIn("went away", err)
        self.assertIn("/pivot/pivot", err)


if __name__ == "__main__":
    rospy.init_node("e2e_fault_client")
    rostest.rosrun(PKG, "e2e_fault_client", ClientNoticesADeadServer, sys.argv)
