"""What the benches that start ROS share: a free master port and stopping what they started
(bench_planner_service.py, and test/ros/test_planner_shared_params.py); for the end-to-end benches
(bench_e2e.py, bench_planner_contact_e2e.py) one child process per finger error, each with its own
launch of pivot_demo.launch, and a client of /pivot/pivot that puts the tool back at 0 with a given
friction estimate before a goal.

Not a script: the benches import it from their own folder (installed next to them).
"""
import contextlib
import json
import os
import signal
import socket
import subprocess
import sys
import time


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def stop_group(proc, grace):
    """Interrupts the process group of `proc` (started with start_new_session=True) unless it has
    ended; kills it when it has not ended within `grace` s, then waits up to grace / 3 s more."""
    if proc and proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=grace / 3.0)


def measure_in_children(script, cases):
    """Runs `script --measure <case>` once per case, e.g. a finger error (rospy joins one master per process)
    and returns what each printed last as JSON, None for a child that failed."""
    measured = []
    for case in cases:
        child = subprocess.run([sys.executable, os.path.abspath(script), "--measure", str(case)],
                               stdout=subprocess.PIPE, check=False, timeout=3600)
        lines = child.stdout.decode().strip().splitlines()
        measured.append(json.loads(lines[-1]) if child.returncode == 0 and lines else None)
    return measured


def use_free_master():
    """Points this process at a new master on a free port and returns the port."""
    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    os.environ["ROS_IP"] = "127.0.0.1"
    return port


@contextlib.contextmanager
def demo_launch(port, log_name, args):
    """pivot_demo.launch with `args` on `port`, its output in $TMPDIR/<log_name>_<port>.log; stopped
    (SIGINT, then SIGKILL after 30 s) when the block ends."""
    log = open(os.path.join(os.environ.get("TMPDIR", "/tmp"), "%s_%d.log" % (log_name, port)), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "baxter_pivoting", "pivot_demo.launch"] + list(args),
                              stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        yield launch
    finally:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)


class PivotClient:
    """The /pivot/pivot action and the services that reset a goal's start, once connected()."""

    def __init__(self, node_name, extra_services=()):
        import actionlib
        import rospy

        from baxter_pivoting.msg import PivotAction

        rospy.init_node(node_name, anonymous=True, disable_signals=True)
        self.action = actionlib.SimpleActionClient("/pivot/pivot", PivotAction)
        self._services = ("/pivot/reset_friction", "/pivot/sim/set_tool_angle") + tuple(extra_services)

    def connected(self):
        """False when no /pivot/pivot server came up within 120 s."""
        import rospy

        from baxter_pivoting.srv import ResetFriction, SetToolAngle

        if not self.action.wait_for_server(rospy.Duration(120.0)):
            return False
        for name in self._services:
            rospy.wait_for_service(name, 30.0)
        self._reset_friction = rospy.ServiceProxy("/pivot/reset_friction", ResetFriction)
        self._set_angle = rospy.ServiceProxy("/pivot/sim/set_tool_angle", SetToolAngle)
        return True

    def start_from_zero(self, mu, xi):
        """The estimate reset to (mu, xi) and the simulated tool put at 0."""
        self.start_from(0.0, mu, xi)

    def start_from(self, angle, mu, xi):
        """The estimate reset to (mu, xi) and the simulated tool put at `angle`."""
        import rospy

        self._reset_friction(mu=mu, xi=xi)
        self._set_angle(angle=angle)
        rospy.sleep(1.0)  # the planner takes the new estimate from the latched /pivot/friction

    def estimate(self):
        """The latest /pivot/friction (latched) FrictionEstimate, None when none came within 5 s."""
        import rospy

        from baxter_pivoting.msg import FrictionEstimate

        try:
            return rospy.wait_for_message("/pivot/friction", FrictionEstimate, timeout=5.0)
        except rospy.ROSException:
            return None

    def pivot(self, target, max_attempts, timeout, tolerance=0.0):
        """Sends the goal (tolerance 0: the executor's default) and waits up to `timeout` s (then
        cancels it); returns (finished, result)."""
        import rospy

        from baxter_pivoting.msg import PivotGoal

        self.action.send_goal(PivotGoal(target_angle=target, tolerance=tolerance, max_attempts=max_attempts))
        finished = self.action.wait_for_result(rospy.Duration(timeout))
        if not finished:
            self.action.cancel_goal()
            self.action.wait_for_result(rospy.Duration(10.0))
        return finished, self.action.get_result()

    def outcome(self, target, max_attempts, timeout=300.0, tolerance=0.0):
        """One goal, as every end-to-end bench tallies it: a dict of target, succeeded (the action
        SUCCEEDED and its result says success), attempts, final_angle, message, seconds (wall time
        from sending to the result), and records (each AttemptRecord as a dict of its fields)."""
        from actionlib_msgs.msg import GoalStatus

        start = time.time()
        finished, r = self.pivot(target, max_attempts, timeout, tolerance)
        succeeded = bool(finished and r and r.success and self.action.get_state() == GoalStatus.SUCCEEDED)
        records = [{f: getattr(x, f) for f in x.__slots__} for x in r.records] if r else []
        return dict(target=target, succeeded=succeeded, attempts=r.attempts if r else 0,
                    final_angle=r.final_angle if r else float("nan"), message=r.message if r else "no result",
                    records=records, seconds=time.time() - start)

    def fig9_runs(self, runs, target=0.79, max_attempts=8, guess=(0.1, 1.0)):
        """`runs` goals of the Fig. 9 case, each from the tool at 0 and the estimate reset to `guess`:
        a list of dicts of succeeded, attempts, the final estimate's mu and xi, and identified (the
        estimator's own verdict after the goal)."""
        out = []
        for _ in range(runs):
            self.start_from_zero(*guess)
            o = self.outcome(target, max_attempts)
            last = o["records"][-1] if o["records"] else dict(mu=float("nan"), xi=float("nan"))
            estimate = self.estimate()
            out.append(dict(succeeded=o["succeeded"], attempts=o["attempts"], mu=last["mu"], xi=last["xi"],
                            identified=bool(estimate and estimate.identified)))
        return out


FIG9_COLUMNS = ("reached | median attempts | mu error median (max) | xi error median (max) | mu and xi within 20 % | "
                "identified | identified and within 20 %")


def fig9_cells(runs, true_mu, true_xi):
    """The FIG9_COLUMNS cells ("a | b | ...") of fig9_runs' runs against the world's friction."""
    import statistics

    reached = [r for r in runs if r["succeeded"]]
    mu_err = [100.0 * (r["mu"] / true_mu - 1.0) for r in runs]
    xi_err = [100.0 * (r["xi"] / true_xi - 1.0) for r in runs]
    good = [abs(a) <= 20.0 and abs(b) <= 20.0 for a, b in zip(mu_err, xi_err)]
    identified = [r["identified"] for r in runs]
    worst = lambda e: max(e, key=abs)
    return "%d / %d | %s | %+.0f %% (%+.0f %%) | %+.0f %% (%+.0f %%) | %d / %d | %d | %d / %d" % (
        len(reached), len(runs), "%g" % statistics.median(r["attempts"] for r in reached) if reached else "-",
        statistics.median(mu_err), worst(mu_err), statistics.median(xi_err), worst(xi_err), sum(good), len(runs),
        sum(identified), sum(1 for g, i in zip(good, identified) if g and i), sum(identified))
