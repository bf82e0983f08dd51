<!-- The simulated Baxter, standing where a real one would: /robot_description (the arms URDF),
     robot_state_publisher on /robot/joint_states (tf), the pivot frame, and the sim_baxter node
     (Baxter's /robot/... interface, the tool's physics, the tag camera on /pivot/camera/...).
     roslaunch baxter_pivoting sim_baxter.launch [side:=left] [sim_config:=...] [urdf:=...]
     urdf: what /robot_description holds; urdf/baxter_arms_no_fingers.urdf is Rethink's static
     baxter.urdf's layout (no fingers): the pivot stays where config/gripper.yaml puts it. -->
<launch>
  <arg name="side" default="left"/>
  <arg name="sim_config" default="$(find baxter_pivoting)/config/sim.yaml"/>
  <arg name="output" default="screen"/>
  <arg name="urdf" default="$(find baxter_pivoting)/urdf/baxter_arms.urdf"/>

  <param name="/robot_description" textfile="$(arg urdf)"/>
  <!-- baxter_interface's version check reads this on the robot. -->
  <param name="/rethink/software_version" value="1.2.0"/>
  <rosparam command="load" ns="/pivot" file="$(find baxter_pivoting)/config/tool.yaml"/>
  <rosparam command="load" ns="/pivot" file="$(find baxter_pivoting)/config/robot.yaml"/>
  <param name="/pivot/side" value="$(arg side)"/>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="/robot/joint_states"/>
  </node>
  <include file="$(find baxter_pivoting)/launch/pivot_frames.launch">
    <arg name="side" value="$(arg side)"/>
  </include>

  <group ns="pivot">
    <node pkg="baxter_pivoting" type="sim_baxter" name="sim_baxter" output="$(arg output)" required="true">
      <rosparam command="load" file="$(arg sim_config)"/>
    </node>
  </group>
</launch>
