# The held tool and the robot side: shared by every node, loaded into the /pivot namespace
# (rosparam command="load" ns="/pivot"). Defaults are the paper's tool (Table I).
side: left                  # arm holding the tool: left | right
tool:
  inertia: 0.000057248      # I about the centre of mass, kg m^2
  mass: 0.024               # m, kg
  radius: 0.084             # r, pivot point to centre of mass, m
  d0: 0.0189                # finger distance at first contact (zero squeeze), m
  static_friction: 0.0      # gamma, holding torque gamma (d0 - d); 0 = equal to xi
  tag_offset: -0.034        # m, the tag centre along the tool's x from its centre of mass (< 0: towards the
                            # pivot): where the tag is fixed on the tool, so that its place seen from the
                            # pivot gives r (tag_angle's grasp_radius; 0.05 m from the pivot at r 0.084)
  tag_offset_sigma: 0.0005  # m, how well that place is known
# Friction the planner uses until the estimator publishes /pivot/friction, and the estimator's
# prior. The paper's pre-estimated values; the demo starts from its wrong guess (mu 0.1, xi 1).
initial_friction:
  mu: 0.00568               # viscous, N m s / rad
  xi: 11.976                # Coulomb x stiffness, N

# The planner's model grids (Sec. V-B): the planner plans over them, the friction estimator refuses
# observations beyond them (its limits/*_margin). config/planner_v15.yaml and planner_v21.yaml,
# loaded over this into /pivot, are the paper's set-ups.
grid:
  states:                     # tool-angle grid, rad: min, min + step, ..., max. Below the lowest target
    min: -0.1                 # (executor limits/min_target 0): a downward pivot that overshoots a little
                              # leaves the tool where the planner can still plan from
    max: 1.75
    step: 0.05
  velocities:                 # initial angular velocity grid, rad/s: the paper's Figs. 7-9 set (0..21 step
    min: -21.0                # 0.28) in both directions (151 values; negative: pivots towards smaller
    max: 21.0                 # angles, the mirrored stage 1). The velocity envelope (config/robot.yaml
    step: 0.28                # envelope/*) removes per state and direction what the arm cannot deliver.

# The grip as every node believes it (config/sim.yaml world/gripper/* is the simulated truth).
finger_sigma: 0.0001        # m, the gripper's per-command finger error ~ N(0, finger_sigma), its repeatability
                            # (config/sim.yaml explains why not the paper's 0.5 mm accuracy): the planner's
                            # noise model and the estimator's weight of each observation (0: all alike)
max_contact_loss: 0.01      # P(d + finger error >= d0) a grip may risk losing the tool: the planner avoids
                            # likelier actions when an equally short one is not, its identification probe
                            # (explore_away_from) takes the widest grip within it (18.3 mm at 0.1 mm; 18.7 mm
                            # would lose the tool 2.3 %), and the executor refuses a probe above it

# Stage 2 as the arm performs it (dynamics/release_model.h, docs/model.md "The release"): how the
# planner, the friction estimator and the executor believe the arm's motion becomes the released
# tool's rotation. The simulated world has its own, config/sim.yaml world/*. The paper's model
# (Eq. 7 and an instantaneous stop): coupling eq7, stop instantaneous.
release:
  coupling: rigid_body        # rigid_body: a rigid body pinned at the pivot keeps its angular momentum
                              # about it, omega = (m r / J) v . r_perp + omega_g (the physics);
                              # eq7: the paper's omega = v . r_perp / r + omega_g
  stop: envelope              # envelope: the gripper decelerates at what the velocity envelope (config/robot.yaml)
                              # computes per tool angle and direction from joint_acceleration_limits (w1 from
                              # its 4 rad/s in ~16 ms: ~1000..1600 rad/s^2 of theta_dot_0); fixed: at
                              # stop_deceleration everywhere; instantaneous: the paper's Eq. 7
  stop_deceleration: 1200.0   # rad/s^2 of the tool-equivalent velocity: stop fixed; envelope off or
                              # without a value; and observations that carry no measured deceleration
  stop_split: true            # the stop's push as stage 1 made theta_dot_0 (with stop envelope): the
                              # gripper's turn and the pivot point's motion along the tool, per angle and
                              # direction from the envelope and measured in each observation (downward
                              # pivots go ~7 % further without it), and the fingers opening at the executor's
                              # gripper/speed under the cruise's curve; false: the whole push across the tool,
                              # held until the stop
  ramp_slip: true             # stage 1's ramp, in the closed grip (the executor's gripper/grip_percent), slips the
                              # tool where its inertial torque, up to (pi/2) J theta_dot_0 / ramp time (the
                              # envelope's ramp per angle and direction, envelope/max_grip_torque), exceeds what
                              # friction holds, gamma (d0 - grip): a world with xi below ~9.7 on the paper tool.
                              # The planner predicts it once the estimate is identified; the estimator takes the
                              # slip the camera saw in the cruise (config/estimator.yaml stage1_slip/*); false:
                              # the grip taken to hold (the paper)
