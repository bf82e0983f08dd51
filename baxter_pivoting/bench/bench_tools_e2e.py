#!/usr/bin/python3
"""End-to-end bench (make bench): other tools and frictions than the paper's. The Fig. 9 case (from
the paper's guess mu 0.1, xi 1, tool at 0, target 0.79 rad, up to 8 attempts) where the world and
the nodes both hold another tool (pivot_demo.launch tool_overrides and world_inertia, world_mass,
world_r), or where the world's friction is another one. Per row: success rate, attempts, and the
final estimate's error against the world's friction.

BENCH_TOOLS_RUNS (default 10) sets the runs per row.
"""
import json
import os
import sys
import tempfile

import pivot_bench

RUNS = int(os.environ.get("BENCH_TOOLS_RUNS", "10"))
PAPER_MU, PAPER_XI = 0.00568, 11.976  # config/sim.yaml world/friction
# name, tool (inertia kg m^2, mass kg, r m) or None for the paper's, world friction (mu, xi)
ROWS = [
    ("light tool (I 2e-5, m 0.015, r 0.05)", (0.00002, 0.015, 0.05), (PAPER_MU, PAPER_XI)),
    ("long tool (I 1.2e-4, m 0.05, r 0.12)", (0.00012, 0.05, 0.12), (PAPER_MU, PAPER_XI)),
    ("paper tool, mu x 2, xi x 1.5", None, (2.0 * PAPER_MU, 1.5 * PAPER_XI)),
    ("paper tool, mu x 0.5, xi 8", None, (0.5 * PAPER_MU, 8.0)),
]


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--measure":
        print(json.dumps(measure(int(sys.argv[2]))))
        return 0
    measured = pivot_bench.measure_in_children(__file__, range(len(ROWS)))
    report(measured)
    return 0 if all(m is not None for m in measured) else 1


def measure(row):
    _, tool, (mu, xi) = ROWS[row]
    args = ["mu:=0.1", "xi:=1.0", "world_mu:=%r" % mu, "world_xi:=%r" % xi]
    tool_file = None
    if tool:
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            # Fixed point: YAML 1.1 reads 2e-05 (no dot) as a string.
            f.write("tool:\n  inertia: %.9f\n  mass: %.9f\n  radius: %.9f\n" % tool)
        tool_file = f.name
        args += ["tool_overrides:=" + tool_file, "world_inertia:=%r" % tool[0], "world_mass:=%r" % tool[1],
                 "world_r:=%r" % tool[2]]
    try:
        port = pivot_bench.use_free_master()
        with pivot_bench.demo_launch(port, "bench_tools", args):
            client = pivot_bench.PivotClient("bench_tools")
            if not client.connected():
                return None
            return client.fig9_runs(RUNS)
    finally:
        if tool_file:
            os.unlink(tool_file)


def report(measured):
    print("## Other tools and frictions (bench_tools_e2e.py)\n")
    print("The Fig. 9 case (guess mu 0.1, xi 1; tool at 0; target 0.79 +- 0.1 rad; up to 8 attempts), %d runs per "
          "row, one launch of pivot_demo.launch per row, the release model. Another tool is both the world's and "
          "the nodes' (tool_overrides); another friction only the world's (the nodes start from the guess "
          "anyway). Errors are of the final estimate against the world's friction (the paper's: mu %g, xi %g). "
          "With xi 8 the closed grip holds less than stage 1's ramp passes (docs/model.md, \"Stage 1's ramp\"); the "
          "light tool turns at most 0.012 rad per pivot under the guess, so its first pivots are the closest "
          "landings (docs/executor.md).\n" % (RUNS, PAPER_MU, PAPER_XI))
    print("| tool and friction | %s |" % pivot_bench.FIG9_COLUMNS)
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for (name, _, (mu, xi)), runs in zip(ROWS, measured):
        if runs is None:
            print("| %s | no server | - | - | - | - | - | - |" % name)
            continue
        print("| %s | %s |" % (name, pivot_bench.fig9_cells(runs, mu, xi)))


if __name__ == "__main__":
    sys.exit(main())
