# Baxter-compatible (baxter_core_msgs/EndpointState, SDK 1.2; md5 44bea01d596ff699fa1447bec34167ac).
Header               header
geometry_msgs/Pose   pose
geometry_msgs/Twist  twist
geometry_msgs/Wrench wrench
