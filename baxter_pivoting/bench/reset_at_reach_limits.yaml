# bench_reach_e2e.py's second baseline: the executor's return to the start pose at the reach's own
# limits (config/executor.yaml reach/*), so that the sequential run moves the arm as fast as the
# combined one does and the ratio measures the combining alone.
reset:
  max_velocity: 0.85
  max_wrist_velocity: 2.0
  max_acceleration: 3.5
