# bench_reach_e2e.py's third baseline: as reset_at_reach_limits.yaml, and every joint move of the
# sequential run (the return to the start pose, the move onto the pose) streamed in velocity mode
# as a combined goal's approach is, so that neither pays position mode's settling and the ratio
# measures the combining alone.
reset:
  max_velocity: 0.85
  max_wrist_velocity: 2.0
  max_acceleration: 3.5
moves_in_velocity_mode: true
