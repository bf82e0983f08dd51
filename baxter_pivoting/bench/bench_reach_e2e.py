#!/usr/bin/python3
"""End-to-end bench (make bench): pivoting while reaching against pivoting, then reaching. For
random pairs of gripper poses around the start pose (BENCH_REACH_POSES pairs, default 20; seeded),
the arm holding the tool at 0 at the first (where it grasped it) and taking it to the second with
the tool at 0.52 rad, at known friction:
  combined    one goal with the second pose (stage 1 is the reach's final segment; allowed to fall
              back where it cannot combine: reach then pivot or pivot then reach, the result says);
  sequential  a plain goal (the arm goes to the start pose and pivots there), then a goal with the
              second pose whose target angle is where the tool already is (the executor only moves
              the arm there).
Wall time from sending the (first) goal to the (last) result, success (tool within the tolerance
and the gripper within 1 cm / 0.05 rad of the pose, through tf) and the final pose errors.
The sequential run three times: with the executor's own return to the start pose (reset/*, gentler
than the reach); on a second launch with reset/* at the reach's limits (reset_at_reach_limits.yaml),
the baseline that moves the arm as fast as the combined run does; and on a third with its moves in
velocity mode too (reset_at_reach_limits_velocity_mode.yaml), as the combined goal's approach is.
"""
import json
import math
import os
import random
import statistics
import sys
import time

import pivot_bench

POSES = int(os.environ.get("BENCH_REACH_POSES", "20"))
TARGET = 0.52
MU, XI = 0.00568, 11.976  # the simulated tool's (config/sim.yaml world/friction): known friction
POSITION_TOLERANCE, ORIENTATION_TOLERANCE = 0.01, 0.05


def quat_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def random_offsets(n, seed=7):
    """Offsets of 0.1 .. 0.3 m in a random direction (not below the start pose by more than 0.1 m:
    the table) and turns of -0.5 .. 0.5 rad about the vertical."""
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        d = [rng.gauss(0.0, 1.0) for _ in range(3)]
        norm = math.sqrt(sum(x * x for x in d))
        r = rng.uniform(0.1, 0.3)
        offset = [r * x / norm for x in d]
        if offset[2] < -0.1:
            continue
        out.append((offset, rng.uniform(-0.5, 0.5)))
    return out


HERE = os.path.dirname(os.path.abspath(__file__))
OVERRIDES = {"equal_limits": os.path.join(HERE, "reset_at_reach_limits.yaml"),
             "equal_limits_velocity_mode": os.path.join(HERE, "reset_at_reach_limits_velocity_mode.yaml")}
CASES = ("default", "equal_limits", "equal_limits_velocity_mode")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--measure":
        # One launch per child (rospy joins one master per process): its rows as JSON, last line.
        args = ["mu:=%r" % MU, "xi:=%r" % XI]
        if sys.argv[2] in OVERRIDES:
            args.append("executor_overrides:=%s" % OVERRIDES[sys.argv[2]])
        rows = run(args, combined_too=sys.argv[2] != "equal_limits")
        if rows is None:
            return 1
        print(json.dumps(rows))
        return 0
    rows, equal, velocity = pivot_bench.measure_in_children(__file__, CASES)
    if rows is None or equal is None or velocity is None:
        print("## Pivoting while reaching (bench_reach_e2e.py)\n\na launch failed (no /pivot/pivot server)")
        return 1
    report(rows, equal, velocity)
    return 0


