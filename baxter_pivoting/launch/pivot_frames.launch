<!-- The pivot frame, fixed to <side>_hand at the finger contact point (design.md): z = the
     finger-closing axis (the hand's y), x = the approach axis (the hand's z), y = z x x (the
     hand's x). Where along the approach axis comes from the finger geometry in config/gripper.yaml
     (finger type and length, as Rethink's electric-gripper xacro names them), not from the URDF:
     the same place with our URDF's extended fingers and with Rethink's fingerless baxter.urdf.
     Included by sim_baxter.launch and by the real-robot launch (pivot.launch). -->
<launch>
  <arg name="side" default="left"/>
  <arg name="pivot_frame" default="pivot"/>
  <arg name="gripper_config" default="$(find baxter_pivoting)/config/gripper.yaml"/>
  <rosparam command="load" ns="/pivot" file="$(arg gripper_config)"/>
  <node pkg="baxter_pivoting" type="pivot_frame_publisher" name="pivot_frame_publisher" required="true">
    <param name="side" value="$(arg side)"/>
    <param name="pivot_frame" value="$(arg pivot_frame)"/>
  </node>
</launch>
