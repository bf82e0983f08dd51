# The robot side shared by the simulated Baxter, the executor and the planner (loaded into /pivot).
# Electric gripper, extended_narrow fingers: each percent of Baxter's gripper position widens the
# finger separation by 0.4167 mm (2 x 0.020833 m stroke over 100 %). closed_distance is the
# separation at 0 %: 16 mm (the inner-face gap of extended_narrow slot 2, paddle tips), so the
# paper's working range d = 17.1 .. 18.7 mm lies at 2.6 .. 6.5 %, and d0 = 18.9 mm at 7.0 %.
#   d = closed_distance + percent * metres_per_percent
gripper:
  closed_distance: 0.016      # m at position 0 %
  metres_per_percent: 0.0004167
  latency: 0.05               # s from a command to the fingers moving
  speed: 0.0833               # m/s of finger separation at the executor's gripper/configure_velocity
                              # (200 %/s x 0.4167 mm/%)
  grip_percent: 0.0           # % position that grips the tool firmly in stage 1 (fingers stop on it)
base_frame: base              # root of /robot_description
pivot_frame: pivot            # fixed to <side>_gripper at the finger contact point (launch/pivot_frames.launch)

# The executor's start pose (the planner computes the velocity envelope from it too), chain order
# s0 s1 e0 e1 w0 w1 w2 (rad): the pivot axis (finger-closing axis) vertical, so the tool turns in the
# horizontal plane, and parallel to the wrist pitch w1, whose turn both swings the pivot point along
# r_perp and turns the gripper about the pivot axis (a wrist flick, with a share r / (r + lever) of
# theta_dot_0 from the gripper's turn); the gripper points 45 degrees outward, pivot point at
# (0.80, +-0.27, 0.22) m. Over the whole stage-1 motion the joint limits allow theta_dot_0 = 17 rad/s
# at any tool angle 0 .. 0.9 rad (found by a search over poses; see docs/executor.md, "Start pose").
start_pose:
  left: [0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0]
  right: [-0.7138, 0.5059, 1.4892, 1.7169, -0.5119, 0.5462, 0.0]

# Joint acceleration limits, rad/s^2, chain order s0 s1 e0 e1 w0 w1 w2: what each joint can do at
# the executor's start pose with the gripper and the paper's tool, (effort - |gravity torque|) / M_ii
# from the URDF's effort limits and inertials (kinematics/arm_dynamics.h; bench_envelope prints the
# budget: s0 22.1, s1 64.3, e0 31.0, e1 54.5, w0 450.7, w1 247.3, w2 17164), rounded down to 5.
# w2 is capped at w0's 450: it moves only the gripper about its own axis (0.0009 kg m^2), where the
# motor's own rotor inertia, absent from the URDF, is what really limits it. The motors' reflected
# rotor inertias would lower every value: these are upper bounds, not guarantees. The simulator's
# arm/max_acceleration (config/sim.yaml) should be these numbers.
joint_acceleration_limits: [20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0]

# The velocity envelope (kinematics/velocity_envelope.h): the largest theta_dot_0 the arm delivers
# from the start pose, per tool angle and direction, for the configured tool. Read by the planner
# (it plans within it) and the executor (it checks plans against it and drives stage 1 by the same
# law) through ros/envelope_params.h. bench_envelope prints the table.
envelope:
  enabled: true
  law: eq7                    # eq7: only Eq. 7 and the pivot plane are prescribed, the joints share the
                              # motion by their velocity limits (a wrist flick with w1 at any tool angle);
                              # fixed_twist: the pivot point along r_perp, rotation_fraction of it turning
  rotation_fraction: 0.15     # fixed_twist only
  damping: 0.005              # damped least squares lambda
  horizon: 0.1                # s: no joint may reach a position limit within it
  cruise_time: 0.05           # s at full speed before the stop. The executor
                              # cruises longer only when the fingers, which start to move a latency after
                              # the release command, would otherwise open before the cruise: (d0 - d*)/speed
                              # + one command period, 0.032 s at 17.1 mm, within these 0.05 s
  max_distance: 0.4           # m of pivot-point travel in front of the start pose
  max_grip_torque: 0.028      # N m the closed grip may pass to the tool while stage 1 accelerates it: the
                              # executor's 8 m/s^2 and 30 rad/s^2 for the paper tool, (J/r) a + J alpha
  max_stop_time: 0.05         # s the stage-2 stop may take at joint_acceleration_limits. The release model
                              # (config/tool.yaml release/*) predicts what friction takes from the tool
                              # meanwhile, so the bound only keeps slow joints (s0 from 1.5 rad/s in 0.075 s)
                              # from carrying stage 1: it weights each joint by the speed it can stop from in
                              # this time. w1 alone stops from its 4 rad/s in 0.016 s.
  max_velocity: 40.0          # rad/s, the search's cap
  margin: 0.03                # fraction of every limit the planner and executor keep in hand: stage 1
                              # starts from where the arm really is, a hair off the start pose, and a plan
                              # at the model's exact limit can then be undeliverable (w1 binds)
  travel_margin: 0.1          # fraction of max_distance the table keeps in hand (the executor checks the real
                              # motion at the full max_distance): a downward plan below a travel-bound limit
                              # travelled 0.427 m from the arm's real pose, 0.4015 m with 3 % in hand
  angles: {min: 0.0, step: 0.05}   # rad, up to the planner's grid's /pivot/grid/states/max (config/tool.yaml)
  # tip (<side>_gripper) -> pivot frame, as launch/pivot_frames.launch's defaults publish it
  pivot_offset:
    position: [0.0, 0.0, -0.015]
    orientation: [-0.5, -0.5, -0.5, 0.5]     # x y z w

