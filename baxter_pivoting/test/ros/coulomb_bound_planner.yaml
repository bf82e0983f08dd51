# The planner's Coulomb bound on (config/planner.yaml has it off): loaded over the planner's settings
# by pivot_demo.launch's planner_overrides (e2e_mujoco_fig9.test).
coulomb_bound: true
