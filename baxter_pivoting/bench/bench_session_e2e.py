#!/usr/bin/python3
"""End-to-end bench of the paper's whole envelope on the simulated Baxter (make bench), every node
of pivot_demo.launch at its default settings:

1. Fig. 9, both halves, N runs: from the wrong guess (xi = 1, mu = 0.1; the world has the paper's
   friction) to 0.79 rad; then back near 0 (0.05 +- 0.05 rad) by pivoting down; then 0.79 again,
   where the paper needed one attempt. Only the first goal of each run resets the tool and the
   estimate.
2. A session of random targets in [0, 1.2] rad with no reset at all (neither the tool nor the
   estimate), after the Fig. 9 runs: each goal starts where the last one left the tool.
3. Gravity in the plane (the paper's Fig. 8, g_p = -1.7 m/s^2 on the tilted start pose of
   config/fig8_tilted_pose.yaml): one-step goals to 0.35 rad at known friction.

Counts: BENCH_SESSION_FIG9 (default 20), BENCH_SESSION_GOALS (default 50), BENCH_SESSION_GRAVITY
(default 20). The one-step rows at 0.52 and 0.79 rad are bench_e2e.py's.
"""
import json
import os
import random
import statistics
import sys

# The shared helpers sit next to this file (a devel-space relay runs it from elsewhere).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pivot_bench import PivotClient, demo_launch, measure_in_children, use_free_master  # noqa: E402

FIG9 = int(os.environ.get("BENCH_SESSION_FIG9", "20"))
GOALS = int(os.environ.get("BENCH_SESSION_GOALS", "50"))
GRAVITY = int(os.environ.get("BENCH_SESSION_GRAVITY", "20"))
TRUE_MU, TRUE_XI = 0.00568, 11.976
SESSION_SEED = 16
CASES = ("flat", "tilted")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--measure":
        print(json.dumps(measure(sys.argv[2])))
        return 0
    measured = dict(zip(CASES, measure_in_children(__file__, CASES)))
    report(measured)
    return 0 if all(m is not None for m in measured.values()) else 1


def measure(case):
    """One launch per case (None: no server)."""
    port = use_free_master()
    args = ["world_mu:=%r" % TRUE_MU, "world_xi:=%r" % TRUE_XI]
    if case == "tilted":
        args.append("shared_overrides:=" + os.path.join(package_path(), "config", "fig8_tilted_pose.yaml"))
    with demo_launch(port, "bench_session_" + case, args):
        return run(case)


def package_path():
    import rospkg

    return rospkg.RosPack().get_path("baxter_pivoting")


def run(case):
    import rospy

    client = PivotClient("bench_session")
    if not client.connected():
        return None

    def goal(target, max_attempts, tolerance=0.0):
        return client.outcome(target, max_attempts, tolerance=tolerance)

    if case == "tilted":
        runs = []
        for _ in range(GRAVITY):
            client.start_from_zero(TRUE_MU, TRUE_XI)
            runs.append(goal(0.35, 1))
        return dict(gravity=runs)

    fig9 = []
    for _ in range(FIG9):
        client.start_from_zero(0.1, 1.0)
        first = goal(0.79, 8)
        estimate = client.estimate()
        first["identified"] = bool(estimate and estimate.identified)
        back = goal(0.05, 6, 0.05) if first["succeeded"] else None
        again = goal(0.79, 1) if back and back["succeeded"] else None
        fig9.append(dict(first=first, back=back, again=again))
    # The session: no set_tool_angle, no reset_friction from here on.
    rng = random.Random(SESSION_SEED)
    session = [goal(round(rng.uniform(0.0, 1.2), 3), 0) for _ in range(GOALS)]
    return dict(fig9=fig9, session=session, tolerance=rospy.get_param("/pivot/executor/default_tolerance"))


def within(value, truth, fraction=0.2):
    return abs(value - truth) <= fraction * truth


def summary(values, fmt="%.2f"):
    """mean / median / max"""
    return "%s / %g / %g" % (fmt % statistics.mean(values), statistics.median(values), max(values)) if values else "-"


