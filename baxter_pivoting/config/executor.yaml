# The executor (private parameters of node /pivot/executor; launch/executor.launch).
# Shared settings come from /pivot: side, tool/* (config/tool.yaml), the start pose, the gripper's
# mapping and timing, and frames (config/robot.yaml).
# config/schema.yaml defines every key (type, unit, range, meaning); this file holds the defaults,
# and the test param_schema checks that they agree. Every key is required, and the node refuses at
# start-up a private key it does not read (test/ros/executor_node_params.test checks both ways).
default_tolerance: 0.1        # rad, when a goal's tolerance is 0 (the paper's delta)
default_max_attempts: 8       # when a goal's max_attempts is 0 (the paper's Fig. 9 needed 8)
limits:                       # goals outside these are rejected with the reason
  min_target: 0.0             # rad; the highest target is the planner's grid's (/pivot/grid/states/max)
  max_tolerance: 0.5          # rad
  max_attempts: 50
start_pose_tolerance: 0.01    # rad per joint: arrived
position_speed_ratio: 0.6     # /robot/limb/<side>/set_speed_ratio for the return to the start pose
moves_in_velocity_mode: false # the return to the start pose and the moves onto a target pose: streamed as
                              # position-mode targets like baxter_interface (false; the arm trails them and
                              # settles after the trajectory ends), or in velocity mode like a reach's approach,
                              # the trajectory's velocity plus a bounded pull to its position (true)
reset:                        # the return to the start pose: a smooth joint trajectory streamed as
                              # position-mode targets at 100 Hz (like baxter_interface)
  max_velocity: 0.6           # rad/s per shoulder and elbow joint (s0 s1 e0 e1)
  max_wrist_velocity: 0.6     # rad/s per wrist joint (w0 w1 w2); as reach/max_wrist_velocity
  max_acceleration: 1.5       # rad/s^2 per joint: gentle, the tool is held by friction only
reach:                        # a goal with a target pose: the joint move to the point where stage 1
                              # starts, so that stage 1 ends at the pose (execution/reach_motion.h);
                              # streamed like reset/*, within timeouts/reset
  max_velocity: 0.85          # rad/s per shoulder and elbow joint (s0 s1 e0 e1): below position mode's cap
                              # for them (position_speed_ratio x their 1.5 rad/s = 0.9)
  max_wrist_velocity: 2.0     # rad/s per wrist joint (w0 w1 w2): below their cap, 0.6 x 4 = 2.4. A reach's
                              # approach winds w1 back by stage 1's own travel (~0.35 rad), often the
                              # largest joint change of the approach
  max_acceleration: 3.5       # rad/s^2 per joint, below the simulated position mode's 4. The tool is held
                              # by friction only: the reach checks the torque the grip passes to it on the
                              # way (J alpha + m r (a - g) . r_perp) against envelope/max_grip_torque and
                              # slows the approach where it would exceed it (at these limits it needs at
                              # most ~0.01 of the 0.028 N m over the bench's 20 poses)
  max_blend: 1.0              # of stage 1's ramp the approach may overlap (0 .. 1): the approach does not
                              # stop at the via point, stage 1's ramp starts while it still decelerates
                              # (velocity mode, the two velocities added) where the grip torque, the joints'
                              # accelerations, velocities and ranges allow (reach_motion.h); 0: the arm
                              # stops at the via point and settles there first (position mode)
  position_tolerance: 0.01    # m: the gripper ended at the pose (a goal ending farther aborts)
  orientation_tolerance: 0.05 # rad
  correct_position: 0.002     # m: after the pivot, a larger error is corrected by a last joint move to
                              # the pose (the stop overshoots where the arm brakes slower than its model)
  correct_orientation: 0.01   # rad, likewise
command_rate: 800.0           # Hz of velocity commands in stages 1-2 (Baxter's SDK: 100 by default,
                              # reliable up to 800). Each command is a velocity step the joints take
                              # at their acceleration limit: at 200 Hz those jolts let the gripped tool
                              # slip back ~0.013 rad during the ramp (simulator), at 800 Hz ~0.001
