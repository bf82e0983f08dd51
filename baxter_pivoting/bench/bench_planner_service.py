#!/usr/bin/python3
"""Service round-trip bench of the planner: starts its own roscore on a free port, the planner
(launch/planner.launch) and the C++ client planner_roundtrip_client, prints the client's Markdown
and stops everything it started. Every wait is bounded."""
import os
import socket
import subprocess
import sys
import time

# The shared helpers sit next to this file (a devel-space relay runs it from elsewhere).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pivot_bench import free_port, stop_group  # noqa: E402


def find_client():
    out = subprocess.run(['catkin_find', '--first-only', 'baxter_pivoting', 'planner_roundtrip_client'],
                         capture_output=True, text=True, timeout=30)
    path = out.stdout.strip()
    if not path or not os.access(path, os.X_OK):
        sys.exit('bench_planner_service: planner_roundtrip_client not built (catkin_make baxter_pivoting_benches)')
    return path


def main():
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_IP='127.0.0.1')
    env['PATH'] = '/usr/bin:/bin:' + env.get('PATH', '')
    client = find_client()
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, start_new_session=True)
    core = launch = None
    try:
        core = subprocess.Popen(['roscore', '-p', str(port)], **quiet)
        deadline = time.time() + 30
        while time.time() < deadline:
            with socket.socket() as s:
                if s.connect_ex(('127.0.0.1', port)) == 0:
                    break
            time.sleep(0.2)
        else:
            sys.exit('bench_planner_service: roscore did not start within 30 s')
        launch = subprocess.Popen(['roslaunch', 'baxter_pivoting', 'planner.launch'], **quiet)
        result = subprocess.run([client, '1000'], env=env, capture_output=True, text=True, timeout=300)
        sys.stderr.write(result.stderr)
        if result.returncode != 0:
            sys.exit('bench_planner_service: client failed (%d)' % result.returncode)
        sys.stdout.write(result.stdout)
    finally:
        stop_group(launch, 15.0)
        stop_group(core, 15.0)


if __name__ == '__main__':
    main()
