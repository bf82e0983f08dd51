#!/usr/bin/python3
"""End-to-end bench (make bench): a world that is not the model. The Fig. 9 case (from the wrong
guess mu 0.1, xi 1, tool at 0, target 0.79 rad, up to 8 attempts) on simulated worlds that differ
from the nodes' configuration (coupling, joint accelerations, r, static friction, finger offset),
each with the nodes on the paper's model (Eq. 7, instantaneous stop: release_coupling:=eq7
release_stop:=instantaneous) and on the release model (config/tool.yaml release/*). Per cell:
success rate, attempts, and the final estimate's error against the world's friction.

BENCH_MISMATCH_RUNS (default 10) sets the runs per cell; BENCH_MISMATCH_WORLDS "all" (the default)
or a comma-separated subset of the world names below.
"""
import json
import os
import subprocess
import sys

import pivot_bench

RUNS = int(os.environ.get("BENCH_MISMATCH_RUNS", "10"))
WORLD_MU, WORLD_XI = 0.00568, 11.976  # config/sim.yaml world/friction
LOW_XI = 6.0  # a world whose closed grip holds less than stage 1's ramp passes: the tool slips in it
WORLDS = [
    ("default (rigid body, URDF joint accelerations)", []),
    ("coupling eq7", ["world_coupling:=eq7"]),
    ("wrist joints 100/40/100 rad/s^2", ["world_joint_acceleration:=[20.0, 60.0, 30.0, 50.0, 100.0, 40.0, 100.0]"]),
    ("r + 1 cm", ["world_r:=0.094"]),
    ("r - 1 cm", ["world_r:=0.074"]),
    ("static 0.5 xi", ["world_static:=%r" % (0.5 * WORLD_XI)]),
    ("static 1.5 xi", ["world_static:=%r" % (1.5 * WORLD_XI)]),
    ("finger offset + 0.2 mm", ["world_finger_offset:=0.0002"]),
    ("finger offset - 0.2 mm", ["world_finger_offset:=-0.0002"]),
    ("xi 6: the ramp slips the tool", ["world_xi:=%r" % LOW_XI]),
]
# The world's friction where a row changes it (errors are against it).
TRUTH = {"xi 6: the ramp slips the tool": (WORLD_MU, LOW_XI)}
MODELS = [("paper (Eq. 7, instantaneous stop)", ["release_coupling:=eq7", "release_stop:=instantaneous"]),
          ("release model (rigid body, finite stop, stage 1's slip)", [])]


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--measure":
        print(json.dumps(measure(int(sys.argv[2]), int(sys.argv[3]))))
        return 0
    chosen = os.environ.get("BENCH_MISMATCH_WORLDS", "all")
    worlds = [i for i, (name, _) in enumerate(WORLDS) if chosen == "all" or name in chosen.split(",")]
    cells = []
    for w in worlds:
        for m in range(len(MODELS)):
            child = subprocess.run([sys.executable, os.path.abspath(__file__), "--measure", str(w), str(m)],
                                   stdout=subprocess.PIPE, check=False, timeout=3600)
            lines = child.stdout.decode().strip().splitlines()
            cells.append((w, m, json.loads(lines[-1]) if child.returncode == 0 and lines else None))
    report(cells)
    return 0 if all(c is not None for _, _, c in cells) else 1


def measure(world, model):
    port = pivot_bench.use_free_master()
    args = WORLDS[world][1] + MODELS[model][1] + ["mu:=0.1", "xi:=1.0"]
    with pivot_bench.demo_launch(port, "bench_mismatch", args):
        client = pivot_bench.PivotClient("bench_mismatch")
        if not client.connected():
            return None
        return client.fig9_runs(RUNS)


def report(cells):
    print("## A world that is not the model (bench_mismatch_e2e.py)\n")
    print("The Fig. 9 case (guess mu 0.1, xi 1; tool at 0; target 0.79 +- 0.1 rad; up to 8 attempts), %d runs per "
          "cell, one launch of pivot_demo.launch per cell (the simulator's noise continues across its runs). The "
          "world differs from the nodes' configuration as the first column says; its friction is mu %g, xi %g "
          "(xi %g in the row that says so; errors are of the final estimate against these). The nodes run the paper's model or the release model "
          "(docs/model.md). \"identified\": the estimator's own verdict after the run (FrictionEstimate.identified: "
          "the observations alone fix both mu and xi); a run that reaches the goal in one attempt leaves one "
          "direction to the prior, and the estimator says so.\n" % (RUNS, WORLD_MU, WORLD_XI, LOW_XI))
    print("| world | nodes' model | %s |" % pivot_bench.FIG9_COLUMNS)
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for w, m, runs in cells:
        if runs is None:
            print("| %s | %s | no server | - | - | - | - | - | - |" % (WORLDS[w][0], MODELS[m][0]))
            continue
        true_mu, true_xi = TRUTH.get(WORLDS[w][0], (WORLD_MU, WORLD_XI))
        print("| %s | %s | %s |" % (WORLDS[w][0], MODELS[m][0], pivot_bench.fig9_cells(runs, true_mu, true_xi)))


if __name__ == "__main__":
    sys.exit(main())
