# One attempt of Algorithm 1, as reported in the Pivot action's result.
uint32 attempt
float64 start_angle
float64 initial_velocity
float64 finger_distance
float64 gravity
float64 predicted_angle
float64 observed_angle
float64 mu                   # estimate after this attempt's update
float64 xi
bool reached                 # observed angle within tolerance of the target
