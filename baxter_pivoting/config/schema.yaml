# The parameter schema: one entry per parameter of the stack, by its full name under /pivot.
#
# This file is the one place a parameter is defined. scripts/param_schema reads it (CMake runs it,
# and the test `param_schema`):
#   - config/*.yaml must hold exactly the parameters whose `file` is theirs, at their `default`
#     (the test fails on a missing, extra or drifted key);
#   - docs/parameters.md is generated from it (the test fails when it is stale; regenerate with
#     `python3 scripts/param_schema docs`);
#   - a C++ table (param_schema.h in the build space) lets each node's *_node_params rostest set
#     every key it reads just outside its range and expect the node's loader to refuse it by name.
# YAML, not a .def: the config files it describes are YAML, Python reads it with no parser of its
# own, and the C++ side gets a generated table (the build runs the generator), so neither language
# holds a copy.
#
# Fields:
#   file     the config file (config/<file>) that gives the default, loaded into the name's
#            namespace (/pivot: shared by every node; /pivot/<node>: that node's private ones)
#   type     double | int | bool | string | double[N] (a list of N numbers; [] any length)
#   unit     SI unit ("" for none)
#   default  the value the config file holds
#   range    [min, max], inclusive, that the loader accepts (absent: checked by the core, or any)
#   check    a further condition on another key, when there is one
#   allowed  the values a string may take
#   level    operator (set per tool, robot and camera) | expert (tuning and research)
#   meaning  what it does
#   reconfigure  true: also tunable while the stack runs (dynamic_reconfigure; applied from the
#            next goal or measurement). cfg/*.cfg build their servers from these entries, one
#            server per namespace (scripts/param_schema RECONFIGURE): dynamic_reconfigure's names
#            cannot hold a '/'

/pivot/side:
  file: tool.yaml
  type: string
  unit: ''
  default: left
  allowed: [left, right]
  level: operator
  meaning: >-
    arm holding the tool

/pivot/tool/inertia:
  file: tool.yaml
  type: double
  unit: kg m^2
  default: 5.7248e-05
  level: operator
  meaning: >-
    I about the tool's centre of mass

/pivot/tool/mass:
  file: tool.yaml
  type: double
  unit: kg
  default: 0.024
  level: operator
  meaning: >-
    the tool's mass

/pivot/tool/radius:
  file: tool.yaml
  type: double
  unit: m
  default: 0.084
  range: [0.0001, 1.0]
  level: operator
  meaning: >-
    r, pivot point to the tool's centre of mass

/pivot/tool/d0:
  file: tool.yaml
  type: double
  unit: m
  default: 0.0189
  level: operator
  meaning: >-
    finger distance at first contact (zero squeeze)

/pivot/tool/static_friction:
  file: tool.yaml
  type: double
  unit: N
  default: 0.0
  level: operator
  meaning: >-
    gamma of the holding torque gamma (d0 - d) the closed grip passes to the tool before it slips;
    0 = equal to xi

/pivot/tool/tag_offset:
  file: tool.yaml
  type: double
  unit: 'm'
  default: -0.034
  range: [-2.0, 2.0]
  level: operator
  meaning: >-
    the tag centre along the tool's x from its centre of mass (< 0: towards the pivot): where the
    tag is fixed on the tool, so that its place seen from the pivot gives r (tag_angle's
    grasp_radius)

/pivot/tool/tag_offset_sigma:
  file: tool.yaml
  type: double
  unit: 'm'
  default: 0.0005
  range: [0.0, 0.1]
  level: expert
  meaning: >-
    how well the tag's place on the tool is known (a term of the measured r's uncertainty)

/pivot/initial_friction/mu:
  file: tool.yaml
  type: double
  unit: N m s/rad
  default: 0.00568
  level: operator
  meaning: >-
    the viscous coefficient the planner uses until the estimator publishes /pivot/friction, and the
    estimator's prior