kinematics:                   # stage 1 follows the envelope's law and limits (config/robot.yaml envelope/*)
  min_twist_scale: 0.85       # below this fraction of the twist the joint limits bind: abort (above it the
                              # observation reports the velocity actually delivered)
stage1:                       # its law, cruise and room are the envelope's (config/robot.yaml envelope/*)
  late_step: 0.004            # s of the ramp one late command cycle may catch up at once (at least 1.5
                              # command periods). A loaded machine runs the loop late (4-9 ms gaps at
                              # 800 Hz, stalls of tens of ms) while the arm holds the last command: the
                              # profile's clock follows time within this step, and beyond it catches up
                              # only as fast as the ramp's steepest velocity step allows (no jolt the
                              # grip would not hold); the stop comes at the planned travel
                              # (execution/stage1_timing.h), so a stretched ramp does not carry the arm
                              # towards its joint limits or past a reach's pose
stage2:
  stop_hold_time: 0.2         # s of zero velocities before position hold (the arm is at rest by then)
  release_sync_offset: 0.0    # s after the stop command at which the fingers reach d*
gripper:
  configure_velocity: 100.0   # % of the maximum finger speed, sent with `configure` before each goal
gravity: 9.81                 # m/s^2 along -z of the base frame
horizontal_threshold: 0.05    # m/s^2: less in-plane gravity than this counts as the horizontal plane
plan_method: ""               # empty: the planner's default
identification:               # paper Eq. 10 needs attempts that tell viscous (mu) from Coulomb (xi) apart
  vary_finger_distance: true  # while the estimate leaves a direction unconstrained (FrictionEstimate
                              # identified = false), plan at the widest grip first, then at the finger
                              # distance farthest from this goal's earlier ones (the next farthest when
                              # one is refused), if that is as few steps and ...
  max_probability_loss: 0.2   # ... at most this much less likely to succeed (planner's noise model), and
                              # no likelier to lose the tool than /pivot/max_contact_loss (config/tool.yaml)
  closest_if_unreachable: true  # while the estimate is not identified, a target it says no plan reaches gets the
                              # pivot landing closest to it (PlanPivot closest_if_unreachable), whose observation
                              # corrects the estimate: the paper's guess (mu 0.1) turns a light tool (m 0.015 kg,
                              # r 0.05 m) 0.012 rad per pivot at most; false (or identified): abort, as before
timeouts:                     # s; every wait is bounded
  joint_states: 0.5           # without a complete joint state, abort
  robot_state: 3.0            # for the first /robot/state, joint state and gripper state of a goal
  measure: 5.0                # the tag node's own wait for a still tool (MeasureAngle.timeout)
  plan: 30.0                  # the planner's answer (a new friction estimate rebuilds its tables)
  estimate: 20.0
  reset: 15.0                 # back to the start pose
  gripper: 3.0                # calibration
  settle: 0.2                 # after the predicted stop, before measuring
csv_path: ""                  # append every attempt here (empty: none)
grasp:                        # how the tool is held, measured (execution/grasp_belief.h): r from the tag's place
                              # on the tool (tag_angle), d0 from where the gripper's force rises as it squeezes
  measure: true               # plan and drive with the measured grasp once trusted (false: the configured tool)
  max_radius_sigma: 0.003     # m: a measured r less certain than this is not used
  max_d0_sigma: 0.0001        # m: a measured d0 less certain than this is not used
  disagreement: 2.0           # sigmas from the configuration beyond which a trusted measurement replaces it
  regrasp: 3.0                # sigmas between the grasp's r and a new reading beyond which the grasp moved (the force
                              # samples then tell the pads' compliance only)
  radius_hold: 0.5            # sigmas the mean of agreeing r readings must move before the r in use follows it
  min_force: 1.0              # %: the force reading's noise floor (a rest below it is not on the tool)
  max_force: 99.0             # %: saturated at or above it
  settle_time: 0.1            # s the gripper rests for one (position, force) sample
