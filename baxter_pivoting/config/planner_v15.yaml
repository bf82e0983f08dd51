# The paper's first set-up (Sec. V-B, Fig. 6 and the multi-step 0.79 rad case): v_max 15 rad/s,
# 0..15 step 0.2 = 76 velocities x 5 finger distances = 380 actions, upward pivots only.
# config/planner.yaml's default is the arm's whole envelope (the paper's Figs. 7-9 set, both ways).
# Load it after config/planner.yaml: roslaunch baxter_pivoting planner.launch
# overrides:=$(find baxter_pivoting)/config/planner_v15.yaml (pivot_demo.launch: planner_overrides:=).
velocities:
  min: 0.0
  max: 15.0
  step: 0.2