def run(launch_args, combined_too):
    """The poses on one launch of pivot_demo.launch: [(offset, yaw, combined or None, sequential)],
    None without a /pivot/pivot server."""
    port = pivot_bench.use_free_master()
    with pivot_bench.demo_launch(port, "bench_reach", launch_args):
        import rospy
        import tf2_ros
        from geometry_msgs.msg import PoseStamped

        from baxter_pivoting.msg import PivotGoal

        client = pivot_bench.PivotClient("bench_reach")
        if not client.connected():
            print("bench_reach_e2e: no /pivot/pivot server", file=sys.stderr)
            return None
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        base = rospy.get_param("/pivot/base_frame")
        gripper = rospy.get_param("/pivot/side") + "_gripper"
        tolerance = rospy.get_param("/pivot/executor/default_tolerance")

        def gripper_pose():
            rospy.sleep(0.3)
            t = tf_buffer.lookup_transform(base, gripper, rospy.Time(0), rospy.Duration(5.0)).transform
            return ((t.translation.x, t.translation.y, t.translation.z),
                    (t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w))

        def goal(target, pose=None):
            g = PivotGoal(target_angle=target, max_attempts=4)
            if pose is not None:
                g.target_pose = PoseStamped()
                g.target_pose.header.frame_id = base
                g.reach_mode = PivotGoal.REACH_MAY_FALL_BACK  # as a user would: combine where it can
                p = g.target_pose.pose
                p.position.x, p.position.y, p.position.z = pose[0]
                p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = pose[1]
            client.action.send_goal(g)
            if not client.action.wait_for_result(rospy.Duration(180.0)):
                client.action.cancel_goal()
                client.action.wait_for_result(rospy.Duration(10.0))
                return None
            return client.action.get_result()

        def at_start():
            client.start_from_zero(MU, XI)
            goal(0.0)  # a plain goal: back to the start pose, the tool (at 0) already there
            client.start_from_zero(MU, XI)

        def outcome(result, pose, seconds):
            end_p, end_q = gripper_pose()
            dist = math.sqrt(sum((a - b) ** 2 for a, b in zip(end_p, pose[0])))
            dot = abs(sum(a * b for a, b in zip(end_q, pose[1])))
            ang = 2.0 * math.acos(min(1.0, dot))
            ok = bool(result and result.success and abs(result.final_angle - TARGET) <= tolerance + 1e-9 and
                      dist < POSITION_TOLERANCE and ang < ORIENTATION_TOLERANCE)
            return dict(seconds=seconds, ok=ok, position=dist, orientation=ang,
                        combined=bool(result and result.combined), attempts=result.attempts if result else 0,
                        fallback=result.fallback if result else "")

        def at(pose):
            """The arm at `pose` with the tool at 0 (a goal for the angle the tool already has)."""
            at_start()
            goal(0.0, pose)
            client.start_from_zero(MU, XI)

        at_start()
        start_p, start_q = gripper_pose()

        def around_start(offset, yaw):
            q_yaw = (0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))
            return tuple(a + b for a, b in zip(start_p, offset)), quat_multiply(q_yaw, start_q)

        rows = []
        offsets = random_offsets(2 * POSES)
        for i in range(POSES):
            grasp = around_start(*offsets[2 * i])
            pose = around_start(*offsets[2 * i + 1])
            offset, yaw = offsets[2 * i + 1]
            combined = None
            if combined_too:
                at(grasp)
                t0 = time.time()
                r = goal(TARGET, pose)
                combined = outcome(r, pose, time.time() - t0)
            at(grasp)
            t0 = time.time()
            first = goal(TARGET)
            second = goal(first.final_angle, pose) if first and first.success else None
            sequential = outcome(second if second else first, pose, time.time() - t0)
            sequential["ok"] = sequential["ok"] and second is not None and second.success
            rows.append((offset, yaw, combined, sequential))
        return rows


def per_pose_ratio(combined_rows, sequential_rows):
    """Sequential / combined wall time per pose where both succeeded: "median M, min N (K poses)"."""
    ratios = [b[3]["seconds"] / a[2]["seconds"] for a, b in zip(combined_rows, sequential_rows)
              if a[2]["ok"] and b[3]["ok"]]
    nan = float("nan")
    return "median %.2f, min %.2f (%d poses)" % (statistics.median(ratios) if ratios else nan,
                                                 min(ratios) if ratios else nan, len(ratios))


