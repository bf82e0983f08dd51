# The velocity envelope the planner plans within (kinematics/velocity_envelope.h), for one grasp:
# per tool angle and pivot direction, the largest theta_dot_0 the arm delivers from its start pose,
# and what stage 1 and its stop are made of there. The planner computes it; the executor drives
# stage 1 by the same table (/pivot/velocity_envelope), so the two never disagree.
# Each per-angle array has one entry per angle, or none (the table does not hold that quantity).
float64 radius                          # m, the grasp's r (pivot point to centre of mass) it is for
float64[] angles                        # rad, strictly increasing
float64[] max_positive                  # rad/s, deliverable |theta_dot_0| towards larger angles
float64[] max_negative                  # rad/s, towards smaller angles
float64[] rotation_fraction_positive    # stage 1's rotation fraction each limit was computed with
float64[] rotation_fraction_negative
float64[] stop_deceleration_positive    # rad/s^2, stage 2's stop of the equivalent velocity
float64[] stop_deceleration_negative
float64[] turn_share_positive           # the stop's split: the gripper's turn, fraction of theta_dot_0
float64[] turn_share_negative
float64[] along_share_positive          # and the pivot point's motion along the tool
float64[] along_share_negative
float64[] ramp_acceleration_positive    # rad/s^2, stage 1's ramp of the equivalent velocity
float64[] ramp_acceleration_negative
