# The pivot_markers node's private parameters (launch/pivot_markers.launch); it also reads
# /pivot/pivot_frame and /pivot/tool/radius (the tool is drawn 2 r long).
rate: 10.0                # Hz of /pivot/markers
true_angle_timeout: 1.0   # s without /pivot/sim/true_angle before the true tool's marker is removed
