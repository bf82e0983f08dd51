#!/usr/bin/python3
"""Service round-trip bench of the planner: starts its own roscore on a free port, the planner
(launch/planner.launch) and the C++ client planner_roundtrip_client, prints the client's Markdown
and stops everything it started. Every wait is bounded."""
import os
import signal
import socket
import subprocess
import sys
import time


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def find_client():
    out = subprocess.run(['catkin_find', '--first-only', 'baxter_pivoting', 'planner_roundtrip_client'],
                         capture_output=True, text=True, timeout=30)
    path = out.stdout.strip()
    if not path or not os.access(path, os.X_OK):
        sys.exit('bench_planner_service: planner_roundtrip_client not built (catkin_make baxter_pivoting_benches)')
    return path


def stop(proc):
    if proc and proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=5)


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
        stop(launch)
        stop(core)


if __name__ == '__main__':
    main()
