# e2e_reach_velocity_moves: the executor's joint moves (the return to the start pose, the moves onto a
# pose) streamed in velocity mode, as a reach's approach is (config/executor.yaml moves_in_velocity_mode).
moves_in_velocity_mode: true