def report(measured):
    print("## The paper's whole envelope on the simulated Baxter (bench_session_e2e.py)\n")
    flat = measured.get("flat")
    if flat is None:
        print("No /pivot/pivot server within 120 s: Fig. 9 and the session not measured.\n")
    else:
        tol = flat["tolerance"]
        runs = flat["fig9"]
        firsts = [r["first"] for r in runs]
        reached = [f for f in firsts if f["succeeded"]]
        backs = [r["back"] for r in runs if r["back"]]
        agains = [r["again"] for r in runs if r["again"]]
        finals = [f["records"][-1] for f in reached if f["records"]]
        print("pivot_demo.launch at its defaults (the world: rigid-body coupling, URDF-budget joint accelerations, "
              "the paper's friction mu %.5g, xi %.5g), goal tolerance %.2f rad. Fig. 9: %d runs, each from the "
              "wrong guess (xi = 1, mu = 0.1) with the tool put at 0; 0.79 rad (at most 8 attempts), then 0.05 "
              "+- 0.05 rad by downward pivots (at most 6), then 0.79 rad with max_attempts 1 (the paper: 8 "
              "attempts, then 1).\n" % (TRUE_MU, TRUE_XI, tol, len(runs)))
        print("| Fig. 9 | runs | reached | attempts: mean / median / max | final error mean (rad) |\n|---|---:|---:|---:|---:|")
        for name, outcomes, n in (("first half: 0 -> 0.79 from the wrong guess", firsts, len(runs)),
                                  ("back near 0 (0.05 +- 0.05), downward", backs, len(backs)),
                                  ("second half: 0.79 again, max_attempts 1", agains, len(agains))):
            ok = [o for o in outcomes if o["succeeded"]]
            errors = [abs(o["final_angle"] - o["target"]) for o in ok]
            print("| %s | %d | %d | %s | %s |" % (name, n, len(ok), summary([o["attempts"] for o in ok]),
                                                 "%.4f" % statistics.mean(errors) if errors else "-"))
        good = [within(f["records"][-1]["mu"], TRUE_MU) and within(f["records"][-1]["xi"], TRUE_XI)
                for f in reached if f["records"]]
        identified = [f["identified"] for f in reached if f["records"]]
        print("\nEstimate after the first half: mu median %s, xi median %s; both within 20 %% in %d / %d runs; "
              "identified (the estimator's verdict) in %d, of which within 20 %%: %d. The repeat in one attempt: "
              "%d / %d runs.\n"
              % ("%.5g" % statistics.median(f["mu"] for f in finals) if finals else "-",
                 "%.5g" % statistics.median(f["xi"] for f in finals) if finals else "-", sum(good), len(runs),
                 sum(identified), sum(1 for g, i in zip(good, identified) if g and i),
                 sum(1 for a in agains if a["succeeded"] and a["attempts"] == 1), len(runs)))
        # After the downward pivots the estimate has seen both directions: a release model that
        # predicts one direction worse than the other pulls it here (docs/model.md, Findings).
        after_back = [b["records"][-1] for b in backs if b["succeeded"] and b["records"]]
        if after_back:
            xis = [r["xi"] for r in after_back]
            print("Estimate after the pivots back near 0: mu median %.5g (%.5g-%.5g), xi median %.4g (%.4g-%.4g); "
                  "both within 20 %% in %d / %d runs.\n"
                  % (statistics.median(r["mu"] for r in after_back), min(r["mu"] for r in after_back),
                     max(r["mu"] for r in after_back), statistics.median(xis), min(xis), max(xis),
                     sum(1 for r in after_back if within(r["mu"], TRUE_MU) and within(r["xi"], TRUE_XI)),
                     len(after_back)))
        session = flat["session"]
        ok = [g for g in session if g["succeeded"]]
        downward = [g for g in session if g["records"] and g["records"][0]["initial_velocity"] < 0]
        print("Session: %d random targets in [0, 1.2] rad (seed %d) one after the other, after the Fig. 9 runs, "
              "with no reset of the tool or the estimate; the executor's default max_attempts.\n"
              % (len(session), SESSION_SEED))
        print("| session | value |\n|---|---:|")
        print("| goals reached | %d / %d |" % (len(ok), len(session)))
        print("| goals that began with a downward pivot | %d |" % len(downward))
        print("| attempts per reached goal: mean / median / max | %s |" % summary([g["attempts"] for g in ok]))
        print("| reached in one attempt (or none: already within tolerance) | %d |"
              % sum(1 for g in ok if g["attempts"] <= 1))
        print("| wall time per goal: mean / median / max (s) | %s |" % summary([round(g["seconds"], 1) for g in session], "%.1f"))
        failures = [g["message"] for g in session if not g["succeeded"]]
        if failures:
            print("\nFailed goals: " + "; ".join(sorted(set(m[:120] for m in failures))))
        print()
    tilted = measured.get("tilted")
    if tilted is None:
        print("Gravity: not measured (no /pivot/pivot server within 120 s).")
        return
    runs = tilted["gravity"]
    done = [r for r in runs if r["records"]]
    hits = sum(1 for r in done if r["records"][0]["reached"])
    dist = [abs(r["records"][0]["observed_angle"] - 0.35) for r in done
            if r["records"][0]["observed_angle"] == r["records"][0]["observed_angle"]]  # NaN: lost
    print("| gravity in the plane (Fig. 8), known friction, from 0 | runs | one-step successes | mean distance to target (rad) | aborted |"
          "\n|---|---:|---:|---:|---:|")
    print("| 0.35 rad, g_p -1.7 m/s^2 (tilted start pose) | %d | %d / %d | %s | %d |"
          % (len(runs), hits, len(runs), "%.4f" % statistics.mean(dist) if dist else "-", len(runs) - len(done)))


if __name__ == "__main__":
    sys.exit(main())
