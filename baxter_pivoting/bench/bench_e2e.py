#!/usr/bin/python3
"""End-to-end bench on the simulated Baxter (make bench): Algorithm 1 through /pivot/pivot.

1. The paper's Fig. 9 case, N runs: from the wrong guess xi = 1, mu = 0.1 (reset through
   /pivot/reset_friction before each run; the simulated tool has the paper's friction), tool at 0,
   target 0.79 rad: attempts to reach the goal, final error, final estimate.
2. Known friction, tool at 0: how often one attempt reaches 0.52 rad and 0.79 rad.

Both at the simulator's default finger repeatability (sd 0.1 mm) and at the paper's quoted gripper
accuracy taken as a per-command error (sd 0.5 mm), a stress case. One launch of
launch/pivot_demo.launch on a free port per finger error; the simulator's noise streams continue
from its seed across runs, so every run sees different actuation errors. Runs are bounded;
BENCH_E2E_RUNS (default 20) and BENCH_E2E_ONE_STEP (default 20) set the counts,
BENCH_E2E_FINGER_SIGMAS (m, default "0.0001 0.0005") the finger errors.
"""
import json
import os
import statistics
import subprocess
import sys

# The shared helpers sit next to this file (a devel-space relay runs it from elsewhere).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pivot_bench import PivotClient, demo_launch, measure_in_children, use_free_master  # noqa: E402

RUNS = int(os.environ.get("BENCH_E2E_RUNS", "20"))
ONE_STEP = int(os.environ.get("BENCH_E2E_ONE_STEP", "20"))
TRUE_MU, TRUE_XI = 0.00568, 11.976
# m: the simulator's default, then the stress case (BENCH_E2E_FINGER_SIGMAS="0.0001" for one)
DEFAULT_FINGER_SIGMA = 0.0001  # m, config/sim.yaml's world/gripper/finger_sigma
FINGER_SIGMAS = tuple(float(x) for x in os.environ.get("BENCH_E2E_FINGER_SIGMAS", "0.0001 0.0005").split())


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--measure":
        out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "out")
        os.makedirs(out, exist_ok=True)
        print(json.dumps(measure(float(sys.argv[2]), out)))
        return 0
    measured = measure_in_children(__file__, FINGER_SIGMAS)
    report(measured)
    return 0 if all(m is not None for m in measured) else 1


def measure(finger_sigma, out):
    """One launch at this finger error: the Fig. 9 runs and the one-step goals (None: no server)."""
    port = use_free_master()
    default = finger_sigma == DEFAULT_FINGER_SIGMA
    csv = os.path.join(out, "e2e_attempts.csv" if default else "e2e_attempts_stress.csv")
    if os.path.exists(csv):
        os.remove(csv)
    # The nodes' finger error (/pivot/finger_sigma) matches the simulated gripper, as a user would configure it.
    shared_noise = os.path.join(out, "shared_finger_sigma.yaml")
    with open(shared_noise, "w") as f:
        f.write("finger_sigma: %r\n" % finger_sigma)
    args = ["csv_path:=" + csv, "world_finger_sigma:=%g" % finger_sigma, "shared_overrides:=" + shared_noise]
    with demo_launch(port, "bench_e2e", args):
        result = run()
        # Figures like the paper's Figs. 6-9 from every attempt of the bench (bench/out/*.png).
        plot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "plot_attempts")
        if default and os.path.exists(csv):
            subprocess.run(["/usr/bin/python3", plot, csv, "--out", out], stdout=subprocess.DEVNULL, check=False)
        return None if result is None else dict(result, finger_sigma=finger_sigma)


def run():
    import rospy

    client = PivotClient("bench_e2e")
    if not client.connected():
        return None
    tolerance = rospy.get_param("/pivot/executor/default_tolerance")

    def goal(target, max_attempts, mu, xi):
        client.start_from_zero(mu, xi)
        return client.outcome(target, max_attempts)

    fig9 = [goal(0.79, 8, 0.1, 1.0) for _ in range(RUNS)]
    one_step = {"%.2f" % t: [goal(t, 1, TRUE_MU, TRUE_XI) for _ in range(ONE_STEP)] for t in (0.52, 0.79)}
    return dict(tolerance=tolerance, fig9=fig9, one_step=one_step,
                max_velocity=rospy.get_param("/pivot/grid/velocities/max"),
                coupling=rospy.get_param("/pivot/sim_baxter/world/coupling"),
                release=rospy.get_param("/pivot/release"))


def within(value, truth, fraction=0.2):
    return abs(value - truth) <= fraction * truth