def report(rows, equal, velocity):
    print("## Pivoting while reaching (bench_reach_e2e.py)\n")
    print("%d random pairs of gripper poses, each 0.1 .. 0.3 m from the start pose and turned -0.5 .. 0.5 rad about "
          "the vertical: the arm holds the tool at 0 at the first (where it grasped it) and takes it to the second "
          "with the tool at %.2f rad, known friction, up to 4 attempts. Combined: one goal with the second pose (may "
          "fall back). Sequential: a plain goal (to the start pose, pivot there), then a goal with the second pose "
          "whose angle is already reached (the executor moves the arm there; it measures the angle once more first). "
          "Wall time from the first goal sent to the last result; success = tool within the tolerance and gripper "
          "within %.0f cm / %.2f rad of the pose (tf); pose errors over the successful runs.\n"
          % (len(rows), TARGET, 100 * POSITION_TOLERANCE, ORIENTATION_TOLERANCE))
    print("| | combined | sequential |")
    print("|---|---:|---:|")
    c = [r[2] for r in rows]
    s = [r[3] for r in rows]
    c_ok = [x for x in c if x["ok"]] or c
    s_ok = [x for x in s if x["ok"]] or s
    med = lambda xs, k: statistics.median(x[k] for x in xs) if xs else float("nan")
    print("| succeeded | %d / %d | %d / %d |" % (sum(x["ok"] for x in c), len(c), sum(x["ok"] for x in s), len(s)))
    print("| stage 1 was the reach's final segment | %d / %d | - |" % (sum(x["combined"] for x in c), len(c)))
    print("| else: reach then pivot / pivot then reach | %d / %d | - |" % (
        sum(x["fallback"] == "reach then pivot" for x in c), sum(x["fallback"] == "pivot then reach" for x in c)))
    print("| wall time median (max), s | %.2f (%.2f) | %.2f (%.2f) |" % (
        med(c, "seconds"), max(x["seconds"] for x in c), med(s, "seconds"), max(x["seconds"] for x in s)))
    print("| final pose error median (max), mm | %.2f (%.2f) | %.2f (%.2f) |" % (
        1e3 * med(c_ok, "position"), 1e3 * max(x["position"] for x in c_ok), 1e3 * med(s_ok, "position"),
        1e3 * max(x["position"] for x in s_ok)))
    print("| final orientation error median (max), rad | %.4f (%.4f) | %.4f (%.4f) |" % (
        med(c_ok, "orientation"), max(x["orientation"] for x in c_ok), med(s_ok, "orientation"),
        max(x["orientation"] for x in s_ok)))
    print("\nSequential / combined wall time, per pose where both succeeded: %s." % per_pose_ratio(rows, rows))
    baselines = (("The sequential baseline with the return to the start pose at the reach's limits (reset/* = reach/*: "
                  "0.85 rad/s, wrist 2.0 rad/s, 3.5 rad/s^2; a second launch, the same poses)", equal, rows),
                 ("The same with every joint move in velocity mode as the combined goal's approach "
                  "(moves_in_velocity_mode; a third launch, whose combined goals run with it too)", velocity, velocity))
    for what, runs, against in baselines:
        e = [r[3] for r in runs]
        e_ok = [x for x in e if x["ok"]] or e
        print("\n%s: succeeded %d / %d, wall time median (max) %.2f (%.2f) s, final pose error median %.2f mm." % (
            what, sum(x["ok"] for x in e), len(e), med(e, "seconds"), max(x["seconds"] for x in e),
            1e3 * med(e_ok, "position")))
        if against is runs:
            c = [r[2] for r in runs]
            print("Its combined goals: succeeded %d / %d, wall time median (max) %.2f (%.2f) s." % (
                sum(x["ok"] for x in c), len(c), med(c, "seconds"), max(x["seconds"] for x in c)))
        print("Its wall time / combined%s, per pose where both succeeded: %s." % (
            " (the same launch's)" if against is runs else "", per_pose_ratio(against, runs)))


if __name__ == "__main__":
    sys.exit(main())