/pivot/initial_friction/xi:
  file: tool.yaml
  type: double
  unit: N
  default: 11.976
  level: operator
  meaning: >-
    the Coulomb x stiffness coefficient likewise (the demo's wrong guess is mu 0.1, xi 1)

/pivot/grid/states/min:
  file: tool.yaml
  type: double
  unit: rad
  default: -0.1
  level: expert
  meaning: >-
    the planner's tool-angle grid min, min + step, ..., max: its first state, below the lowest
    target (executor limits/min_target 0), so that a downward pivot that overshoots a little leaves
    the tool where the planner can still plan from; the friction estimator refuses observations
    further than limits/angle_margin outside the grid

/pivot/grid/states/max:
  file: tool.yaml
  type: double
  unit: rad
  default: 1.75
  range: [-3.2, 3.2]
  check: at least /pivot/executor/limits/min_target
  level: expert
  meaning: >-
    the tool-angle grid's last state: also the highest target the executor accepts and the last
    angle of the velocity envelope

/pivot/grid/states/step:
  file: tool.yaml
  type: double
  unit: rad
  default: 0.05
  level: expert
  meaning: >-
    the tool-angle grid's step

/pivot/grid/velocities/min:
  file: tool.yaml
  type: double
  unit: rad/s
  default: -21.0
  level: expert
  meaning: >-
    the planner's initial angular velocity grid: the paper's Figs. 7-9 set (0..21 step 0.28) in both
    directions (151 values; negative: pivots towards smaller angles, the mirrored stage 1); the
    velocity envelope (config/robot.yaml envelope/*) removes per state and direction what the arm
    cannot deliver. config/planner_v15.yaml and planner_v21.yaml are the paper's set-ups

/pivot/grid/velocities/max:
  file: tool.yaml
  type: double
  unit: rad/s
  default: 21.0
  range: [1.0e-06, 1000000.0]
  level: expert
  meaning: >-
    the velocity grid's fastest; the friction estimator refuses theta_dot_0 above (1 +
    limits/velocity_margin) x the grid's fastest

/pivot/grid/velocities/step:
  file: tool.yaml
  type: double
  unit: rad/s
  default: 0.28
  level: expert
  meaning: >-
    the velocity grid's step

/pivot/finger_sigma:
  file: tool.yaml
  type: double
  unit: m
  default: 0.0001
  range: [0.0, 0.01]
  level: operator
  meaning: >-
    the gripper's per-command finger error ~ N(0, finger_sigma), its repeatability (config/sim.yaml
    explains why not the paper's 0.5 mm accuracy): the planner's noise model (robust choice,
    success_probability) and the estimator's weight of each observation, whose final angle it moves
    (residual sd sqrt(angle_sigma^2 + (d theta / d d finger_sigma)^2)); 0: every observation counts
    alike

/pivot/max_contact_loss:
  file: tool.yaml
  type: double
  unit: ''
  default: 0.01
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    the probability P(d + finger error >= d0) of losing the tool a grip may risk: the planner avoids
    likelier actions when an equally short one is not (noise/keep_tool_first), its identification
    probe (explore_away_from) takes the widest grip within it (18.3 mm at 0.1 mm; 18.7 mm would lose
    the tool 2.3 %), and the executor refuses a probe above it

/pivot/release/coupling:
  file: tool.yaml
  type: string
  unit: ''
  default: rigid_body
  allowed: [rigid_body, eq7]
  level: expert
  meaning: >-
    rigid_body: a rigid body pinned at the pivot keeps its angular momentum about it, omega = (m r /
    J) v . r_perp + omega_g (the physics); eq7: the paper's omega = v . r_perp / r + omega_g

/pivot/release/stop:
  file: tool.yaml
  type: string
  unit: ''
  default: envelope
  allowed: [envelope, fixed, instantaneous]
  level: expert
  meaning: >-
    envelope: the gripper decelerates at what the velocity envelope (config/robot.yaml) computes per
    tool angle and direction from joint_acceleration_limits (w1 from its 4 rad/s in ~16 ms:
    ~1000..1600 rad/s^2 of theta_dot_0); fixed: at stop_deceleration everywhere; instantaneous: the
    paper's Eq. 7

/pivot/release/stop_deceleration:
  file: tool.yaml
  type: double
  unit: rad/s^2
  default: 1200.0
  range: [1.0, 1000000.0]
  level: expert
  meaning: >-
    rad/s^2 of the tool-equivalent velocity: stop fixed; envelope off or without a value; and
    observations that carry no measured deceleration

/pivot/release/stop_split:
  file: tool.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    the stop's push as stage 1 made theta_dot_0 (with stop envelope): the gripper's turn and the
    pivot point's motion along the tool, per angle and direction from the envelope and measured in
    each observation (downward pivots go ~7 % further without it), and the fingers opening at the
    executor's gripper/speed under the cruise's curve; false: the whole push across the tool, held
    until the stop

/pivot/release/ramp_slip:
  file: tool.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    stage 1's ramp, in the closed grip (the executor's gripper/grip_percent), slips the tool where
    its inertial torque, up to (pi/2) J theta_dot_0 / ramp time (the envelope's ramp per angle and
    direction, envelope/max_grip_torque), exceeds what friction holds, gamma (d0 - grip): a world
    with xi below ~9.7 on the paper tool. The planner predicts it once the estimate is identified;
    the estimator takes the slip the camera saw in the cruise (config/estimator.yaml stage1_slip/*);
    false: the grip taken to hold (the paper)

/pivot/gripper/closed_distance:
  file: robot.yaml
  type: double
  unit: m
  default: 0.016
  range: [0.0, 0.2]
  level: operator
  meaning: >-
    finger separation at gripper position 0 % (extended_narrow fingers, slot 2: 16 mm, so the paper's
    working range d = 17.1 .. 18.7 mm lies at 2.6 .. 6.5 %, and d0 = 18.9 mm at 7.0 %)

/pivot/gripper/metres_per_percent:
  file: robot.yaml
  type: double
  unit: m/%
  default: 0.0004167
  range: [1.0e-06, 0.002]
  level: operator
  meaning: >-
    finger separation per percent of Baxter's gripper position: d = closed_distance + percent x
    metres_per_percent

/pivot/gripper/latency:
  file: robot.yaml
  type: double
  unit: s
  default: 0.05
  range: [0.0, 2.0]
  level: expert
  meaning: >-
    from a gripper command to the fingers moving

/pivot/gripper/speed:
  file: robot.yaml
  type: double
  unit: m/s
  default: 0.0833
  range: [0.0001, 10.0]
  level: expert
  meaning: >-
    finger separation speed at the executor's gripper/configure_velocity (200 %/s x 0.4167 mm/%):
    the executor times the release by it, the planner and the estimator model the opening under the
    cruise by it

/pivot/gripper/grip_percent:
  file: robot.yaml
  type: double
  unit: '%'
  default: 0.0
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    gripper position that grips the tool firmly in stage 1 (the fingers stop on it)

/pivot/base_frame:
  file: robot.yaml
  type: string
  unit: ''
  default: base
  level: operator
  meaning: >-
    root of /robot_description

/pivot/pivot_frame:
  file: robot.yaml
  type: string
  unit: ''
  default: pivot
  level: operator
  meaning: >-
    fixed to <side>_gripper at the finger contact point (launch/pivot_frames.launch)

/pivot/start_pose/left:
  file: robot.yaml
  type: double[7]
  unit: rad
  default: [0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0]
  level: operator
  meaning: >-
    the executor's start pose of the left arm, chain order s0 s1 e0 e1 w0 w1 w2: the pivot axis
    vertical and parallel to w1, the gripper 45 degrees outward, the pivot point at (0.80, +-0.27,
    0.22) m; over the whole stage-1 motion the joint limits allow theta_dot_0 = 17 rad/s at any tool
    angle 0 .. 0.9 rad (docs/executor.md, "Start pose"). The planner's velocity envelope is computed
    from it too

/pivot/start_pose/right:
  file: robot.yaml
  type: double[7]
  unit: rad
  default: [-0.7138, 0.5059, 1.4892, 1.7169, -0.5119, 0.5462, 0.0]
  level: operator
  meaning: >-
    the right arm's start pose (the left one mirrored)

/pivot/joint_acceleration_limits:
  file: robot.yaml
  type: double[7]
  unit: rad/s^2
  default: [20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0]
  level: expert
  meaning: >-
    Joint acceleration limits, rad/s^2, chain order s0 s1 e0 e1 w0 w1 w2: what each joint can do at
    the executor's start pose with the gripper and the paper's tool, (effort - |gravity torque|) /
    M_ii from the URDF's effort limits and inertials (kinematics/arm_dynamics.h; bench_envelope
    prints the budget: s0 22.1, s1 64.3, e0 31.0, e1 54.5, w0 450.7, w1 247.3, w2 17164), rounded
    down to 5. w2 is capped at w0's 450: it moves only the gripper about its own axis (0.0009 kg
    m^2), where the motor's own rotor inertia, absent from the URDF, is what really limits it. The
    motors' reflected rotor inertias would lower every value: these are upper bounds, not
    guarantees. The simulator's arm/max_acceleration (config/sim.yaml) should be these numbers.

/pivot/envelope/enabled:
  file: robot.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    compute the velocity envelope (false: the planner's velocity grid only; the executor refuses to
    start)

/pivot/envelope/law:
  file: robot.yaml
  type: string
  unit: ''
  default: eq7
  allowed: [eq7, fixed_twist]
  level: expert
  meaning: >-
    eq7: only Eq. 7 and the pivot plane are prescribed, the joints share the motion by their
    velocity limits (a wrist flick with w1 at any tool angle); fixed_twist: the pivot point along
    r_perp, rotation_fraction of it turning

/pivot/envelope/rotation_fraction:
  file: robot.yaml
  type: double
  unit: ''
  default: 0.15
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    fixed_twist only

/pivot/envelope/damping:
  file: robot.yaml
  type: double
  unit: ''
  default: 0.005
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    damped least squares lambda

/pivot/envelope/horizon:
  file: robot.yaml
  type: double
  unit: s
  default: 0.1
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    no joint may reach a position limit within it

/pivot/envelope/cruise_time:
  file: robot.yaml
  type: double
  unit: s
  default: 0.05
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    s at full speed before the stop. The executor cruises longer only
    when the fingers, which start to move a latency after the release command, would otherwise open
    before the cruise: (d0 - d*)/speed + one command period, 0.032 s at 17.1 mm, within these 0.05 s

/pivot/envelope/max_distance:
  file: robot.yaml
  type: double
  unit: m
  default: 0.4
  range: [0.001, 10.0]
  level: expert
  meaning: >-
    m of pivot-point travel in front of the start pose

/pivot/envelope/max_grip_torque:
  file: robot.yaml
  type: double
  unit: N m
  default: 0.028
  range: [1.0e-06, 100.0]
  level: expert
  meaning: >-
    N m the closed grip may pass to the tool while stage 1 accelerates it: the executor's 8 m/s^2
    and 30 rad/s^2 for the paper tool, (J/r) a + J alpha

/pivot/envelope/max_stop_time:
  file: robot.yaml
  type: double
  unit: s
  default: 0.05
  range: [0.0001, 10.0]
  level: expert
  meaning: >-
    s the stage-2 stop may take at joint_acceleration_limits. The release model (config/tool.yaml
    release/*) predicts what friction takes from the tool meanwhile, so the bound only keeps slow
    joints (s0 from 1.5 rad/s in 0.075 s) from carrying stage 1: it weights each joint by the speed
    it can stop from in this time. w1 alone stops from its 4 rad/s in 0.016 s.

/pivot/envelope/max_velocity:
  file: robot.yaml
  type: double
  unit: rad/s
  default: 40.0
  range: [0.1, 100.0]
  level: expert
  meaning: >-
    the search's cap

/pivot/envelope/margin:
  file: robot.yaml
  type: double
  unit: ''
  default: 0.03
  range: [0.0, 0.5]
  level: expert
  meaning: >-
    fraction of every limit the planner and executor keep in hand: stage 1 starts from where the arm
    really is, a hair off the start pose, and a plan at the model's exact limit can then be
    undeliverable (w1 binds)

/pivot/envelope/travel_margin:
  file: robot.yaml
  type: double
  unit: ''
  default: 0.1
  range: [0.0, 0.5]
  level: expert
  meaning: >-
    fraction of max_distance the table keeps in hand (the executor checks the real motion at the
    full max_distance): a downward plan below a travel-bound limit travelled 0.427 m from the arm's
    real pose, 0.4015 m with 3 % in hand

/pivot/envelope/angles/min:
  file: robot.yaml
  type: double
  unit: rad
  default: 0.0
  level: expert
  meaning: >-
    the envelope's tool-angle grid: first angle (its last is /pivot/grid/states/max)

/pivot/envelope/angles/step:
  file: robot.yaml
  type: double
  unit: rad
  default: 0.05
  level: expert
  meaning: >-
    the envelope's tool-angle grid: step

/pivot/envelope/pivot_offset/position:
  file: robot.yaml
  type: double[3]
  unit: m
  default: [0.0, 0.0, -0.015]
  level: expert
  meaning: >-
    tip (<side>_gripper) -> pivot frame translation, as launch/pivot_frames.launch's defaults
    publish it

/pivot/envelope/pivot_offset/orientation:
  file: robot.yaml
  type: double[4]
  unit: ''
  default: [-0.5, -0.5, -0.5, 0.5]
  level: expert
  meaning: >-
    tip -> pivot frame rotation, quaternion x y z w

/pivot/gripper/finger_type:
  file: gripper.yaml
  type: string
  unit: ''
  default: extended_narrow
  allowed: [standard_narrow, standard_wide, extended_narrow, extended_wide, custom]
  level: operator
  meaning: >-
    the fingers mounted, as Rethink's rethink_electric_gripper.xacro names them (with finger_length
    they place the pivot frame, launch/pivot_frames.launch); custom: any finger_length

/pivot/gripper/finger_length:
  file: gripper.yaml
  type: double
  unit: m
  default: 0.1127
  level: operator
  meaning: >-
    extended_* 0.1127, standard_* 0.075 (fingers/*.xacro); any for custom

/pivot/gripper/gripper_base:
  file: gripper.yaml
  type: double
  unit: m
  default: 0.025
  level: expert
  meaning: >-
    <side>_hand -> the electric gripper's base

/pivot/gripper/finger_base:
  file: gripper.yaml
  type: double
  unit: m
  default: 0.02
  level: expert
  meaning: >-
    gripper base -> the fingers' root (the xacro's tip is length + 0.02)

/pivot/gripper/contact_depth:
  file: gripper.yaml
  type: double
  unit: m
  default: 0.015
  level: expert
  meaning: >-
    the contact point (the pivot) behind the fingertips

/pivot/executor/default_tolerance:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.1
  range: [0.0001, 1.0]
  level: operator
  reconfigure: true
  meaning: >-
    when a goal's tolerance is 0 (the paper's delta)

/pivot/executor/default_max_attempts:
  file: executor.yaml
  type: int
  unit: ''
  default: 8
  range: [1, 100]
  level: operator
  reconfigure: true
  meaning: >-
    when a goal's max_attempts is 0 (the paper's Fig. 9 needed 8)

/pivot/executor/limits/min_target:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.0
  range: [-3.2, 3.2]
  level: expert
  meaning: >-
    goals below this target are rejected (the highest target is /pivot/grid/states/max)

/pivot/executor/limits/max_tolerance:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.5
  range: [0.0001, 3.2]
  level: expert
  meaning: >-
    goals with a larger tolerance are rejected
  check: at least default_tolerance

/pivot/executor/limits/max_attempts:
  file: executor.yaml
  type: int
  unit: ''
  default: 50
  range: [1, 1000]
  level: expert
  meaning: >-
    goals asking for more attempts are rejected
  check: at least default_max_attempts

/pivot/executor/start_pose_tolerance:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.01
  range: [0.0001, 0.2]
  level: expert
  meaning: >-
    rad per joint: arrived

/pivot/executor/position_speed_ratio:
  file: executor.yaml
  type: double
  unit: ''
  default: 0.6
  range: [0.01, 1.0]
  level: expert
  meaning: >-
    /robot/limb/<side>/set_speed_ratio for the return to the start pose

/pivot/executor/moves_in_velocity_mode:
  file: executor.yaml
  type: bool
  unit: ''
  default: false
  level: expert
  meaning: >-
    the return to the start pose and the moves onto a target pose: streamed as position-mode targets
    like baxter_interface (false; the arm trails them and settles after the trajectory ends), or in
    velocity mode like a reach's approach, the trajectory's velocity plus a bounded pull to its
    position (true)

/pivot/executor/reset/max_velocity:
  file: executor.yaml
  type: double
  unit: rad/s
  default: 0.6
  range: [0.01, 4.0]
  level: expert
  meaning: >-
    rad/s per shoulder and elbow joint (s0 s1 e0 e1)

/pivot/executor/reset/max_wrist_velocity:
  file: executor.yaml
  type: double
  unit: rad/s
  default: 0.6
  range: [0.01, 4.0]
  level: expert
  meaning: >-
    rad/s per wrist joint (w0 w1 w2); as reach/max_wrist_velocity

/pivot/executor/reset/max_acceleration:
  file: executor.yaml
  type: double
  unit: rad/s^2
  default: 1.5
  range: [0.01, 100.0]
  level: expert
  meaning: >-
    rad/s^2 per joint: gentle, the tool is held by friction only

/pivot/executor/reach/max_velocity:
  file: executor.yaml
  type: double
  unit: rad/s
  default: 0.85
  range: [0.01, 4.0]
  level: expert
  meaning: >-
    rad/s per shoulder and elbow joint (s0 s1 e0 e1): below position mode's cap for them
    (position_speed_ratio x their 1.5 rad/s = 0.9)

/pivot/executor/reach/max_wrist_velocity:
  file: executor.yaml
  type: double
  unit: rad/s
  default: 2.0
  range: [0.01, 4.0]
  level: expert
  meaning: >-
    rad/s per wrist joint (w0 w1 w2): below their cap, 0.6 x 4 = 2.4. A reach's approach winds w1
    back by stage 1's own travel (~0.35 rad), often the largest joint change of the approach

/pivot/executor/reach/max_acceleration:
  file: executor.yaml
  type: double
  unit: rad/s^2
  default: 3.5
  range: [0.01, 100.0]
  level: expert
  meaning: >-
    rad/s^2 per joint, below the simulated position mode's 4. The tool is held by friction only: the
    reach checks the torque the grip passes to it on the way (J alpha + m r (a - g) . r_perp)
    against envelope/max_grip_torque and slows the approach where it would exceed it (at these
    limits it needs at most ~0.01 of the 0.028 N m over the bench's 20 poses)

/pivot/executor/reach/max_blend:
  file: executor.yaml
  type: double
  unit: ''
  default: 1.0
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    of stage 1's ramp the approach may overlap (0 .. 1): the approach does not stop at the via
    point, stage 1's ramp starts while it still decelerates (velocity mode, the two velocities
    added) where the grip torque, the joints' accelerations, velocities and ranges allow
    (reach_motion.h); 0: the arm stops at the via point and settles there first (position mode)

/pivot/executor/reach/position_tolerance:
  file: executor.yaml
  type: double
  unit: m
  default: 0.01
  range: [0.0001, 0.1]
  level: expert
  meaning: >-
    the gripper ended at the pose (a goal ending farther aborts)

/pivot/executor/reach/orientation_tolerance:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.05
  range: [0.0001, 0.5]
  level: expert
  meaning: >-
    the gripper ended at the pose's orientation (a goal ending farther aborts)

/pivot/executor/reach/correct_position:
  file: executor.yaml
  type: double
  unit: m
  default: 0.002
  range: [0.0, 0.1]
  level: expert
  meaning: >-
    after the pivot, a larger error is corrected by a last joint move to the pose (the stop
    overshoots where the arm brakes slower than its model)

/pivot/executor/reach/correct_orientation:
  file: executor.yaml
  type: double
  unit: rad
  default: 0.01
  range: [0.0, 0.5]
  level: expert
  meaning: >-
    likewise

/pivot/executor/command_rate:
  file: executor.yaml
  type: double
  unit: Hz
  default: 800.0
  range: [100.0, 1000.0]
  level: expert
  meaning: >-
    Hz of velocity commands in stages 1-2 (Baxter's SDK: 100 by default, reliable up to 800). Each
    command is a velocity step the joints take at their acceleration limit: at 200 Hz those jolts
    let the gripped tool slip back ~0.013 rad during the ramp (simulator), at 800 Hz ~0.001

/pivot/executor/kinematics/min_twist_scale:
  file: executor.yaml
  type: double
  unit: ''
  default: 0.85
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    below this fraction of the twist the joint limits bind: abort (above it the observation reports
    the velocity actually delivered)

/pivot/executor/stage1/late_step:
  file: executor.yaml
  type: double
  unit: s
  default: 0.004
  range: [0.0, 0.05]
  level: expert
  meaning: >-
    s of the ramp one late command cycle may catch up at once (at least 1.5 command periods). A
    loaded machine runs the loop late (4-9 ms gaps at 800 Hz, stalls of tens of ms) while the arm
    holds the last command: the profile's clock follows time within this step, and beyond it catches
    up only as fast as the ramp's steepest velocity step allows (no jolt the grip would not hold);
    the stop comes at the planned travel (execution/stage1_timing.h), so a stretched ramp does not
    carry the arm towards its joint limits or past a reach's pose

/pivot/executor/stage2/stop_hold_time:
  file: executor.yaml
  type: double
  unit: s
  default: 0.2
  range: [0.0, 2.0]
  level: expert
  meaning: >-
    s of zero velocities before position hold (the arm is at rest by then)

/pivot/executor/stage2/release_sync_offset:
  file: executor.yaml
  type: double
  unit: s
  default: 0.0
  range: [-1.0, 1.0]
  level: expert
  meaning: >-
    s after the stop command at which the fingers reach d*

/pivot/executor/gripper/configure_velocity:
  file: executor.yaml
  type: double
  unit: '%'
  default: 100.0
  range: [1.0, 100.0]
  level: expert
  meaning: >-
    of the maximum finger speed, sent with `configure` before each goal

/pivot/executor/gravity:
  file: executor.yaml
  type: double
  unit: m/s^2
  default: 9.81
  range: [0.0, 20.0]
  level: expert
  meaning: >-
    m/s^2 along -z of the base frame

/pivot/executor/horizontal_threshold:
  file: executor.yaml
  type: double
  unit: m/s^2
  default: 0.05
  range: [0.0, 5.0]
  level: expert
  meaning: >-
    less in-plane gravity than this counts as the horizontal plane

/pivot/executor/plan_method:
  file: executor.yaml
  type: string
  unit: ''
  default: ''
  allowed: ['', dp, q_learning]
  level: expert
  meaning: >-
    empty: the planner's default

/pivot/executor/identification/vary_finger_distance:
  file: executor.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    while the estimate leaves a direction unconstrained (FrictionEstimate identified = false), plan
    at the widest grip first, then at the finger distance farthest from this goal's earlier ones
    (the next farthest when one is refused), if that is as few steps and ...

/pivot/executor/identification/max_probability_loss:
  file: executor.yaml
  type: double
  unit: ''
  default: 0.2
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    ... at most this much less likely to succeed (planner's noise model)


/pivot/executor/grasp/measure:
  file: executor.yaml
  type: bool
  unit: ''
  default: true
  level: operator
  reconfigure: true
  meaning: >-
    plan and drive with the grasp the tag (r) and the gripper's force (d0) measure once trusted
    (false: always the configured tool/radius and tool/d0)

/pivot/executor/grasp/max_radius_sigma:
  file: executor.yaml
  type: double
  unit: 'm'
  default: 0.003
  range: [1.0e-05, 0.1]
  level: expert
  meaning: >-
    a measured r less certain than this is not used

/pivot/executor/grasp/max_d0_sigma:
  file: executor.yaml
  type: double
  unit: 'm'
  default: 0.0001
  range: [1.0e-06, 0.01]
  level: expert
  meaning: >-
    a measured d0 less certain than this is not used

/pivot/executor/grasp/disagreement:
  file: executor.yaml
  type: double
  unit: ''
  default: 2.0
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    sigmas from the configuration beyond which a trusted measurement replaces it (and is reported)

/pivot/executor/grasp/regrasp:
  file: executor.yaml
  type: double
  unit: ''
  default: 3.0
  range: [0.5, 20.0]
  level: expert
  meaning: >-
    sigmas between the grasp's r and a new reading beyond which the grasp moved: the gripper's force
    samples of the old place no longer give d0 (they still tell the pads' compliance)

/pivot/executor/grasp/radius_hold:
  file: executor.yaml
  type: double
  unit: ''
  default: 0.5
  range: [0.0, 3.0]
  level: expert
  meaning: >-
    sigmas the mean of the agreeing r readings must move before the r in use follows it (0: every
    reading moves it), so that attempts with one grasp plan and drive with the identical r

/pivot/executor/grasp/min_force:
  file: executor.yaml
  type: double
  unit: '%'
  default: 1.0
  range: [0.0, 50.0]
  level: expert
  meaning: >-
    the gripper's force reading below which a rest is not on the tool (its noise floor)

/pivot/executor/grasp/max_force:
  file: executor.yaml
  type: double
  unit: '%'
  default: 99.0
  range: [1.0, 100.0]
  level: expert
  meaning: >-
    at or above this force reading the gripper saturates: the rest says nothing of d0

/pivot/executor/grasp/settle_time:
  file: executor.yaml
  type: double
  unit: 's'
  default: 0.1
  range: [0.0, 2.0]
  level: expert
  meaning: >-
    the gripper at rest this long gives one sample (position, force) of where the force rises

/pivot/executor/identification/closest_if_unreachable:
  file: executor.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    while the estimate is not identified, a target it says no plan reaches gets the pivot landing
    closest to it (PlanPivot closest_if_unreachable), whose observation corrects the estimate: the
    paper's guess (mu 0.1) turns a light tool (m 0.015 kg, r 0.05 m) 0.012 rad per pivot at most;
    false (or identified): abort, as before

/pivot/executor/timeouts/joint_states:
  file: executor.yaml
  type: double
  unit: s
  default: 0.5
  range: [0.01, 10.0]
  level: expert
  meaning: >-
    without a complete joint state, abort

/pivot/executor/timeouts/robot_state:
  file: executor.yaml
  type: double
  unit: s
  default: 3.0
  range: [0.01, 10.0]
  level: expert
  meaning: >-
    for the first /robot/state, joint state and gripper state of a goal

/pivot/executor/timeouts/measure:
  file: executor.yaml
  type: double
  unit: s
  default: 5.0
  range: [0.1, 60.0]
  level: expert
  meaning: >-
    the tag node's own wait for a still tool (MeasureAngle.timeout)

/pivot/executor/timeouts/plan:
  file: executor.yaml
  type: double
  unit: s
  default: 30.0
  range: [0.1, 300.0]
  level: expert
  meaning: >-
    the planner's answer (a new friction estimate rebuilds its tables)

/pivot/executor/timeouts/estimate:
  file: executor.yaml
  type: double
  unit: s
  default: 20.0
  range: [0.1, 300.0]
  level: expert
  meaning: >-
    the friction estimator's answer to add_observation

/pivot/executor/timeouts/reset:
  file: executor.yaml
  type: double
  unit: s
  default: 15.0
  range: [0.1, 60.0]
  level: expert
  meaning: >-
    back to the start pose

/pivot/executor/timeouts/gripper:
  file: executor.yaml
  type: double
  unit: s
  default: 3.0
  range: [0.1, 30.0]
  level: expert
  meaning: >-
    calibration

/pivot/executor/timeouts/settle:
  file: executor.yaml
  type: double
  unit: s
  default: 0.2
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    after the predicted stop, before measuring

/pivot/executor/csv_path:
  file: executor.yaml
  type: string
  unit: ''
  default: ''
  level: operator
  meaning: >-
    append every attempt here (empty: none)

/pivot/planner/method:
  file: planner.yaml
  type: string
  unit: ''
  default: dp
  allowed: [dp, q_learning]
  level: expert
  meaning: >-
    default solver: dp (exact dynamic programming) | q_learning (the paper's)







/pivot/planner/finger_distances:
  file: planner.yaml
  type: double[]
  unit: m
  default: [0.0171, 0.0175, 0.0179, 0.0183, 0.0187]
  level: expert
  meaning: >-
    each < tool/d0

/pivot/planner/tolerance:
  file: planner.yaml
  type: double
  unit: rad
  default: 0.1
  level: expert
  meaning: >-
    delta of Eq. 9, rad: the goal is |theta - target| <= delta

/pivot/planner/integration/max_step:
  file: planner.yaml
  type: double
  unit: s
  default: 0.02
  level: expert
  meaning: >-
    the RK4 step at most

/pivot/planner/integration/relative_step:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.5
  level: expert
  meaning: >-
    fraction of J / mu

/pivot/planner/integration/max_time:
  file: planner.yaml
  type: double
  unit: s
  default: 3.0
  level: expert
  meaning: >-
    a tool still moving then is a failure

/pivot/planner/q_learning/alpha:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.5
  level: expert
  meaning: >-
    learning rate (PyBrain's Q(alpha, gamma))

/pivot/planner/q_learning/gamma:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.99
  level: expert
  meaning: >-
    discount (PyBrain's Q(alpha, gamma))

/pivot/planner/q_learning/epsilon:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.3
  level: expert
  meaning: >-
    exploration (PyBrain's EpsilonGreedyExplorer)

/pivot/planner/q_learning/epsilon_decay:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.9999
  level: expert
  meaning: >-
    epsilon is multiplied by this after every action

/pivot/planner/q_learning/iterations_per_episode:
  file: planner.yaml
  type: int
  unit: ''
  default: 50
  level: expert
  meaning: >-
    actions per episode

/pivot/planner/q_learning/max_episodes:
  file: planner.yaml
  type: int
  unit: ''
  default: 1000
  level: expert
  meaning: >-
    episodes trained per (target, tolerance, start state)

/pivot/planner/q_learning/initial_value:
  file: planner.yaml
  type: double
  unit: ''
  default: 1.0
  level: expert
  meaning: >-
    Q table before learning (PyBrain's examples: initialize(1.), optimistic)

/pivot/planner/q_learning/seed:
  file: planner.yaml
  type: int
  unit: ''
  default: 1
  range: [0, 2147483647]
  level: expert
  meaning: >-
    the learner's random seed

/pivot/planner/noise/velocity_sigma:
  file: planner.yaml
  type: double
  unit: ''
  default: 0.05
  level: expert
  meaning: >-
    executed velocity = alpha x commanded, alpha ~ N(1, velocity_sigma)


/pivot/planner/noise/samples:
  file: planner.yaml
  type: int
  unit: ''
  default: 5
  level: expert
  meaning: >-
    Gauss-Hermite nodes per dimension where the landing angle is evaluated (samples^2 pivots per
    action), integrated between them; the loss of contact (d + error >= d0) is counted exactly, not
    sampled


/pivot/planner/noise/keep_tool_first:
  file: planner.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    dp: a plan whose every grip stays within max_contact_loss comes before a shorter one that does
    not, when it fits the request's max_steps (the executor: the attempts left). 0 -> 0.79 rad at
    the paper's friction then takes 2 steps at 18.3 mm, not 1 at 18.7 (a 2.3 % loss; > 50 % with
    fingers 0.2 mm wider than configured), unless the goal allows one attempt. false: the shortest
    plan first


/pivot/planner/gravity/g_p:
  file: planner.yaml
  type: double
  unit: m/s^2
  default: 0.0
  level: expert
  meaning: >-
    m/s^2 (0 = horizontal plane, as in the paper's first experiment)

/pivot/planner/gravity/direction:
  file: planner.yaml
  type: double
  unit: rad
  default: 0.0
  level: expert
  meaning: >-
    in the pivot frame (0 = Eq. 5)

/pivot/planner/coulomb_bound:
  file: planner.yaml
  type: bool
  unit: ''
  default: false
  level: expert
  meaning: >-
    while the friction estimate is not identified, the first step of every plan (the identifying
    shot, the closest landing) only takes actions whose landing under the Coulomb-only model (mu ->
    0 with the estimate's xi: the largest landing any mu gives) stays inside the state grid, so that
    it stays measurable whatever the viscous part turns out to be (the MuJoCo world has none: from
    the paper's guess its first shot turned the tool 2.8 rad). false (the default): no such bound; in the
    analytic world it costs Fig. 9 an attempt and Fig. 6 from a known prior its one-shot goals

/pivot/planner/coulomb_bound_margin:
  file: planner.yaml
  type: double
  unit: rad
  default: 0.0
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    how far beyond the state grid the Coulomb-bounded landing (coulomb_bound) may go (the estimator
    measures its limits/angle_margin, 1 rad, beyond the grid). 0: inside the grid, where the next
    plan can start; at 0.75 the Coulomb-only core world landed at ~2.1 rad in 2 of 10 runs, where
    the envelope's downward pivots could not bring the tool back, and the goal aborted (the paper's
    world gained: mu and xi within 20 % after Fig. 9 in 18/20 instead of 15/20)

/pivot/planner/max_cached_models:
  file: planner.yaml
  type: int
  unit: ''
  default: 8
  range: [1, 64]
  level: expert
  meaning: >-
    transition tables kept at once (one per gravity in use)

/pivot/friction_estimator/prior_weight:
  file: estimator.yaml
  type: double
  unit: ''
  default: 1.0
  range: [1.0e-09, 1000000000.0]
  level: expert
  meaning: >-
    prior = a measurement of ln mu, ln xi with sd 1/prior_weight (here 1), against angle residuals
    in units of angle_sigma: as weak against the data as 0.25 was with angle_sigma 0.02 (the
    strength is prior_weight x angle_sigma)

/pivot/friction_estimator/prior_centre:
  file: estimator.yaml
  type: string
  unit: ''
  default: prior
  allowed: [prior, previous]
  level: expert
  meaning: >-
    prior | previous: pull toward the prior, or toward the last estimate

/pivot/friction_estimator/prior_loss:
  file: estimator.yaml
  type: string
  unit: ''
  default: cauchy
  allowed: [none, huber, cauchy]
  level: expert
  meaning: >-
    none | huber | cauchy: the prior's tails (none: Gaussian). Heavy tails let a guess far from the
    data (the paper's mu 0.1, xi 1) stop pulling once the data fix both; a Gaussian prior of this
    weight biased the identified xi by -4..-8 %

/pivot/friction_estimator/bounds/mu_min:
  file: estimator.yaml
  type: double
  unit: N m s/rad
  default: 1.0e-05
  range: [1.0e-12, 1000000.0]
  level: expert
  meaning: >-
    the fit never finds mu below this

/pivot/friction_estimator/bounds/mu_max:
  file: estimator.yaml
  type: double
  unit: N m s/rad
  default: 1.0
  range: [1.0e-12, 1000000.0]
  level: expert
  meaning: >-
    the fit never finds mu above this

/pivot/friction_estimator/bounds/xi_min:
  file: estimator.yaml
  type: double
  unit: N
  default: 0.01
  range: [1.0e-12, 1000000000.0]
  level: expert
  meaning: >-
    the fit never finds xi below this

/pivot/friction_estimator/bounds/xi_max:
  file: estimator.yaml
  type: double
  unit: N
  default: 1000.0
  range: [1.0e-12, 1000000000.0]
  level: expert
  meaning: >-
    the fit never finds xi above this

/pivot/friction_estimator/loss/type:
  file: estimator.yaml
  type: string
  unit: ''
  default: cauchy
  allowed: [none, huber, cauchy]
  level: expert
  meaning: >-
    none | huber | cauchy

/pivot/friction_estimator/loss/scale:
  file: estimator.yaml
  type: double
  unit: rad
  default: 0.05
  range: [1.0e-06, 10.0]
  level: expert
  meaning: >-
    residuals beyond this are treated as outliers

/pivot/friction_estimator/angle_sigma:
  file: estimator.yaml
  type: double
  unit: rad
  default: 0.005
  range: [1.0e-06, 1.0]
  level: expert
  meaning: >-
    standard deviation of a measured tool angle: the tag node's error on rendered frames
    (bench/RESULTS.md, Tag angle: mean |error| 0.0006-0.001, max 0.006 rad); the finger error
    (noise/) comes on top per observation


/pivot/friction_estimator/max_iterations:
  file: estimator.yaml
  type: int
  unit: ''
  default: 50
  range: [1, 10000]
  level: expert
  meaning: >-
    Ceres iterations per fit

/pivot/friction_estimator/min_rotation:
  file: estimator.yaml
  type: double
  unit: rad
  default: 0.005
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    |observed - start| below this = the tool did not move (rejected)

/pivot/friction_estimator/stage1_slip/min_measured:
  file: estimator.yaml
  type: double
  unit: rad
  default: 0.01
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    an observation whose angle in the cruise (PivotObservation.release_angle, the camera on the
    gripper) lies further than this from its start is predicted from that angle; closer (a single
    frame's noise is ~0.003 rad), as held in the grip

/pivot/friction_estimator/stage1_slip/model_unmeasured:
  file: estimator.yaml
  type: bool
  unit: ''
  default: false
  level: expert
  meaning: >-
    true: an observation without that angle gets the slip modelled from its ramp (with
    /pivot/release/ramp_slip); from the paper's guess the fit then finds a second, slipping minimum
    at low xi and mu; false: as held

/pivot/friction_estimator/identifiability_log_sigma:
  file: estimator.yaml
  type: double
  unit: ''
  default: 1.0
  range: [1.0e-06, 100.0]
  level: expert
  meaning: >-
    a data-only sd of ln(mu), ln(xi) above this = unconstrained





/pivot/friction_estimator/limits/velocity_margin:
  file: estimator.yaml
  type: double
  unit: ''
  default: 0.5
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    refuse theta_dot_0 above (1 + margin) x the fastest (measured velocities overshoot)

/pivot/friction_estimator/limits/angle_margin:
  file: estimator.yaml
  type: double
  unit: rad
  default: 1.0
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    start and observed angles may lie this far outside the state range

/pivot/friction_estimator/limits/max_weight:
  file: estimator.yaml
  type: double
  unit: ''
  default: 100.0
  range: [1.0e-09, 1000000000000.0]
  level: expert
  meaning: >-
    weights are relative, in (0, max_weight]

/pivot/friction_estimator/observations_file:
  file: estimator.yaml
  type: string
  unit: ''
  default: ''
  level: operator
  meaning: >-
    YAML file keeping the observations across restarts; "" = none

/pivot/tag_angle/tag/family:
  file: camera.yaml
  type: string
  unit: ''
  default: tag36h11
  level: operator
  meaning: >-
    libapriltag family of the tag on the tool

/pivot/tag_angle/tag/id:
  file: camera.yaml
  type: int
  unit: ''
  default: 0
  range: [0, 1048576]
  level: operator
  meaning: >-
    only this id is measured; other tags are ignored

/pivot/tag_angle/tag/edge_size:
  file: camera.yaml
  type: double
  unit: m
  default: 0.03
  range: [0.0001, 10.0]
  level: operator
  meaning: >-
    edge of the black square (libapriltag's tag size)

/pivot/tag_angle/detector/decimation:
  file: camera.yaml
  type: double
  unit: ''
  default: 2.0
  range: [1.0, 8.0]
  level: operator
  reconfigure: true
  meaning: >-
    libapriltag quad_decimate: >1 is faster; the corners are refined at full resolution, so accuracy
    holds, but small tags are lost: 2 needs the black square >= ~30 px (the sim's is 46), use 1
    below that (bench_tag_angle)

/pivot/tag_angle/detector/threads:
  file: camera.yaml
  type: int
  unit: ''
  default: 1
  range: [1, 64]
  level: expert
  meaning: >-
    libapriltag worker threads

/pivot/tag_angle/detector/sharpening:
  file: camera.yaml
  type: double
  unit: ''
  default: 0.25
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    libapriltag decode_sharpening

/pivot/tag_angle/detector/blur:
  file: camera.yaml
  type: double
  unit: px
  default: 0.8
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    libapriltag quad_sigma for quad finding: with sensor noise it is both faster (no noise
    fragments) and more accurate (bench_tag_angle); 0 = none

/pivot/tag_angle/detector/max_hamming:
  file: camera.yaml
  type: int
  unit: ''
  default: 0
  range: [0, 2]
  level: expert
  meaning: >-
    corrected bits accepted; 0 so a partly covered tag is never decoded

/pivot/tag_angle/detector/min_decision_margin:
  file: camera.yaml
  type: double
  unit: ''
  default: 20.0
  range: [0.0, 255.0]
  level: expert
  meaning: >-
    below this decision margin a decode is doubted (blur, cover)

/pivot/tag_angle/detector/edge_margin:
  file: camera.yaml
  type: double
  unit: px
  default: 2.0
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    px the whole tag, white border included, must keep from the image edge

/pivot/tag_angle/detector/max_reprojection_error:
  file: camera.yaml
  type: double
  unit: px
  default: 0.5
  range: [0.001, 100.0]
  level: expert
  meaning: >-
    px rms of the corners for the best pose; more = not a flat square

/pivot/tag_angle/geometry/mounting_offset:
  file: camera.yaml
  type: double
  unit: rad
  default: 0.0
  range: [-6.283185307179586, 6.283185307179586]
  level: operator
  meaning: >-
    the tag's x axis from the tool's direction, about the pivot axis

/pivot/tag_angle/geometry/reference_direction:
  file: camera.yaml
  type: double[2]
  unit: ''
  default: [1.0, 0.0]
  level: operator
  meaning: >-
    (x, y) in the pivot frame where theta = 0 (design: pivot x)

/pivot/tag_angle/geometry/max_tilt:
  file: camera.yaml
  type: double
  unit: rad
  default: 0.35
  range: [0.001, 1.5707963267948966]
  level: expert
  meaning: >-
    largest angle between the tag normal and the pivot axis accepted

/pivot/tag_angle/geometry/ambiguity_tilt_margin:
  file: camera.yaml
  type: double
  unit: rad
  default: 0.02
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    pose hypotheses this close in tilt are resolved by continuity

/pivot/tag_angle/grasp/calibration_sigma:
  file: camera.yaml
  type: double
  unit: 'm'
  default: 0.001
  range: [0.0, 0.1]
  level: expert
  meaning: >-
    the camera's position error in the pivot frame (a hand-eye calibration's): a term of the
    measured r's uncertainty

/pivot/tag_angle/grasp/depth_sigma:
  file: camera.yaml
  type: double
  unit: 'm'
  default: 0.005
  range: [0.0, 0.5]
  level: expert
  meaning: >-
    the error of the tag pose's depth from the camera, which scales the tag's place along its ray: a
    term of the measured r's uncertainty

/pivot/tag_angle/grasp/min_tag_distance:
  file: camera.yaml
  type: double
  unit: 'm'
  default: 0.02
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    a tag centre closer to the pivot axis along the tool overlaps the fingers: no measurement of the
    grasp (the configured tool/radius stays, with a warning)

/pivot/tag_angle/stillness/threshold:
  file: camera.yaml
  type: double
  unit: rad
  default: 0.01
  range: [1.0e-06, 1.0]
  level: expert
  reconfigure: true
  meaning: >-
    max - min of the angle over the window for "stationary" (the sim camera's noise alone spreads
    still angles by up to ~0.003 rad)

/pivot/tag_angle/stillness/window:
  file: camera.yaml
  type: double
  unit: s
  default: 0.25
  range: [0.001, 60.0]
  level: expert
  reconfigure: true
  meaning: >-
    the window is the longer of this and min_samples frames. The executor waits it out after every
    pivot (the tool must be watched still): 0.25 s is 8 frames of the 30 Hz sim camera (it was 0.5
    s, half an observation of 0.45 s); a 15 Hz camera makes it 5 frames, 0.27 s

/pivot/tag_angle/stillness/min_samples:
  file: camera.yaml
  type: int
  unit: frames
  default: 5
  range: [2, 100000]
  level: expert
  reconfigure: true
  meaning: >-
    frames the window must hold

/pivot/tag_angle/stillness/jump_threshold:
  file: camera.yaml
  type: double
  unit: rad
  default: 0.3
  range: [1.0e-06, 3.141592653589793]
  level: expert
  reconfigure: true
  meaning: >-
    rad from a still tool's angle beyond which one frame is doubted

/pivot/tag_angle/stillness/place_jump:
  file: camera.yaml
  type: double
  unit: 'm'
  default: 0.01
  range: [0.0001, 1.0]
  level: expert
  reconfigure: true
  meaning: >-
    a tag place (along the tool) this far from the still window's median restarts the window: the
    tool moved in the fingers while its angle stayed (a regrasp)

/pivot/tag_angle/pivot_frame:
  file: camera.yaml
  type: string
  unit: ''
  default: pivot
  level: expert
  meaning: >-
    the angle's frame (z = pivot axis)

/pivot/tag_angle/tool_frame:
  file: camera.yaml
  type: string
  unit: ''
  default: tool
  level: expert
  meaning: >-
    the measured tool frame broadcast as a child of pivot_frame

/pivot/tag_angle/tag_frame:
  file: camera.yaml
  type: string
  unit: ''
  default: tool_tag
  level: expert
  meaning: >-
    the measured tag broadcast as a child of the camera's frame

/pivot/tag_angle/transform_timeout:
  file: camera.yaml
  type: double
  unit: s
  default: 0.05
  range: [0.0, 5.0]
  level: expert
  meaning: >-
    s to wait for the camera -> pivot transform at an image's stamp

/pivot/tag_angle/measure_timeout:
  file: camera.yaml
  type: double
  unit: s
  default: 5.0
  range: [0.01, 600.0]
  level: expert
  meaning: >-
    measure_angle's wait when the request says 0

/pivot/tag_angle/camera_info_timeout:
  file: camera.yaml
  type: double
  unit: s
  default: 2.0
  range: [0.1, 60.0]
  level: expert
  meaning: >-
    s without camera_info before it is reported missing

/pivot/tag_angle/max_image_pixels:
  file: camera.yaml
  type: int
  unit: px
  default: 2400000
  range: [1, 100000000]
  level: expert
  meaning: >-
    width x height above this is refused unprocessed (1920x1200 fits): one 4000x3000 frame would
    leave tens of MB in the detector's buffers

/pivot/sim_baxter/seed:
  file: sim.yaml
  type: int
  unit: ''
  default: 1
  level: expert
  meaning: >-
    every random draw (finger error, velocity error) comes from this

/pivot/sim_baxter/noise:
  file: sim.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    false: no random actuation errors (world/gripper/finger_sigma and world/arm/velocity_error_sigma
    ignored; world/gripper/finger_offset stays)

/pivot/sim_baxter/start_enabled:
  file: sim.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    a real Baxter boots disabled; the sim starts enabled for convenience

/pivot/sim_baxter/physics_rate:
  file: sim.yaml
  type: double
  unit: Hz
  default: 1000.0
  range: [500.0, 10000.0]
  level: expert
  meaning: >-
    arm, gripper and tool integration (>= 500)

/pivot/sim_baxter/publish_rate:
  file: sim.yaml
  type: double
  unit: Hz
  default: 100.0
  range: [1.0, 10000.0]
  level: expert
  meaning: >-
    /robot/joint_states, endpoint_state, gripper state, true angle, sim_tool tf
  check: at most physics_rate

/pivot/sim_baxter/state_rate:
  file: sim.yaml
  type: double
  unit: Hz
  default: 20.0
  range: [0.1, 10000.0]
  level: expert
  meaning: >-
    /robot/state and gripper properties
  check: at most publish_rate

/pivot/sim_baxter/pivot_lookup_timeout:
  file: sim.yaml
  type: double
  unit: s
  default: 10.0
  range: [0.001, 600.0]
  level: expert
  meaning: >-
    s to wait at start-up for the <side>_gripper -> pivot transform

/pivot/sim_baxter/world/tool/inertia:
  file: sim.yaml
  type: double
  unit: kg m^2
  default: 5.7248e-05
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    the true tool: I about the centre of mass

/pivot/sim_baxter/world/tool/mass:
  file: sim.yaml
  type: double
  unit: kg
  default: 0.024
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    the true tool's mass (also the weight in the arm's endpoint wrench)

/pivot/sim_baxter/world/tool/radius:
  file: sim.yaml
  type: double
  unit: m
  default: 0.084
  range: [0.0, 2.0]
  level: expert
  meaning: >-
    the true tool: pivot point to centre of mass

/pivot/sim_baxter/world/tool/d0:
  file: sim.yaml
  type: double
  unit: m
  default: 0.0189
  range: [0.0, 0.2]
  level: expert
  meaning: >-
    finger distance at first contact (zero squeeze), m; narrower fingers grip

/pivot/sim_baxter/world/tool/tag_offset:
  file: sim.yaml
  type: double
  unit: m
  default: -0.034
  range: [-1.0, 1.0]
  level: expert
  meaning: >-
    the tag centre along the tool's x from its centre of mass (negative: towards the pivot); the
    camera sees it radius + tag_offset from the pivot (0.05 m at the default r), and a regrasp
    moves it by the shift. Tag x = tool x, facing the camera

/pivot/sim_baxter/world/friction/mu:
  file: sim.yaml
  type: double
  unit: N m s/rad
  default: 0.00568
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    the true viscous coefficient

/pivot/sim_baxter/world/friction/xi:
  file: sim.yaml
  type: double
  unit: N
  default: 11.976
  range: [0.0, 10000.0]
  level: expert
  meaning: >-
    the true Coulomb x stiffness coefficient

/pivot/sim_baxter/world/friction/static:
  file: sim.yaml
  type: double
  unit: N
  default: 0.0
  range: [0.0, 10000.0]
  level: expert
  meaning: >-
    gamma of the holding torque gamma (d0 - d); 0 = equal to xi

/pivot/sim_baxter/world/coupling:
  file: sim.yaml
  type: string
  unit: ''
  default: rigid_body
  allowed: [rigid_body, eq7]
  level: expert
  meaning: >-
    How the pivot point's acceleration a_P drives the tool: J (theta_dd + psi_dd) = tau - c (r_hat x
    a_P)_z, J = I + m r^2 the tool's inertia about the pivot, psi the gripper's angle about the
    pivot axis. rigid_body: c = m r, a rigid body pinned at the pivot (angular momentum about the
    pivot): an instantaneous stop gives omega = (m r / J) v.r_perp + gripper rotation; eq7:        c
    = J / r, an instantaneous stop gives exactly the paper's Eq. 7, omega = v.r_perp / r + gripper
    rotation (larger than rigid_body's when I > 0).

/pivot/sim_baxter/world/gripper/finger_offset:
  file: sim.yaml
  type: double
  unit: m
  default: 0.0
  range: [-0.01, 0.01]
  level: expert
  meaning: >-
    added to every commanded finger distance: the systematic error that Sec. III-D of the paper
    absorbs into xi (the robot still reports the commanded position).

/pivot/sim_baxter/world/gripper/pad_stiffness:
  file: sim.yaml
  type: double
  unit: N/m
  default: 10000.0
  range: [1.0, 10000000.0]
  level: expert
  meaning: >-
    the compliant pads' squeeze stiffness: the gripper state's force is pad_stiffness (d0 - true
    finger separation), 0 until the fingers reach the tool (analytic world; the MuJoCo world reports
    its contact force). Rubber-like pads in series with the fingers' flex; the fingers stay position
    servoed

/pivot/sim_baxter/world/gripper/full_scale_force:
  file: sim.yaml
  type: double
  unit: N
  default: 35.0
  range: [0.1, 1000.0]
  level: expert
  meaning: >-
    the grip force the gripper state reports as 100 % (EndEffectorState.force saturates there):
    Baxter's electric gripper's grip force

/pivot/sim_baxter/world/gripper/finger_sigma:
  file: sim.yaml
  type: double
  unit: m
  default: 0.0001
  range: [0.0, 0.01]
  level: expert
  meaning: >-
    finger-distance error per go (repeatability). The paper quotes the gripper's accuracy as ~0.5
    mm, yet all its one-step outcomes for 0.52 rad landed within 0.097 rad (Fig. 6): with a random
    0.5 mm per command no action on its grid does better than ~70 % (docs/model.md, "Finger error"),
    so its command-to-command error must be far smaller; a systematic error is finger_offset. 0.1 mm
    here; the bench also runs 0.5 mm as a stress case.

/pivot/sim_baxter/world/gripper/closed_distance:
  file: sim.yaml
  type: double
  unit: m
  default: 0.016
  range: [0.0, 0.2]
  level: expert
  meaning: >-
    the true finger separation at 0 % (config/robot.yaml's gripper/closed_distance is the robot's
    belief). The fingers are at closed_distance + position * metres_per_percent + finger_offset +
    the per-go error.

/pivot/sim_baxter/world/arm/velocity_error_sigma:
  file: sim.yaml
  type: double
  unit: ''
  default: 0.02
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    std of the velocity-mode scale error, drawn once per velocity session

/pivot/sim_baxter/world/arm/max_acceleration:
  file: sim.yaml
  type: double[7]
  unit: rad/s^2
  default: [20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0]
  level: expert
  meaning: >-
    s0 s1 e0 e1 w0 w1 w2 (both arms). Finite, so the arm decelerates as a real one does: the URDF's
    effort limits over the inertia each joint moves (config/robot.yaml joint_acceleration_limits,
    same numbers; bench_envelope prints the budget). A stop hands the pivot's velocity to the tool
    only if the arm stops much faster than friction slows the tool (xi (d0 - d) / J is up to ~95
    rad/s^2 at d = 17.1 mm): w1's 245 rad/s^2 stops it from 4 rad/s in ~16 ms; the envelope's
    max_stop_time (config/robot.yaml) bounds the rest.

/pivot/sim_baxter/world/arm/joint_damping:
  file: sim.yaml
  type: double
  unit: N m s/rad
  default: 0.7
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    every joint's viscous damping in TORQUE_MODE (the URDF's <dynamics damping="0.7"> on every arm
    joint of Baxter's URDF). Position and velocity modes are servoed and feel none.

/pivot/sim_baxter/world/physics:
  file: sim.yaml
  type: string
  unit: ''
  default: analytic
  allowed: [analytic, mujoco]
  level: expert
  meaning: >-
    Which physics runs the world (docs/sim_baxter.md, "Two worlds"): analytic: the tool turns by the
    release model's own equations (Eq. 4 friction from world/friction below, world/coupling): fast,
    and what most tests use; mujoco:   MuJoCo's rigid-body physics (world/mujoco below): the arms
    from /robot_description, the tool a free body between two finger pads, its friction MuJoCo's
    contact friction; world/friction and world/coupling are not used.

/pivot/sim_baxter/world/mujoco/timestep:
  file: sim.yaml
  type: double
  unit: s
  default: 0.0005
  range: [1.0e-05, 0.01]
  level: expert
  meaning: >-
    each 1 kHz physics step runs 2 MuJoCo steps

/pivot/sim_baxter/world/mujoco/noslip_iterations:
  file: sim.yaml
  type: int
  unit: ''
  default: 3
  range: [0, 1000]
  level: expert
  meaning: >-
    NoSlip sweeps: friction without the soft model's slow slip (MuJoCo: 1-3)

/pivot/sim_baxter/world/mujoco/pad/shape:
  file: sim.yaml
  type: string
  unit: ''
  default: sphere
  allowed: [sphere, box]
  level: expert
  meaning: >-
    sphere | box (a flat square pad, 2 mm thick)

/pivot/sim_baxter/world/mujoco/pad/size:
  file: sim.yaml
  type: double
  unit: m
  default: 0.004
  range: [0.0001, 0.05]
  level: expert
  meaning: >-
    sphere radius or the box's half-edge

/pivot/sim_baxter/world/mujoco/pad/mass:
  file: sim.yaml
  type: double
  unit: kg
  default: 0.1
  range: [0.001, 10.0]
  level: expert
  meaning: >-
    each finger's moving mass on its slide

/pivot/sim_baxter/world/mujoco/finger/stiffness:
  file: sim.yaml
  type: double
  unit: N/m
  default: 33000.0
  range: [1.0, 10000000.0]
  level: expert
  meaning: >-
    each finger's position servo (a stiff lead-screw drive)

/pivot/sim_baxter/world/mujoco/finger/damping_ratio:
  file: sim.yaml
  type: double
  unit: ''
  default: 0.8
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    of that servo with the finger's mass

/pivot/sim_baxter/world/mujoco/finger/force_limit:
  file: sim.yaml
  type: double
  unit: N
  default: 35.0
  range: [0.0, 10000.0]
  level: expert
  meaning: >-
    each finger's force clamp (the electric gripper's grip force)

/pivot/sim_baxter/world/mujoco/contact/sliding_friction:
  file: sim.yaml
  type: double
  unit: ''
  default: 1.0
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    Coulomb coefficient, rubber-like pad on the tool

/pivot/sim_baxter/world/mujoco/contact/torsional_friction:
  file: sim.yaml
  type: double
  unit: m
  default: 0.0005
  range: [0.0, 0.1]
  level: expert
  meaning: >-
    torque per normal force: (2/3) mu a for a ~0.75 mm contact patch

/pivot/sim_baxter/world/mujoco/contact/timeconst:
  file: sim.yaml
  type: double
  unit: s
  default: 0.001
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    solref of the normal direction (critically damped)

/pivot/sim_baxter/world/mujoco/contact/friction_timeconst:
  file: sim.yaml
  type: double
  unit: s
  default: 0.001
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    solreffriction (elliptic cones only)

/pivot/sim_baxter/world/mujoco/contact/solimp:
  file: sim.yaml
  type: double[3]
  unit: ''
  default: [0.95, 0.99, 0.001]
  level: expert
  meaning: >-
    impedance d0, d_width, width (m)

/pivot/sim_baxter/world/mujoco/arm/armature:
  file: sim.yaml
  type: double
  unit: kg m^2
  default: 0.1
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    each arm joint's reflected rotor inertia

/pivot/sim_baxter/world/mujoco/arm/bandwidth:
  file: sim.yaml
  type: double
  unit: Hz
  default: 20.0
  range: [0.1, 200.0]
  level: expert
  meaning: >-
    the joints' tracking servo (critically damped, gravity compensated)

/pivot/sim_baxter/world/mujoco/tool/length:
  file: sim.yaml
  type: double
  unit: m
  default: 0.25
  range: [0.001, 5.0]
  level: expert
  meaning: >-
    along the tool's x, centred on its centre of mass

/pivot/sim_baxter/world/mujoco/tool/width:
  file: sim.yaml
  type: double
  unit: m
  default: 0.02
  range: [0.0001, 1.0]
  level: expert
  meaning: >-
    along its y; its thickness along the pivot axis is tool/d0

/pivot/sim_baxter/tool_start_angle:
  file: sim.yaml
  type: double
  unit: rad
  default: 0.0
  range: [-3.141592653589793, 3.141592653589793]
  level: expert
  meaning: >-
    the tool's angle at start-up

/pivot/sim_baxter/arm/command_timeout:
  file: sim.yaml
  type: double
  unit: s
  default: 0.2
  range: [0.001, 1000.0]
  level: expert
  meaning: >-
    Baxter's default (settable on /robot/limb/<side>/joint_command_timeout)

/pivot/sim_baxter/arm/speed_ratio:
  file: sim.yaml
  type: double
  unit: ''
  default: 0.3
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    position-mode speed ratio, Baxter's default

/pivot/sim_baxter/arm/position_acceleration:
  file: sim.yaml
  type: double
  unit: rad/s^2
  default: 4.0
  range: [0.001, 10000.0]
  level: expert
  meaning: >-
    rad/s^2 of position mode's smoothed motion (raw position mode, velocity mode and stops use
    world/arm/max_acceleration)

/pivot/sim_baxter/arm/gravity_suppress_window:
  file: sim.yaml
  type: double
  unit: s
  default: 0.2
  range: [0.001, 10.0]
  level: expert
  meaning: >-
    s one /robot/limb/<side>/suppress_gravity_compensation message switches the torque mode's
    gravity compensation off: Rethink asks for the messages at more than 5 Hz, so one lasts 1/5 Hz.

/pivot/sim_baxter/arm/start_positions/left:
  file: sim.yaml
  type: double[7]
  unit: rad
  default: [0.8955, 0.6469, -0.999, 2.1906, 0.8369, -0.7067, -0.0022]
  level: expert
  meaning: >-
    the left arm's joint angles at start-up, chain order (pivot_demo.launch starts it at
    /pivot/start_pose)

/pivot/sim_baxter/arm/start_positions/right:
  file: sim.yaml
  type: double[7]
  unit: rad
  default: [-0.8955, 0.6469, 0.999, 2.1906, -0.8369, -0.7067, 0.0022]
  level: expert
  meaning: >-
    the right arm's joint angles at start-up

/pivot/sim_baxter/gripper/hardware_id:
  file: sim.yaml
  type: int
  unit: ''
  default: 65538
  range: [0, 4294967295]
  level: expert
  meaning: >-
    electric gripper id (commands with another id are ignored)

/pivot/sim_baxter/gripper/max_speed:
  file: sim.yaml
  type: double
  unit: '%/s'
  default: 200.0
  range: [0.001, 1000000.0]
  level: expert
  meaning: >-
    %/s at configure velocity 100 (baxter_interface's default 50 gives 100 %/s)

/pivot/sim_baxter/gripper/latency:
  file: sim.yaml
  type: double
  unit: s
  default: 0.05
  range: [0.0, 10.0]
  level: expert
  meaning: >-
    s from a command to the start of finger motion

/pivot/sim_baxter/gripper/calibration_time:
  file: sim.yaml
  type: double
  unit: s
  default: 1.0
  range: [0.0, 60.0]
  level: expert
  meaning: >-
    a calibration lasts this long

/pivot/sim_baxter/gripper/start_calibrated:
  file: sim.yaml
  type: bool
  unit: ''
  default: false
  level: expert
  meaning: >-
    as on the robot: calibrate first

/pivot/sim_baxter/gripper/start_position:
  file: sim.yaml
  type: double
  unit: '%'
  default: 0.0
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    closed on the tool

/pivot/sim_baxter/head/max_velocity:
  file: sim.yaml
  type: double
  unit: rad/s
  default: 2.0
  range: [0.001, 100.0]
  level: expert
  meaning: >-
    Baxter's head pan (HeadPanCommand's speed_ratio is a fraction of max_velocity). Rethink
    documents neither number; these are a choice, not a measurement: 2 rad/s sweeps the +-1.3963 rad
    range (the URDF's head_pan limits, which the sim takes from /robot_description) in 1.4 s at
    ratio 1. rad/s

/pivot/sim_baxter/head/max_acceleration:
  file: sim.yaml
  type: double
  unit: rad/s^2
  default: 8.0
  range: [0.001, 10000.0]
  level: expert
  meaning: >-
    the head pan's acceleration

/pivot/sim_baxter/head/nod_duration:
  file: sim.yaml
  type: double
  unit: s
  default: 1.0
  range: [0.001, 60.0]
  level: expert
  meaning: >-
    s one nod (command_head_nod) lasts; HeadState.isNodding meanwhile

/pivot/sim_baxter/camera/rate:
  file: sim.yaml
  type: double
  unit: Hz
  default: 30.0
  range: [0.1, 200.0]
  level: expert
  meaning: >-
    frames per second

/pivot/sim_baxter/camera/frame:
  file: sim.yaml
  type: string
  unit: ''
  default: pivot_camera
  level: expert
  meaning: >-
    optical frame (z forward, x right, y down), child of <side>_gripper

/pivot/sim_baxter/camera/width:
  file: sim.yaml
  type: int
  unit: px
  default: 960
  range: [1, 8192]
  level: expert
  meaning: >-
    image width (Kinect 2 qHD stream, as in the paper)

/pivot/sim_baxter/camera/height:
  file: sim.yaml
  type: int
  unit: px
  default: 540
  range: [1, 8192]
  level: expert
  meaning: >-
    image height

/pivot/sim_baxter/camera/fx:
  file: sim.yaml
  type: double
  unit: px
  default: 530.0
  range: [1.0, 100000.0]
  level: expert
  meaning: >-
    focal length x

/pivot/sim_baxter/camera/fy:
  file: sim.yaml
  type: double
  unit: px
  default: 530.0
  range: [1.0, 100000.0]
  level: expert
  meaning: >-
    focal length y

/pivot/sim_baxter/camera/cx:
  file: sim.yaml
  type: double
  unit: px
  default: 479.5
  range: [-100000.0, 100000.0]
  level: expert
  meaning: >-
    principal point x

/pivot/sim_baxter/camera/cy:
  file: sim.yaml
  type: double
  unit: px
  default: 269.5
  range: [-100000.0, 100000.0]
  level: expert
  meaning: >-
    principal point y

/pivot/sim_baxter/camera/position:
  file: sim.yaml
  type: double[3]
  unit: m
  default: [0.0, 0.35, -0.015]
  level: expert
  meaning: >-
    Pose in <side>_gripper: 0.35 m along the finger-closing axis from the pivot, looking back along
    it at the tag (camera x = pivot x, camera z = -pivot z). Rides with the gripper.

/pivot/sim_baxter/camera/orientation:
  file: sim.yaml
  type: double[4]
  unit: ''
  default: [0.5, -0.5, 0.5, 0.5]
  level: expert
  meaning: >-
    quaternion x y z w

/pivot/sim_baxter/camera/background:
  file: sim.yaml
  type: int
  unit: grey level
  default: 128
  range: [0, 255]
  level: expert
  meaning: >-
    grey level behind the tag

/pivot/sim_baxter/camera/noise_sigma:
  file: sim.yaml
  type: double
  unit: grey level
  default: 2.0
  range: [0.0, 100.0]
  level: expert
  meaning: >-
    grey levels of Gaussian pixel noise (0 = none)

/pivot/sim_baxter/camera/motion_blur:
  file: sim.yaml
  type: bool
  unit: ''
  default: true
  level: expert
  meaning: >-
    average sub-frames over the exposure while the tool turns

/pivot/sim_baxter/camera/exposure:
  file: sim.yaml
  type: double
  unit: s
  default: 0.01
  range: [0.0, 1.0]
  level: expert
  meaning: >-
    exposure time (motion blur)

/pivot/sim_baxter/tag/family:
  file: sim.yaml
  type: string
  unit: ''
  default: tag36h11
  level: expert
  meaning: >-
    libapriltag family of the rendered tag

/pivot/sim_baxter/tag/id:
  file: sim.yaml
  type: int
  unit: ''
  default: 0
  level: expert
  meaning: >-
    the rendered tag's id

/pivot/sim_baxter/tag/edge_size:
  file: sim.yaml
  type: double
  unit: m
  default: 0.03
  range: [0.0001, 1.0]
  level: expert
  meaning: >-
    the black square

/pivot/pivot_markers/rate:
  file: markers.yaml
  type: double
  unit: Hz
  default: 10.0
  range: [0.1, 100.0]
  level: expert
  meaning: >-
    Hz of /pivot/markers

/pivot/pivot_markers/true_angle_timeout:
  file: markers.yaml
  type: double
  unit: s
  default: 1.0
  range: [0.01, 60.0]
  level: expert
  meaning: >-
    s without /pivot/sim/true_angle before the true tool's marker is removed
