#!/usr/bin/python3
"""End-to-end bench on the simulated Baxter (make bench): Algorithm 1 through /pivot/pivot.

1. The paper's Fig. 9 case, N runs: from the wrong guess xi = 1, mu = 0.1 (reset through
   /pivot/reset_friction before each run; the simulated tool has the paper's friction), tool at 0,
   target 0.79 rad: attempts to reach the goal, final error, final estimate.
2. Known friction, tool at 0: how often one attempt reaches 0.52 rad and 0.79 rad.

One launch of launch/pivot_demo.launch on a free port for everything; the simulator's noise streams
continue from its seed across runs, so every run sees different actuation errors. Runs are bounded;
BENCH_E2E_RUNS (default 20) and BENCH_E2E_ONE_STEP (default 10) set the counts.
"""
import os
import signal
import socket
import statistics
import subprocess
import sys
import time

RUNS = int(os.environ.get("BENCH_E2E_RUNS", "20"))
ONE_STEP = int(os.environ.get("BENCH_E2E_ONE_STEP", "10"))
TRUE_MU, TRUE_XI = 0.00568, 11.976


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def main():
    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    os.environ["ROS_IP"] = "127.0.0.1"
    log = open(os.path.join(os.environ.get("TMPDIR", "/tmp"), "bench_e2e_%d.log" % port), "w")
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "out")
    os.makedirs(out, exist_ok=True)
    csv = os.path.join(out, "e2e_attempts.csv")
    if os.path.exists(csv):
        os.remove(csv)
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "baxter_pivoting", "pivot_demo.launch", "csv_path:=" + csv],
                              stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        status = run()
        # Figures like the paper's Figs. 6-9 from every attempt of the bench (bench/out/*.png).
        plot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "plot_attempts")
        if os.path.exists(csv):
            subprocess.run(["/usr/bin/python3", plot, csv, "--out", out], stdout=subprocess.DEVNULL, check=False)
        return status
    finally:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)


def run():
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus

    from baxter_pivoting.msg import PivotAction, PivotGoal
    from baxter_pivoting.srv import ResetFriction, SetToolAngle

    rospy.init_node("bench_e2e", anonymous=True, disable_signals=True)
    client = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
    if not client.wait_for_server(rospy.Duration(120.0)):
        print("## End-to-end pivoting on the simulated Baxter\n\nNo /pivot/pivot server within 120 s: not measured.")
        return 1
    rospy.wait_for_service("/pivot/reset_friction", 30.0)
    rospy.wait_for_service("/pivot/sim/set_tool_angle", 30.0)
    reset_friction = rospy.ServiceProxy("/pivot/reset_friction", ResetFriction)
    set_angle = rospy.ServiceProxy("/pivot/sim/set_tool_angle", SetToolAngle)
    tolerance = rospy.get_param("/pivot/executor/default_tolerance")

    def goal(target, max_attempts, mu, xi):
        reset_friction(mu=mu, xi=xi)
        set_angle(angle=0.0)
        rospy.sleep(1.0)  # the planner takes the new estimate from the latched /pivot/friction
        start = time.time()
        client.send_goal(PivotGoal(target_angle=target, max_attempts=max_attempts))
        if not client.wait_for_result(rospy.Duration(300.0)):
            client.cancel_goal()
            client.wait_for_result(rospy.Duration(10.0))
            return None, time.time() - start
        return (client.get_state(), client.get_result()), time.time() - start

    fig9 = []
    for _ in range(RUNS):
        outcome, seconds = goal(0.79, 8, 0.1, 1.0)
        fig9.append((outcome, seconds))
    one_step = {}
    for target in (0.52, 0.79):
        one_step[target] = [goal(target, 1, TRUE_MU, TRUE_XI)[0] for _ in range(ONE_STEP)]

    print("## End-to-end pivoting on the simulated Baxter (bench_e2e.py)\n")
    print("Every node of the package on the simulated Baxter (pivot_demo.launch: finger error sd 0.5 mm, "
          "arm velocity error sd 2 %%, tag measured from rendered camera images), goal tolerance %.3f rad, "
          "planner velocities up to 15 rad/s. Fig. 9 case: %d runs from the paper's wrong guess "
          "(xi = 1, mu = 0.1) to 0.79 rad, at most 8 attempts (the paper needed 8)." % (tolerance, RUNS))
    reached = [(o, s) for o, s in fig9 if o and o[0] == GoalStatus.SUCCEEDED and o[1].success]
    attempts = [o[1].attempts for o, _ in reached]
    errors = [abs(o[1].final_angle - 0.79) for o, _ in reached]
    mus = [o[1].records[-1].mu for o, _ in reached if o[1].records]
    xis = [o[1].records[-1].xi for o, _ in reached if o[1].records]
    print("\n| Fig. 9 case | value |\n|---|---|")
    print("| runs reaching the goal | %d / %d |" % (len(reached), RUNS))
    if attempts:
        print("| attempts to goal: mean / median / max | %.2f / %g / %d |"
              % (statistics.mean(attempts), statistics.median(attempts), max(attempts)))
        print("| runs within 4 attempts | %d / %d |" % (sum(1 for a in attempts if a <= 4), RUNS))
        print("| final error: mean / max (rad) | %.4f / %.4f |" % (statistics.mean(errors), max(errors)))
        print("| final estimate mu: median (true %.5g) | %.5g |" % (TRUE_MU, statistics.median(mus)))
        print("| final estimate xi: median (true %.5g) | %.5g |" % (TRUE_XI, statistics.median(xis)))
        print("| wall time per run: mean (s) | %.1f |" % statistics.mean(s for _, s in fig9))
    print("\n| known friction, from 0 | one-step successes | mean distance to target (rad) | aborted |\n|---|---|---|---|")
    for target, outcomes in one_step.items():
        ok = [o for o in outcomes if o and o[1].records]
        hits = sum(1 for o in ok if o[1].records[0].reached)
        dist = [abs(o[1].records[0].observed_angle - target) for o in ok]
        aborted = [o[1].message for o in outcomes if o and not o[1].records]
        lost = sum(1 for m in aborted if "not seen" in m)
        print("| %.2f rad | %d / %d | %s | %d (%d: tag lost from view) |"
              % (target, hits, len(outcomes), "%.4f" % statistics.mean(dist) if dist else "-", len(aborted), lost))
    print("\nWith a finger-distance error of sd 0.5 mm, a planned squeeze of 0.2 mm (d = 18.7 mm, the only "
          "distance that reaches 0.52 rad) loses contact in about a third of the goals: the tool then turns "
          "freely out of the camera's view and the goal aborts. The rostest runs at sd 0.1 mm.")
    print("\n0.79 rad is beyond one pivot's reach with velocities up to 15 rad/s (at most ~0.54 rad from 0 "
          "with the paper's friction), so its one-step rate measures the planner's first step, not a miss.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
