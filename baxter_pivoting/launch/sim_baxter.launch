<!-- The simulated Baxter, standing where a real one would: /robot_description (the arms URDF),
     robot_state_publisher on /robot/joint_states (tf), the pivot frame, and the sim_baxter node
     (Baxter's /robot/... interface, the tool's physics, the tag camera on /pivot/camera/...).
     roslaunch baxter_pivoting sim_baxter.launch [side:=left] [sim_config:=...] [urdf:=...] [world_*:=...]
     urdf: what /robot_description holds; urdf/baxter_arms_no_fingers.urdf is Rethink's static
     baxter.urdf's layout (no fingers): the pivot stays where config/gripper.yaml puts it.
     world_*: the simulated world where it differs from sim_config's world/ section (empty, the
     default: the yaml's value), e.g. world_r:=0.094 world_finger_offset:=0.0001. The other nodes'
     beliefs (config/tool.yaml, robot.yaml) stay as they are.
     physics: the world behind the robot, analytic | mujoco (config/sim.yaml world/physics; empty =
     the yaml's); the MuJoCo world's common materials as world_pad_*, world_*_friction,
     world_grip_force (docs/sim_baxter.md). -->
<launch>
  <arg name="side" default="left"/>
  <arg name="sim_config" default="$(find baxter_pivoting)/config/sim.yaml"/>
  <arg name="output" default="screen"/>
  <arg name="urdf" default="$(find baxter_pivoting)/urdf/baxter_arms.urdf"/>
  <!-- The world (config/sim.yaml world/*); empty = the yaml's value. -->
  <arg name="physics" default=""/>                   <!-- world/physics: analytic | mujoco -->
  <arg name="world_pad_shape" default=""/>           <!-- world/mujoco/pad/shape: sphere | box -->
  <arg name="world_pad_size" default=""/>            <!-- world/mujoco/pad/size, m -->
  <arg name="world_pad_stiffness" default=""/>       <!-- world/mujoco/finger/stiffness, N/m -->
  <arg name="world_grip_force" default=""/>          <!-- world/mujoco/finger/force_limit, N -->
  <arg name="world_sliding_friction" default=""/>    <!-- world/mujoco/contact/sliding_friction -->
  <arg name="world_torsional_friction" default=""/>  <!-- world/mujoco/contact/torsional_friction, m -->
  <arg name="world_mu" default=""/>                  <!-- world/friction/mu, N m s / rad -->
  <arg name="world_xi" default=""/>                  <!-- world/friction/xi, N -->
  <arg name="world_static" default=""/>              <!-- world/friction/static, N (0 = xi) -->
  <arg name="world_coupling" default=""/>            <!-- world/coupling: rigid_body | eq7 -->
  <arg name="world_r" default=""/>                   <!-- world/tool/radius, m -->
  <arg name="world_mass" default=""/>                <!-- world/tool/mass, kg -->
  <arg name="world_inertia" default=""/>             <!-- world/tool/inertia, kg m^2 -->
  <arg name="world_d0" default=""/>                  <!-- world/tool/d0, m -->
  <arg name="world_tag_offset" default=""/>          <!-- world/tool/tag_offset, m from the centre of mass -->
  <arg name="world_finger_offset" default=""/>       <!-- world/gripper/finger_offset, m -->
  <arg name="world_finger_sigma" default=""/>        <!-- world/gripper/finger_sigma, m -->
  <arg name="world_velocity_error" default=""/>      <!-- world/arm/velocity_error_sigma -->
  <arg name="world_joint_acceleration" default=""/>  <!-- world/arm/max_acceleration, 7 rad/s^2 -->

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
      <param if="$(eval physics != '')" name="world/physics" type="str" value="$(arg physics)"/>
      <param if="$(eval world_pad_shape != '')" name="world/mujoco/pad/shape" type="str" value="$(arg world_pad_shape)"/>
      <param if="$(eval world_pad_size != '')" name="world/mujoco/pad/size" type="double" value="$(arg world_pad_size)"/>
      <param if="$(eval world_pad_stiffness != '')" name="world/mujoco/finger/stiffness" type="double"
             value="$(arg world_pad_stiffness)"/>
      <param if="$(eval world_grip_force != '')" name="world/mujoco/finger/force_limit" type="double"
             value="$(arg world_grip_force)"/>
      <param if="$(eval world_sliding_friction != '')" name="world/mujoco/contact/sliding_friction" type="double"
             value="$(arg world_sliding_friction)"/>
      <param if="$(eval world_torsional_friction != '')" name="world/mujoco/contact/torsional_friction" type="double"
             value="$(arg world_torsional_friction)"/>
      <param if="$(eval world_mu != '')" name="world/friction/mu" type="double" value="$(arg world_mu)"/>
      <param if="$(eval world_xi != '')" name="world/friction/xi" type="double" value="$(arg world_xi)"/>
      <param if="$(eval world_static != '')" name="world/friction/static" type="double" value="$(arg world_static)"/>
      <param if="$(eval world_coupling != '')" name="world/coupling" type="str" value="$(arg world_coupling)"/>
      <param if="$(eval world_r != '')" name="world/tool/radius" type="double" value="$(arg world_r)"/>
      <param if="$(eval world_mass != '')" name="world/tool/mass" type="double" value="$(arg world_mass)"/>
      <param if="$(eval world_inertia != '')" name="world/tool/inertia" type="double" value="$(arg world_inertia)"/>
      <param if="$(eval world_d0 != '')" name="world/tool/d0" type="double" value="$(arg world_d0)"/>
      <param if="$(eval world_tag_offset != '')" name="world/tool/tag_offset" type="double"
             value="$(arg world_tag_offset)"/>
      <param if="$(eval world_finger_offset != '')" name="world/gripper/finger_offset" type="double"
             value="$(arg world_finger_offset)"/>
      <param if="$(eval world_finger_sigma != '')" name="world/gripper/finger_sigma" type="double"
             value="$(arg world_finger_sigma)"/>
      <param if="$(eval world_velocity_error != '')" name="world/arm/velocity_error_sigma" type="double"
             value="$(arg world_velocity_error)"/>
      <rosparam if="$(eval world_joint_acceleration != '')" param="world/arm/max_acceleration"
                subst_value="true">$(arg world_joint_acceleration)</rosparam>
    </node>
  </group>
</launch>
