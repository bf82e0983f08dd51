# The simulated Baxter's world and robot: private parameters of the node `sim_baxter`
# (launch/sim_baxter.launch), read only by it (through a ParamReader: an unknown key stops it at
# start-up). `world/` is the truth; the other nodes' beliefs (config/tool.yaml, config/robot.yaml,
# config/planner.yaml) may differ from it. Of the shared /pivot parameters the simulator reads only
# the side, the frames and the gripper's position mapping (gripper/metres_per_percent: what the
# robot reports as its position). SI units.
seed: 1                       # every random draw (finger error, velocity error) comes from this
noise: true                   # false: no random actuation errors (world/gripper/finger_sigma and
                              # world/arm/velocity_error_sigma ignored; world/gripper/finger_offset stays)
start_enabled: true           # a real Baxter boots disabled; the sim starts enabled for convenience
physics_rate: 1000.0          # Hz, arm, gripper and tool integration (>= 500)
publish_rate: 100.0           # Hz, /robot/joint_states, endpoint_state, gripper state, true angle, sim_tool tf
state_rate: 20.0              # Hz, /robot/state and gripper properties
pivot_lookup_timeout: 10.0    # s to wait at start-up for the <side>_gripper -> pivot transform

world:
  # Which physics runs the world (docs/sim_baxter.md, "Two worlds"):
  #   analytic: the tool turns by the release model's own equations (Eq. 4 friction from
  #             world/friction below, world/coupling): fast, and what most tests use;
  #   mujoco:   MuJoCo's rigid-body physics (world/mujoco below): the arms from /robot_description,
  #             the tool a free body between two finger pads, its friction MuJoCo's contact
  #             friction; world/friction and world/coupling are not used.
  physics: analytic
  # The MuJoCo world's physical settings. Fixed from the physics and MuJoCo's documentation before
  # any end-to-end run, never tuned to fit the planner's model: docs/sim_baxter.md gives each reason.
  mujoco:
    timestep: 0.0005            # s; each 1 kHz physics step runs 2 MuJoCo steps
    noslip_iterations: 3        # NoSlip sweeps: friction without the soft model's slow slip (MuJoCo: 1-3)
    pad:
      shape: sphere             # sphere | box (a flat square pad, 2 mm thick)
      size: 0.004               # m, sphere radius or the box's half-edge
      mass: 0.1                 # kg, each finger's moving mass on its slide
    finger:
      stiffness: 33000.0        # N/m, each finger's position servo (a stiff lead-screw drive)
      damping_ratio: 0.8        # of that servo with the finger's mass
      force_limit: 35.0         # N, each finger's force clamp (the electric gripper's grip force)
    contact:
      sliding_friction: 1.0     # Coulomb coefficient, rubber-like pad on the tool
      torsional_friction: 0.0005  # m, torque per normal force: (2/3) mu a for a ~0.75 mm contact patch
      timeconst: 0.001          # s, solref of the normal direction (critically damped)
      friction_timeconst: 0.001 # s, solreffriction (elliptic cones only)
      solimp: [0.95, 0.99, 0.001]  # impedance d0, d_width, width (m)
    arm:
      armature: 0.1             # kg m^2, each arm joint's reflected rotor inertia
      bandwidth: 20.0           # Hz, the joints' tracking servo (critically damped, gravity compensated)
    tool:
      length: 0.25              # m along the tool's x, centred on its centre of mass
      width: 0.02               # m along its y; its thickness along the pivot axis is tool/d0
  # The true tool. Default: the paper's Table I, the numbers config/tool.yaml gives the other nodes.
  tool:
    inertia: 0.000057248      # I about the centre of mass, kg m^2
    mass: 0.024               # m, kg (also the weight in the arm's endpoint wrench)
    radius: 0.084             # r, pivot point to centre of mass, m
    d0: 0.0189                # finger distance at first contact (zero squeeze), m; narrower fingers grip
    # m, the tag centre along the tool's x from its centre of mass (negative: towards the pivot).
    # The tag is fixed on the tool, so the camera sees it radius + tag_offset from the pivot (0.05 m
    # at the default r) and a regrasp (/pivot/sim/regrasp) moves it by the shift.
    tag_offset: -0.034
  # The tool's true friction (the paper's values); the estimator must find these.
  friction:
    mu: 0.00568               # N m s / rad
    xi: 11.976                # N
    static: 0.0               # gamma of the holding torque gamma (d0 - d); 0 = equal to xi
  # How the pivot point's acceleration a_P drives the tool: J (theta_dd + psi_dd) = tau - c (r_hat x a_P)_z,
  # J = I + m r^2 the tool's inertia about the pivot, psi the gripper's angle about the pivot axis.
  #   rigid_body: c = m r, a rigid body pinned at the pivot (angular momentum about the pivot): an
  #               instantaneous stop gives omega = (m r / J) v.r_perp + gripper rotation;
  #   eq7:        c = J / r, an instantaneous stop gives exactly the paper's Eq. 7,
  #               omega = v.r_perp / r + gripper rotation (larger than rigid_body's when I > 0).
  coupling: rigid_body
  gripper:
    # m, added to every commanded finger distance: the systematic error that Sec. III-D of the
    # paper absorbs into xi (the robot still reports the commanded position).
    finger_offset: 0.0
    # m, finger-distance error per go (repeatability). The paper quotes the gripper's accuracy as
    # ~0.5 mm, yet all its one-step outcomes for 0.52 rad landed within 0.097 rad (Fig. 6): with a
    # random 0.5 mm per command no action on its grid does better than ~70 % (docs/model.md, "Finger
    # error"), so its command-to-command error must be far smaller; a systematic error is
    # finger_offset. 0.1 mm here; the bench also runs 0.5 mm as a stress case.
    finger_sigma: 0.0001
    # m, the true finger separation at 0 % (config/robot.yaml's gripper/closed_distance is the
    # robot's belief). The fingers are at closed_distance + position * metres_per_percent
    # + finger_offset + the per-go error.
    closed_distance: 0.016
    # N/m, the compliant pads' squeeze stiffness: the gripper's force (EndEffectorState.force) is
    # pad_stiffness (d0 - true finger separation), 0 until the fingers reach the tool. The fingers
    # are position servoed: the force never moves them. A rubber-like pad (E ~2 MPa) pressed over
    # ~5 x 10 mm through ~3 mm is ~30 kN/m; two in series with the fingers' own flex, ~10 kN/m.
    # Then the closed grip (2.9 mm squeeze) presses 29 N, inside full scale, and pivoting's grips
    # (17.1-18.7 mm) 2-18 N. An order of magnitude, not a measurement.
    pad_stiffness: 10000.0
    # N that EndEffectorState.force reports as 100 % (it saturates there): Baxter's electric
    # gripper's grip force, the 35 N world/mujoco/finger/force_limit also takes.
    full_scale_force: 35.0
  arm:
    velocity_error_sigma: 0.02  # std of the velocity-mode scale error, drawn once per velocity session
    # rad/s^2, s0 s1 e0 e1 w0 w1 w2 (both arms). Finite, so the arm decelerates as a real one does:
    # the URDF's effort limits over the inertia each joint moves (config/robot.yaml
    # joint_acceleration_limits, same numbers; bench_envelope prints the budget). A stop hands the
    # pivot's velocity to the tool only if the arm stops much faster than friction slows the tool
    # (xi (d0 - d) / J is up to ~95 rad/s^2 at d = 17.1 mm): w1's 245 rad/s^2 stops it from 4 rad/s
    # in ~16 ms; the envelope's max_stop_time (config/robot.yaml) bounds the rest.
    max_acceleration: [20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0]
    # N m s/rad, every joint's viscous damping in TORQUE_MODE (the URDF's <dynamics damping="0.7">
    # on every arm joint of Baxter's URDF). Position and velocity modes are servoed and feel none.
    joint_damping: 0.7

