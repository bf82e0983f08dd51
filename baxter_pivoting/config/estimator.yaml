# Private parameters of the friction_estimator node (launch/friction_estimator.launch loads them
# into ~). The shared tool description and initial_friction come from config/tool.yaml (/pivot).
#
# prior: the estimate before any observation and where the prior residuals pull. Absent (the
# default) = the shared /pivot/initial_friction/{mu,xi}.
# prior:
#   mu: 0.1                 # N m s/rad
#   xi: 1.0                 # N
prior_weight: 1.0           # prior = a measurement of ln mu, ln xi with sd 1/prior_weight (here 1), against
                            # angle residuals in units of angle_sigma: as weak against the data as 0.25
                            # was with angle_sigma 0.02 (the strength is prior_weight x angle_sigma)
prior_centre: prior         # prior | previous: pull toward the prior, or toward the last estimate
prior_loss: cauchy          # none | huber | cauchy: the prior's tails (none: Gaussian). Heavy tails let a
                            # guess far from the data (the paper's mu 0.1, xi 1) stop pulling once the data
                            # fix both; a Gaussian prior of this weight biased the identified xi by -4..-8 %
bounds:                     # plausible range; the fit never leaves it
  mu_min: 1.0e-5            # N m s/rad
  mu_max: 1.0
  xi_min: 0.01              # N
  xi_max: 1000.0
loss:
  type: cauchy              # none | huber | cauchy
  scale: 0.05               # rad: residuals beyond this are treated as outliers
angle_sigma: 0.005          # rad, standard deviation of a measured tool angle: the tag node's error on
                            # rendered frames (bench/RESULTS.md, Tag angle: mean |error| 0.0006-0.001,
                            # max 0.006 rad); the finger error (noise/) comes on top per observation
# The gripper's per-command finger error is the shared /pivot/finger_sigma (config/tool.yaml): an
# observation whose final angle it moves much (a small squeeze) counts for less (residual sd
# sqrt(angle_sigma^2 + (d theta / d d finger_sigma)^2)).
max_iterations: 50          # Ceres iterations per fit
min_rotation: 0.005         # rad: |observed - start| below this = the tool did not move (rejected)
stage1_slip:                # stage 1's ramp slipping the tool in the closed grip (docs/model.md, "Stage 1's ramp")
  min_measured: 0.01        # rad: an observation whose angle in the cruise (PivotObservation.release_angle, the
                            # camera on the gripper) lies further than this from its start is predicted from that
                            # angle; closer (a single frame's noise is ~0.003 rad), as held in the grip
  model_unmeasured: false   # true: an observation without that angle gets the slip modelled from its ramp
                            # (with /pivot/release/ramp_slip); from the paper's guess the fit then finds a second,
                            # slipping minimum at low xi and mu; false: as held
identifiability_log_sigma: 1.0  # a data-only sd of ln(mu), ln(xi) above this = unconstrained
# What the configuration makes physically possible for an observation; anything outside is refused
# with a reason (invalid) and the estimate does not move.
limits:
  # The fastest velocity and the state range are the planner's grid (/pivot/grid, config/tool.yaml).
  velocity_margin: 0.5      # refuse theta_dot_0 above (1 + margin) x the grid's fastest (measured velocities overshoot)
  angle_margin: 1.0         # rad: start and observed angles may lie this far outside the grid's state range
  max_weight: 100.0         # weights are relative, in (0, max_weight]
  # The finger distance must lie in (0, d0) and inside the gripper's range (/pivot/gripper from
  # config/robot.yaml, when loaded). An observed angle further from the start than the tool can
  # turn with zero friction in the model's horizon is refused too.
observations_file: ""       # YAML file keeping the observations across restarts; "" = none
