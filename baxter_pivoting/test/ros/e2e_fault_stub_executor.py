#!/usr/bin/python3
"""A stand-in for the executor's /pivot/pivot action server, for the client's fault test: it
accepts a goal, reports stage 1 (accelerating) and then never finishes, like an executor that
dies mid-pivot once the test SIGKILLs this process."""
import rospy
from actionlib import SimpleActionServer

from baxter_pivoting.msg import PivotAction, PivotFeedback


def execute(goal):
    feedback = PivotFeedback(attempt=1, stage=PivotFeedback.STAGE_ACCELERATING, stage_name="stage 1 accelerating")
    while not rospy.is_shutdown():
        if server.is_preempt_requested():
            server.set_preempted()
            return
        server.publish_feedback(feedback)
        rospy.sleep(0.1)


if __name__ == "__main__":
    rospy.init_node("executor")
    server = SimpleActionServer("/pivot/pivot", PivotAction, execute_cb=execute, auto_start=False)
    server.start()
    rospy.spin()