tool_start_angle: 0.0         # rad

arm:
  command_timeout: 0.2        # s, Baxter's default (settable on /robot/limb/<side>/joint_command_timeout)
  speed_ratio: 0.3            # position-mode speed ratio, Baxter's default
  position_acceleration: 4.0  # rad/s^2 of position mode's smoothed motion (raw position mode, velocity
                              # mode and stops use world/arm/max_acceleration)
  # s one /robot/limb/<side>/suppress_gravity_compensation message switches the torque mode's
  # gravity compensation off: Rethink asks for the messages at more than 5 Hz, so one lasts 1/5 Hz.
  gravity_suppress_window: 0.2
  # Start joint angles: gripper approach axis along base x, pivot axis vertical (the tool turns in
  # the horizontal plane), pivot point at about (0.75, +-0.35, 0.15) m.
  start_positions:
    left: [0.8955, 0.6469, -0.9990, 2.1906, 0.8369, -0.7067, -0.0022]
    right: [-0.8955, 0.6469, 0.9990, 2.1906, -0.8369, -0.7067, 0.0022]

gripper:
  hardware_id: 65538          # electric gripper id (commands with another id are ignored)
  max_speed: 200.0            # %/s at configure velocity 100 (baxter_interface's default 50 gives 100 %/s)
  latency: 0.05               # s from a command to the start of finger motion
  calibration_time: 1.0       # s
  start_calibrated: false     # as on the robot: calibrate first
  start_position: 0.0         # %, closed on the tool

head:
  # Baxter's head pan (HeadPanCommand's speed_ratio is a fraction of max_velocity). Rethink documents
  # neither number; these are a choice, not a measurement: 2 rad/s sweeps the +-1.3963 rad range
  # (the URDF's head_pan limits, which the sim takes from /robot_description) in 1.4 s at ratio 1.
  max_velocity: 2.0           # rad/s
  max_acceleration: 8.0       # rad/s^2
  nod_duration: 1.0           # s one nod (command_head_nod) lasts; HeadState.isNodding meanwhile

camera:
  rate: 30.0                  # Hz
  frame: pivot_camera         # optical frame (z forward, x right, y down), child of <side>_gripper
  width: 960                  # Kinect 2 qHD stream, as in the paper
  height: 540
  fx: 530.0
  fy: 530.0
  cx: 479.5
  cy: 269.5
  # Pose in <side>_gripper: 0.35 m along the finger-closing axis from the pivot, looking back along
  # it at the tag (camera x = pivot x, camera z = -pivot z). Rides with the gripper.
  position: [0.0, 0.35, -0.015]
  orientation: [0.5, -0.5, 0.5, 0.5]   # quaternion x y z w
  background: 128             # grey level behind the tag
  noise_sigma: 2.0            # grey levels of Gaussian pixel noise (0 = none)
  motion_blur: true           # average sub-frames over the exposure while the tool turns
  exposure: 0.01              # s
tag:
  family: tag36h11
  id: 0
  edge_size: 0.03             # m, the black square; its place on the tool is world/tool/tag_offset
                              # (tag x = tool x, facing the camera)
