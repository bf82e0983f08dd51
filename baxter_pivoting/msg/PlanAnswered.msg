# What the planner last answered on /pivot/plan, published on /pivot/planned (latched) for viewers
# such as pivot_markers: the request's angles and the planned action with the landing it predicts.
Header header
float64 current_angle        # rad, the request's
float64 target_angle         # rad, the request's
float64 tolerance            # rad, as planned (the configured delta when the request gave 0)
bool success
float64 initial_velocity     # rad/s, theta_dot_0*
float64 finger_distance      # m, d*
float64 predicted_angle      # rad, where the model says the tool stops
float64 predicted_stop_time  # s after release
int32 steps_to_goal          # 1 = this action reaches the goal; -1 the closest landing
float64 success_probability  # of landing within tolerance under the actuation noise model
