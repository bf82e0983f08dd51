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

  <include file="$(find baxter_pivoting)/launch/sim_baxter.launch">
    <arg name="side" value="$(arg side)"/>
    <arg name="true_mu" value="$(arg true_mu)"/>
    <arg name="true_xi" value="$(arg true_xi)"/>
    <arg name="noise" value="$(arg noise)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/tag_angle.launch">
    <arg name="image" value="$(arg camera)/image_raw"/>
    <arg name="info" value="$(arg camera)/camera_info"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/planner.launch">
    <arg name="overrides" value="$(arg planner_overrides)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/friction_estimator.launch"/>
  <include file="$(find baxter_pivoting)/launch/executor.launch">
    <arg name="side" value="$(arg side)"/>
    <arg name="csv_path" value="$(arg csv_path)"/>
    <arg name="overrides" value="$(arg executor_overrides)"/>
  </include>

  <!-- Last, so that no included file's tool.yaml load puts the paper's values back. -->
  <param name="/pivot/side" value="$(arg side)"/>
  <param name="/pivot/initial_friction/mu" value="$(arg mu)"/>
  <param name="/pivot/initial_friction/xi" value="$(arg xi)"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find baxter_pivoting)/config/pivot.rviz"/>
</launch>
