# The electric gripper's fingers, as Rethink's rethink_electric_gripper.xacro names them: shared by
# every node, loaded into /pivot (so under /pivot/gripper, beside robot.yaml's position mapping).
# The pivot frame (launch/pivot_frames.launch, node pivot_frame_publisher) is placed from these,
# as a child of <side>_hand, at the finger contact point -- not from the URDF's fingers, which
# Rethink's static baxter.urdf does not have:
#   hand -> pivot = gripper_base + finger_base + finger_length - contact_depth along the approach axis
# Mount other fingers by changing finger_type (and finger_length with it).
gripper:
  finger_type: extended_narrow  # standard_narrow | standard_wide | extended_narrow | extended_wide | custom
  finger_length: 0.1127         # m; extended_* 0.1127, standard_* 0.075 (fingers/*.xacro); any for custom
  gripper_base: 0.025           # m, <side>_hand -> the electric gripper's base
  finger_base: 0.02             # m, gripper base -> the fingers' root (the xacro's tip is length + 0.02)
  contact_depth: 0.015          # m, the contact point (the pivot) behind the fingertips
