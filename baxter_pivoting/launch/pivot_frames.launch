<!-- The pivot frame, fixed to <side>_gripper at the finger contact point (design.md): z = the
     finger-closing axis (the gripper's y), x = the approach axis (the gripper's z), y = z x x (the
     gripper's x). Included by sim_baxter.launch and by the real-robot launch. Defaults: contact
     15 mm behind the fingertips of extended_narrow fingers. -->
<launch>
  <arg name="side" default="left"/>
  <arg name="x" default="0.0"/>
  <arg name="y" default="0.0"/>
  <arg name="z" default="-0.015"/>
  <arg name="qx" default="-0.5"/>
  <arg name="qy" default="-0.5"/>
  <arg name="qz" default="-0.5"/>
  <arg name="qw" default="0.5"/>
  <arg name="pivot_frame" default="pivot"/>
  <!-- Debian 12 packages no tf2_ros static_transform_publisher: our own, same arguments. -->
  <node pkg="baxter_pivoting" type="static_frame_publisher" name="pivot_frame_publisher"
        args="$(arg x) $(arg y) $(arg z) $(arg qx) $(arg qy) $(arg qz) $(arg qw) $(arg side)_gripper $(arg pivot_frame)"/>
</launch>
