# The paper's second set-up (Sec. V-B, target 0.79 rad): v_max 21 rad/s with a coarser velocity
# step so that the action count stays 380 (76 velocities x 5 finger distances).
# Loaded into /pivot over config/tool.yaml's grid, e.g. roslaunch baxter_pivoting planner.launch
# shared_overrides:=$(find baxter_pivoting)/config/planner_v21.yaml
grid:
  velocities:
    min: 0.0
    max: 21.0
    step: 0.28                # 21 / 75: 76 values
