# Baxter-compatible (baxter_core_msgs/JointCommand, SDK 1.2; md5 19bfec8434dd568ab3c633d187c36f2e).
int32 mode
float64[] command
string[]  names

int32 POSITION_MODE=1
int32 VELOCITY_MODE=2
int32 TORQUE_MODE=3
int32 RAW_POSITION_MODE=4
