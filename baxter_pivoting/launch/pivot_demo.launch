<!-- Everything on the simulated Baxter: the simulator (with robot_state_publisher and the pivot
     frame), the tag angle node on the simulated camera, the planner, the friction estimator and the
     executor. Then send a goal, e.g.
       roslaunch baxter_pivoting pivot_demo.launch
       rosrun baxter_pivoting pivot_client 0.79
     mu/xi: the initial friction guess (planner until the first estimate, estimator prior);
     true_mu/true_xi: the simulated tool's real friction; noise: the simulator's actuation noise. -->
<launch>
  <arg name="target" default="0.79"/>   <!-- for scripts/run_demo; the launch itself sends no goal -->
  <arg name="side" default="left"/>
  <arg name="mu" default="0.00568"/>
  <arg name="xi" default="11.976"/>
  <arg name="true_mu" default="0.00568"/>
  <arg name="true_xi" default="11.976"/>
  <arg name="noise" default="true"/>
  <arg name="seed" default="1"/>
  <arg name="rviz" default="false"/>
  <arg name="csv_path" default=""/>
  <!-- Where tag_angle reads its camera (the fault test puts a relay in between). -->
  <arg name="camera" default="camera"/>
  <!-- Extra executor settings loaded over config/executor.yaml (e.g. a tilted start pose). -->
  <arg name="executor_overrides" default=""/>
  <arg name="planner_overrides" default=""/>
  <arg name="tag_decimation" default="2.0"/>
  <!-- The simulator's joint acceleration limits (s0 s1 e0 e1 w0 w1 w2: config/robot.yaml's
       joint_acceleration_limits, from the URDF's effort limits and inertials) and finger-distance error. -->
  <arg name="joint_acceleration" default="[20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0]"/>
  <arg name="finger_sigma" default="0.0001"/>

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
  <param name="/pivot/side" value="$(arg side)"/>
  <param name="/pivot/initial_friction/mu" value="$(arg mu)"/>
  <param name="/pivot/initial_friction/xi" value="$(arg xi)"/>
  <param name="/pivot/sim_baxter/true_friction/mu" value="$(arg true_mu)"/>
  <param name="/pivot/sim_baxter/true_friction/xi" value="$(arg true_xi)"/>
  <param name="/pivot/sim_baxter/noise" value="$(arg noise)"/>
  <param name="/pivot/sim_baxter/seed" value="$(arg seed)"/>
  <!-- The simulated arm starts in the executor's start pose, as an operator would place it: a
       long reconfiguring move with the tool in the fingers can make it slip before the first
       measurement. -->
  <rosparam param="/pivot/sim_baxter/arm/start_positions" subst_value="true">
    left: [0.7138, 0.5059, -1.4892, 1.7169, 0.5119, 0.5462, 0.0]
    right: [-0.7138, 0.5059, 1.4892, 1.7169, -0.5119, 0.5462, 0.0]
  </rosparam>
  <!-- Eq. 7 hands the pivot's velocity to the tool only if the arm stops much faster than friction
       slows the tool (c / J is up to ~95 rad/s^2 at d = 17.1 mm): the simulated joints stop at what
       the 15 N m wrist gives the gripper and tool (w1 245 rad/s^2: ~16 ms from w1's 4 rad/s with the
       eq7 law's wrist flick), the envelope's max_stop_time (config/robot.yaml) bounds the rest. -->
  <rosparam param="/pivot/sim_baxter/arm/max_acceleration" subst_value="true">$(arg joint_acceleration)</rosparam>
  <param name="/pivot/sim_baxter/gripper/finger_sigma" value="$(arg finger_sigma)"/>
  <!-- The simulated camera's 960x540 frames at decimation 1 cost ~0.3 s each on a busy 2-core
       machine, too slow for the stillness window; decimation 2 keeps ~20 Hz (the tag is ~45 px). -->
  <param name="/pivot/tag_angle/detector/decimation" value="$(arg tag_decimation)"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find baxter_pivoting)/config/pivot.rviz"/>
</launch>
