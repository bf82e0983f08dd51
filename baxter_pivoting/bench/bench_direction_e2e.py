#!/usr/bin/python3
"""Bench (make bench): does the nodes' release model predict the world as well downwards as upwards?

pivot_demo.launch at its defaults (the world's own physics; the nodes' release model), the friction
known (the estimate reset to the world's before each goal). For each case, N goals (default 12,
BENCH_DIRECTION_RUNS) of one attempt from a fixed start angle, upward and downward. Per attempt:
the travel the world gave (observed - start) over the travel the plan predicted. The simulated arm
delivers theta_dot_0 with a random scale error (the velocity error), which moves the travel too, so
the ratio is regressed on the delivered velocity over the case's median one (which stands for the
commanded velocity: the error is symmetric) and reported at zero velocity error. A model that
predicts the world has that intercept at 1 in both directions; the finger repeatability spreads
single attempts by a few per cent. BENCH_DIRECTION_ARGS adds pivot_demo.launch arguments (for
example "world_velocity_error:=0 world_finger_sigma:=0" for a noise-free world, or
"world_coupling:=eq7 release_coupling:=eq7").
"""
import math
import os
import statistics
import sys

# The shared helpers sit next to this file (a devel-space relay runs it from elsewhere).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pivot_bench import PivotClient, demo_launch, use_free_master  # noqa: E402

RUNS = int(os.environ.get("BENCH_DIRECTION_RUNS", "12"))
EXTRA_ARGS = os.environ.get("BENCH_DIRECTION_ARGS", "").split()
TRUE_MU, TRUE_XI = 0.00568, 11.976
# (start angle, target): upward and downward at similar travels; the tolerance is wide so that a
# two-step goal's first step is what is measured (one attempt).
CASES = ((0.0, 0.52), (0.4, 0.95), (0.79, 0.05), (1.0, 0.4))


def main():
    port = use_free_master()
    with demo_launch(port, "bench_direction", ["world_mu:=%r" % TRUE_MU, "world_xi:=%r" % TRUE_XI] + EXTRA_ARGS):
        measured = run()
    if measured is None:
        print("## Release model by direction (bench_direction_e2e.py)\n\nNo /pivot/pivot server within 120 s.\n")
        return 1
    report(measured)
    return 0


def run():
    client = PivotClient("bench_direction")
    if not client.connected():
        return None
    out = []
    for start, target in CASES:
        attempts = []
        for _ in range(RUNS):
            client.start_from(start, TRUE_MU, TRUE_XI)
            o = client.outcome(target, 1, tolerance=0.1)
            attempts += [r for r in o["records"] if r["attempt"] == 1]
        out.append(dict(start=start, target=target, attempts=attempts))
    return out


def fit(x, y):
    """Least squares y = a + b x: (a, b, residual sd)."""
    mx, my = statistics.mean(x), statistics.mean(y)
    sxx = sum((v - mx) ** 2 for v in x)
    b = sum((u - mx) * (v - my) for u, v in zip(x, y)) / sxx if sxx > 0 else 0.0
    a = my - b * mx
    sd = (sum((v - a - b * u) ** 2 for u, v in zip(x, y)) / max(1, len(y) - 2)) ** 0.5
    return a, b, sd


def report(measured):
    print("## Release model by direction (bench_direction_e2e.py)\n")
    print(__doc__.split("\n\n", 1)[1].strip().replace("\n", " ") + "\n")
    if EXTRA_ARGS:
        print("Launch arguments added: `%s`.\n" % " ".join(EXTRA_ARGS))
    print("| start -> target | direction | attempts | median theta_dot_0 delivered (rad/s) | predicted travel "
          "median (rad) | travel ratio median (min, max) | at zero velocity error (s.e.) | slope per unit "
          "velocity error |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for case in measured:
        recs = [r for r in case["attempts"] if abs(r["predicted_angle"] - r["start_angle"]) > 0.05]
        # An attempt without an observation (the tag not seen after the pivot) has no travel: counted
        # beside the attempts, left out of the ratios (one NaN made the whole regression NaN).
        unseen = sum(1 for r in recs if not math.isfinite(r["observed_angle"]))
        recs = [r for r in recs if math.isfinite(r["observed_angle"])]
        count = "%d" % len(recs) + (" (+%d unobserved)" % unseen if unseen else "")
        if len(recs) < 3:
            print("| %.2f -> %.2f | - | %s | - | - | - | - | - |" % (case["start"], case["target"], count))
            continue
        v_mid = statistics.median(r["initial_velocity"] for r in recs)
        x = [r["initial_velocity"] / v_mid - 1.0 for r in recs]
        y = [(r["observed_angle"] - r["start_angle"]) / (r["predicted_angle"] - r["start_angle"]) for r in recs]
        # Without a velocity error (world_velocity_error:=0) there is nothing to regress on.
        if max(x) - min(x) > 0.005:
            a, b, sd = fit(x, y)
            at_zero, slope = "%.3f (%.3f)" % (a, sd / len(y) ** 0.5), "%.2f" % b
        else:
            at_zero = "%.3f (%.3f)" % (statistics.mean(y), statistics.stdev(y) / len(y) ** 0.5)
            slope = "-"
        print("| %.2f -> %.2f | %s | %s | %+.2f | %+.3f | %.3f (%.3f, %.3f) | %s | %s |" % (
            case["start"], case["target"], "upward" if v_mid > 0 else "downward", count, v_mid,
            statistics.median(r["predicted_angle"] - r["start_angle"] for r in recs), statistics.median(y), min(y),
            max(y), at_zero, slope))
    print()


if __name__ == "__main__":
    sys.exit(main())
