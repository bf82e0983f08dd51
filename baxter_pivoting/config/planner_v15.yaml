# The paper's first set-up (Sec. V-B, Fig. 6 and the multi-step 0.79 rad case): v_max 15 rad/s,
# 0..15 step 0.2 = 76 velocities x 5 finger distances = 380 actions, upward pivots only.
# config/tool.yaml's default grid is the arm's whole envelope (the paper's Figs. 7-9 set, both ways).
# Loaded into /pivot over config/tool.yaml's grid: roslaunch baxter_pivoting planner.launch
# shared_overrides:=$(find baxter_pivoting)/config/planner_v15.yaml (pivot_demo.launch: shared_overrides:=).
grid:
  velocities:
    min: 0.0
    max: 15.0
    step: 0.2
