#!/usr/bin/python3
"""Bench (make bench): the planner's predicted rates against pivots on the simulated Baxter.

For finger errors of 0.1 mm (the simulator's default) and 0.5 mm (the paper's accuracy), one
launch of pivot_demo.launch with the planner's noise model set to match; N goals (default 50,
BENCH_CONTACT_RUNS) to 0.52 rad from theta0 = 0 with the known friction and one attempt each. Per
action class (the planned (theta_dot_0, d)): the planner's predicted success probability and its
P(d + error >= d0) against the measured rate of one-attempt successes and of lost contact. A lost
tool is read from the simulator's ground truth (/pivot/sim/true_angle beyond 3 rad: no pivot to
0.52 rad turns it that far), which the executor never sees.
"""
import collections
import json
import math
import os
import sys

# The shared helpers sit next to this file (a devel-space relay runs it from elsewhere).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pivot_bench import PivotClient, demo_launch, measure_in_children, use_free_master  # noqa: E402

RUNS = int(os.environ.get("BENCH_CONTACT_RUNS", "50"))
FINGER_SIGMAS = (0.0001, 0.0005)
TRUE_MU, TRUE_XI, D0 = 0.00568, 11.976, 0.0189
TARGET = 0.52
LOST_ANGLE = 3.0  # rad


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--measure":
        print(json.dumps(measure(float(sys.argv[2]))))
        return 0
    measured = measure_in_children(__file__, FINGER_SIGMAS)
    report(measured)
    return 0 if all(m is not None for m in measured) else 1


def measure(sigma):
    port = use_free_master()
    overrides = os.path.join(os.environ.get("TMPDIR", "/tmp"), "bench_planner_contact_%d.yaml" % port)
    with open(overrides, "w") as f:
        f.write("finger_sigma: %r\n" % sigma)
    with demo_launch(port, "bench_planner_contact", ["world_finger_sigma:=%g" % sigma,
                                                        "shared_overrides:=" + overrides]):
        return run(sigma)


def run(sigma):
    import rospy
    from std_msgs.msg import Float64

    from baxter_pivoting.srv import PlanPivot

    client = PivotClient("bench_planner_contact", extra_services=("/pivot/plan",))
    if not client.connected():
        return None
    plan = rospy.ServiceProxy("/pivot/plan", PlanPivot)
    farthest = [0.0]
    rospy.Subscriber("/pivot/sim/true_angle", Float64,
                     lambda m: farthest.__setitem__(0, max(farthest[0], abs(m.data))), queue_size=100)
    classes = collections.OrderedDict()
    for _ in range(RUNS):
        client.start_from_zero(TRUE_MU, TRUE_XI)
        # The executor's first attempt after a reset is its identification probe when that is as
        # short and nearly as likely (executor.yaml max_probability_loss): predict the same way.
        plain = plan(current_angle=0.0, target_angle=TARGET, gravity=float("nan"))
        probe = plan(current_angle=0.0, target_angle=TARGET, gravity=float("nan"),
                     explore_away_from=[rospy.get_param("/pivot/gripper/closed_distance")])
        max_loss = rospy.get_param("/pivot/executor/identification/max_probability_loss")
        max_contact_loss = rospy.get_param("/pivot/max_contact_loss")
        takes_probe = (probe.success and probe.steps_to_goal == plain.steps_to_goal
                       and probe.success_probability >= plain.success_probability - max_loss
                       and probe.contact_loss_probability <= max_contact_loss)
        farthest[0] = 0.0
        _, r = client.pivot(TARGET, 1, 120.0)
        rospy.sleep(0.5)
        predicted = probe if takes_probe else plain
        if r is not None and r.records:  # the action executed says which it was
            predicted = min((plain, probe), key=lambda a: abs(a.finger_distance - r.records[0].finger_distance))
        key = "%.2f rad/s, d %.1f mm" % (predicted.initial_velocity, predicted.finger_distance * 1e3)
        c = classes.setdefault(key, dict(p=predicted.success_probability, d=predicted.finger_distance,
                                         runs=0, reached=0, lost=0, other=0))
        c["runs"] += 1
        if farthest[0] > LOST_ANGLE:
            c["lost"] += 1
        elif r is not None and r.records and r.records[0].reached:
            c["reached"] += 1
        elif r is None or not r.records:
            c["other"] += 1
    return dict(sigma=sigma, classes=classes)


def report(measured):
    print("## Planner: predicted vs measured rates on the simulated Baxter (bench_planner_contact_e2e.py)\n")
    print("pivot_demo.launch, known friction, %d goals to %.2f rad from theta0 = 0, one attempt each, the planner's "
          "finger sd set to the simulator's. A lost tool: the simulator's true angle beyond %.0f rad. Binomial sd "
          "in brackets.\n" % (RUNS, TARGET, LOST_ANGLE))
    print("| finger sd (mm) | planned action | runs | within delta: predicted | measured | lost contact: predicted "
          "| measured | other aborts |\n|---:|---|---:|---:|---:|---:|---:|---:|")
    for m in measured:
        if m is None:
            print("| - | no /pivot/pivot server within 120 s: not measured | | | | | | |")
            continue
        s = m["sigma"]
        for key, c in m["classes"].items():
            n = c["runs"]
            pw, pl = c["reached"] / n, c["lost"] / n
            loss = 0.5 * math.erfc((D0 - c["d"]) / s / math.sqrt(2.0))
            print("| %.1f | %s | %d | %.3f | %.3f (%.3f) | %.4f | %.3f (%.3f) | %d |"
                  % (s * 1e3, key, n, c["p"], pw, math.sqrt(pw * (1 - pw) / n), loss, pl, math.sqrt(pl * (1 - pl) / n),
                     c["other"]))
    print()


if __name__ == "__main__":
    sys.exit(main())
