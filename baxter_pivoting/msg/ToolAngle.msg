# The tool's angle about the pivot axis in the pivot frame (see design: theta = 0 along the
# gripper's approach axis, right-handed about the finger-closing axis). Published by tag_angle.
Header header
float64 angle        # rad; NaN when not detected
bool detected        # the configured tag was seen whole and its angle is valid
bool stationary      # the angle stayed within the stillness threshold over the stillness window
float64 spread       # rad, max - min of the angle over the stillness window
int32 tag_id         # the id of the tag measured (-1 when none)
float64 tag_distance   # m, the tag centre's place along the tool from the pivot axis (NaN when not detected)
