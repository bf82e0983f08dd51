# One observed pivot: the commanded action and where the tool came to rest.
Header header
float64 start_angle          # rad, measured before the attempt
float64 initial_velocity     # rad/s, commanded theta_dot_0
float64 finger_distance      # m, commanded d
float64 gravity              # m/s^2, in-plane gravity g_p (0 = horizontal plane)
float64 gravity_direction    # rad, direction of in-plane gravity in the pivot frame (0 = Eq. 5)
float64 observed_angle       # rad, measured after the tool stopped
float64 weight               # 0 means 1
float64 stop_deceleration    # rad/s^2, the gripper's stage-2 stop as measured (of the tool-equivalent
                             # velocity, dynamics/release_model.h); inf: instantaneous (the paper's
                             # Eq. 7); 0 means the configured /pivot/release/stop (tool.yaml)
float64 stop_turn_share      # of initial_velocity at the stop command, as measured: the gripper's own
float64 stop_along_share     # turn, and the pivot point's motion along the tool (dynamics/release_model.h
                             # StopProfile); both 0: the whole velocity across the tool
float64 ramp_acceleration    # rad/s^2, stage 1's ramp as driven: theta_dot_0 over the ramp time of its cosine
                             # ramp (dynamics/release_model.h StopProfile); where its inertial torque, up to
                             # (pi/2) J ramp_acceleration, exceeds what the grip holds the tool slips back
float64 grip_distance        # m, the finger separation gripping the tool during stage 1; either 0: the grip
                             # taken to hold during the ramp
float64 release_angle        # rad, the tool's angle in the cruise before the fingers opened, as the camera on the
bool release_angle_measured  # gripper saw it (how far stage 1's ramp slipped it); false: not measured
float64 grasp_radius         # m, r (pivot point to centre of mass) the attempt was made with (/pivot/grasp)
float64 grasp_d0             # m, d0 likewise; either 0: the configured /pivot/tool/{radius,d0}