def report(measured):
    ok = [m for m in measured if m is not None]
    print("## End-to-end pivoting on the simulated Baxter (bench_e2e.py)\n")
    if not ok:
        print("No /pivot/pivot server within 120 s: not measured.")
        return
    tolerance = ok[0]["tolerance"]
    print("Every node of the package on the simulated Baxter (pivot_demo.launch: arm velocity error sd 2 %%, tag "
          "measured from rendered camera images), the world's coupling %s, the nodes' release model %s, "
          "goal tolerance %.3f rad, planner velocities up to %g rad/s within the velocity envelope, "
          "finger-distance error per command sd 0.1 mm (the simulator's default) and 0.5 mm (stress), the planner's noise model set to match. Fig. 9 "
          "case: %d runs from the paper's wrong guess (xi = 1, mu = 0.1) to 0.79 rad, at most 8 attempts (the "
          "paper needed 8); the executor varies the finger distance while the estimate is unidentified."
          % (ok[0]["coupling"], ", ".join("%s %s" % kv for kv in sorted(ok[0]["release"].items())), tolerance,
             ok[0]["max_velocity"], RUNS))
    print("\n| Fig. 9 case | %s |\n|---|%s" % (" | ".join("finger sd %.1f mm" % (m["finger_sigma"] * 1000) for m in ok),
                                            "---|" * len(ok)))
    rows = {}
    for m in ok:
        fig9 = m["fig9"]
        reached = [o for o in fig9 if o["succeeded"]]
        attempts = [o["attempts"] for o in reached]
        errors = [abs(o["final_angle"] - 0.79) for o in reached]
        finals = [o["records"][-1] for o in reached if o["records"]]
        col = rows.setdefault
        col("runs reaching the goal", []).append("%d / %d" % (len(reached), RUNS))
        col("attempts to goal: mean / median / max", []).append(
            "%.2f / %g / %d" % (statistics.mean(attempts), statistics.median(attempts), max(attempts)) if attempts else "-")
        col("runs within 4 attempts", []).append("%d / %d" % (sum(1 for a in attempts if a <= 4), RUNS))
        col("final error: mean / max (rad)", []).append(
            "%.4f / %.4f" % (statistics.mean(errors), max(errors)) if errors else "-")
        col("final estimate mu: median (true %.5g)" % TRUE_MU, []).append(
            "%.5g" % statistics.median(r["mu"] for r in finals) if finals else "-")
        col("final estimate xi: median (true %.5g)" % TRUE_XI, []).append(
            "%.5g" % statistics.median(r["xi"] for r in finals) if finals else "-")
        col("final mu and xi both within 20 % of the truth", []).append(
            "%d / %d" % (sum(1 for r in finals if within(r["mu"], TRUE_MU) and within(r["xi"], TRUE_XI)), RUNS))
        col("final mu within 20 % / xi within 20 %", []).append(
            "%d / %d" % (sum(1 for r in finals if within(r["mu"], TRUE_MU)), sum(1 for r in finals if within(r["xi"], TRUE_XI))))
        col("wall time per run: mean (s)", []).append("%.1f" % statistics.mean(o["seconds"] for o in fig9))
    for name, values in rows.items():
        print("| %s | %s |" % (name, " | ".join(values)))
    print("\n| known friction, from 0 | finger sd | one-step successes | mean distance to target (rad) | aborted |"
          "\n|---|---|---|---|---|")
    for m in ok:
        sigma = m["finger_sigma"]
        for key, outcomes in m["one_step"].items():
            target = float(key)
            done = [o for o in outcomes if o["records"]]
            hits = sum(1 for o in done if o["records"][0]["reached"])
            dist = [abs(o["records"][0]["observed_angle"] - target) for o in done
                    if o["records"][0]["observed_angle"] == o["records"][0]["observed_angle"]]  # NaN: lost
            aborted = [o["message"] for o in outcomes if not o["records"]]
            lost = sum(1 for m in aborted if "not seen" in m)
            print("| %.2f rad | %.1f mm | %d / %d | %s | %d (%d: tag lost from view) |"
                  % (target, sigma * 1000, hits, len(outcomes), "%.4f" % statistics.mean(dist) if dist else "-",
                     len(aborted), lost))
    print("\nAt sd 0.5 mm a planned squeeze of 0.2 mm (d = 18.7 mm) can lose contact: the tool then turns freely "
          "out of the camera's view and the goal aborts; and the closed-form model says no action of the 15 rad/s "
          "grid lands within 0.1 rad of 0.52 rad more than ~70 % of the time at that error (README, Finger error).")


if __name__ == "__main__":
    sys.exit(main())
