<!-- Everything on the simulated Baxter: the simulator (with robot_state_publisher and the pivot
     frame), the tag angle node on the simulated camera, the planner, the friction estimator and the
     executor. Then send a goal, e.g.
       roslaunch baxter_pivoting pivot_demo.launch
       rosrun baxter_pivoting pivot_client 0.79
     mu/xi: the initial friction guess (planner until the first estimate, estimator prior);
     world_*: the simulated world where it differs from config/sim.yaml's world/ section (the true
     tool, friction, coupling, gripper and arm errors; empty = the yaml's value), e.g.
       roslaunch baxter_pivoting pivot_demo.launch world_r:=0.094 world_finger_offset:=0.0001
     the other nodes still believe config/tool.yaml; noise: the simulator's random actuation errors;
     physics: the simulated world, analytic | mujoco (empty: config/sim.yaml's world/physics), e.g.
       roslaunch baxter_pivoting pivot_demo.launch physics:=mujoco world_torsional_friction:=0.0008 -->
<launch>
  <arg name="target" default="0.79"/>   <!-- for scripts/run_demo; the launch itself sends no goal -->
  <arg name="side" default="left"/>
  <!-- empty: config/tool.yaml's initial_friction -->
  <arg name="mu" default=""/>
  <arg name="xi" default=""/>
  <!-- The simulated world (launch/sim_baxter.launch's args; empty = config/sim.yaml's world/ value). -->
  <!-- The nodes' belief of stage 2 where it differs from config/tool.yaml's release/*: e.g. the
       paper's model, release_coupling:=eq7 release_stop:=instantaneous; the stop across the tool only,
       release_stop_split:=false; the closed grip taken to hold during stage 1's ramp (the paper),
       release_ramp_slip:=false (docs/model.md). -->
  <arg name="release_coupling" default=""/>
  <arg name="release_stop" default=""/>
  <arg name="release_stop_split" default=""/>
  <arg name="release_ramp_slip" default=""/>
  <arg name="physics" default=""/>
  <!-- The MuJoCo world's materials (sim_baxter.launch; empty = config/sim.yaml world/mujoco). -->
  <arg name="world_pad_shape" default=""/>
  <arg name="world_pad_size" default=""/>
  <arg name="world_pad_stiffness" default=""/>
  <arg name="world_grip_force" default=""/>
  <arg name="world_sliding_friction" default=""/>
  <arg name="world_torsional_friction" default=""/>
  <arg name="world_mu" default=""/>
  <arg name="world_xi" default=""/>
  <arg name="world_static" default=""/>
  <arg name="world_coupling" default=""/>
  <arg name="world_r" default=""/>
  <arg name="world_mass" default=""/>
  <arg name="world_inertia" default=""/>
  <arg name="world_d0" default=""/>
  <arg name="world_tag_offset" default=""/>
  <arg name="world_finger_offset" default=""/>
  <arg name="world_finger_sigma" default=""/>
  <arg name="world_velocity_error" default=""/>
  <!-- The simulator's joint acceleration limits, s0 s1 e0 e1 w0 w1 w2 (the yaml's: config/robot.yaml's
       joint_acceleration_limits, from the URDF's effort limits and inertials). -->
  <arg name="world_joint_acceleration" default=""/>
  <arg name="noise" default="true"/>
  <arg name="seed" default="1"/>
  <arg name="rviz" default="false"/>
  <arg name="csv_path" default=""/>
  <!-- Where tag_angle reads its camera (the fault test puts a relay in between). -->
  <arg name="camera" default="camera"/>
  <!-- Extra executor settings loaded over config/executor.yaml (e.g. test/ros/moves_in_velocity_mode.yaml). -->
  <arg name="executor_overrides" default=""/>
  <!-- Shared /pivot settings loaded last, over config/tool.yaml and robot.yaml (e.g. a tilted start
       pose: config/fig8_tilted_pose.yaml). -->
  <arg name="shared_overrides" default=""/>
  <arg name="planner_overrides" default=""/>
  <!-- The nodes' belief of another tool: a yaml file with the keys of config/tool.yaml (e.g. only
       tool: {inertia, mass, radius, d0}), loaded into /pivot over it. The world's tool is world_*'s. -->
  <arg name="tool_overrides" default=""/>
  <arg name="tag_decimation" default=""/>  <!-- empty: config/camera.yaml's detector/decimation -->

  <!-- Which nodes are required (their loss ends the whole launch) and which respawn:
       - required: the simulator (sim_baxter, in sim_baxter.launch): it is the robot; without it
         nothing is left to drive or to watch, and a respawned one would not be the same world;
       the executor (executor.launch): it commands the arm, and a respawned executor
         would not know what the arm was doing when its predecessor died;
       - respawn: the planner and the friction estimator (they restart cleanly: the planner takes
         the latched /pivot/friction, the estimator restores its observations file) and tag_angle.
         A goal in flight while one is down aborts with a message naming it (the executor's calls
         fail at once, or time out); the next goal finds it back. -->
  <arg name="respawn_delay" default="1.0"/>  <!-- s before a dead planner, estimator or tag_angle restarts -->

  <include file="$(find baxter_pivoting)/launch/sim_baxter.launch">
    <arg name="side" value="$(arg side)"/>
    <arg name="output" value="log"/>
    <arg name="physics" value="$(arg physics)"/>
    <arg name="world_pad_shape" value="$(arg world_pad_shape)"/>
    <arg name="world_pad_size" value="$(arg world_pad_size)"/>
    <arg name="world_pad_stiffness" value="$(arg world_pad_stiffness)"/>
    <arg name="world_grip_force" value="$(arg world_grip_force)"/>
    <arg name="world_sliding_friction" value="$(arg world_sliding_friction)"/>
    <arg name="world_torsional_friction" value="$(arg world_torsional_friction)"/>
    <arg name="world_mu" value="$(arg world_mu)"/>
    <arg name="world_xi" value="$(arg world_xi)"/>
    <arg name="world_static" value="$(arg world_static)"/>
    <arg name="world_coupling" value="$(arg world_coupling)"/>
    <arg name="world_r" value="$(arg world_r)"/>
    <arg name="world_mass" value="$(arg world_mass)"/>
    <arg name="world_inertia" value="$(arg world_inertia)"/>
    <arg name="world_d0" value="$(arg world_d0)"/>
    <arg name="world_tag_offset" value="$(arg world_tag_offset)"/>
    <arg name="world_finger_offset" value="$(arg world_finger_offset)"/>
    <arg name="world_finger_sigma" value="$(arg world_finger_sigma)"/>
    <arg name="world_velocity_error" value="$(arg world_velocity_error)"/>
    <arg name="world_joint_acceleration" value="$(arg world_joint_acceleration)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/tag_angle.launch">
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
    <arg name="image" value="$(arg camera)/image_raw"/>
    <arg name="info" value="$(arg camera)/camera_info"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/planner.launch">
    <arg name="overrides" value="$(arg planner_overrides)"/>
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/friction_estimator.launch">
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/executor.launch">
    <arg name="side" value="$(arg side)"/>
    <arg name="csv_path" value="$(arg csv_path)"/>
    <arg name="overrides" value="$(arg executor_overrides)"/>
  </include>

  <!-- Last, so that no included file's tool.yaml load puts the paper's values back. -->
  <rosparam if="$(eval tool_overrides != '')" command="load" file="$(arg tool_overrides)" ns="/pivot"/>
  <rosparam if="$(eval shared_overrides != '')" command="load" file="$(arg shared_overrides)" ns="/pivot"/>
  <param name="/pivot/side" value="$(arg side)"/>
  <param if="$(eval mu != '')" name="/pivot/initial_friction/mu" type="double" value="$(arg mu)"/>
  <param if="$(eval xi != '')" name="/pivot/initial_friction/xi" type="double" value="$(arg xi)"/>
  <param if="$(eval release_coupling != '')" name="/pivot/release/coupling" value="$(arg release_coupling)"/>
  <param if="$(eval release_stop != '')" name="/pivot/release/stop" value="$(arg release_stop)"/>
  <param if="$(eval release_stop_split != '')" name="/pivot/release/stop_split" type="bool" value="$(arg release_stop_split)"/>
  <param if="$(eval release_ramp_slip != '')" name="/pivot/release/ramp_slip" type="bool" value="$(arg release_ramp_slip)"/>
  <param name="/pivot/sim_baxter/noise" value="$(arg noise)"/>
  <param name="/pivot/sim_baxter/seed" value="$(arg seed)"/>
  <!-- The simulated arm starts in the executor's start pose, as an operator would place it: a
       long reconfiguring move with the tool in the fingers can make it slip before the first
       measurement. -->
  <rosparam param="/pivot/sim_baxter/arm/start_positions" subst_value="true">
    left: [0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0]
    right: [-0.7138, 0.5059, 1.4892, 1.7169, -0.5119, 0.5462, 0.0]
  </rosparam>
  <param if="$(eval tag_decimation != '')" name="/pivot/tag_angle/detector/decimation" type="double"
         value="$(arg tag_decimation)"/>

  <include if="$(arg rviz)" file="$(find baxter_pivoting)/launch/pivot_markers.launch"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find baxter_pivoting)/config/pivot.rviz"/>
</launch>
