# Start pose for the gravity rostest: as config/executor.yaml's, with the approach axis tipped
# 0.1742 rad below horizontal (asin(1.7 / 9.81)): in-plane gravity 1.70 m/s^2 along pivot x, g_p -1.7.
start_pose:
  left: [0.5460, -0.0539, -0.6827, 2.0843, -2.3011, 0.9978, -0.8245]
