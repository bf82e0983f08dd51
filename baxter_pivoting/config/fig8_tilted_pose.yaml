# The paper's Fig. 8 start pose (rostest e2e_gravity, bench_session_e2e): the approach axis tipped 0.1742 rad below horizontal
# (asin(1.7 / 9.81)), so in-plane gravity is 1.70 m/s^2 along pivot x: g_p = -1.7 (paper Fig. 8).
# The pivot axis stays parallel to the wrist pitch. Loaded into /pivot (pivot_demo.launch
# shared_overrides:=), over config/robot.yaml's start_pose.
start_pose:
  left: [1.2883, 0.7042, -1.2392, 1.7815, 0.8975, 0.9041, 0.0]
