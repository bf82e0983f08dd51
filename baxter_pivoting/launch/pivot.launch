<!-- The pivoting nodes for a real Baxter (no simulator): the robot publishes /robot/* and
     /robot_description; this adds robot_state_publisher, the pivot frame, the tag angle node on a
     real camera, the planner, the friction estimator and the executor. The camera's pose must be in
     tf (camera_frame below, published here as a static transform from a calibration).
       roslaunch baxter_pivoting pivot.launch side:=left image:=/cameras/left_hand_camera/image
                 info:=/cameras/left_hand_camera/camera_info camera_parent:=left_hand camera_frame:=left_hand_camera -->
<launch>
  <arg name="side" default="left"/>
  <arg name="image" default="camera/image_raw"/>
  <arg name="info" default="camera/camera_info"/>
  <!-- Static camera pose "x y z qx qy qz qw" in camera_parent; empty: something else publishes it. -->
  <arg name="camera_pose" default=""/>
  <arg name="camera_parent" default="base"/>
  <arg name="camera_frame" default="camera"/>
  <arg name="csv_path" default=""/>
  <arg name="executor_overrides" default=""/>

  <!-- Which nodes are required (their loss ends the whole launch) and which respawn:
       - required: the executor (executor.launch): it commands the arm, and a respawned executor
         would not know what the arm was doing when its predecessor died;
       - respawn: the planner and the friction estimator (they restart cleanly: the planner takes
         the latched /pivot/friction, the estimator restores its observations file) and tag_angle.
         A goal in flight while one is down aborts with a message naming it (the executor's calls
         fail at once, or time out); the next goal finds it back. -->
  <arg name="respawn_delay" default="1.0"/>  <!-- s before a dead planner, estimator or tag_angle restarts -->

  <!-- Baxter publishes tf itself; start a second state publisher only for a robot that does not. -->
  <arg name="state_publisher" default="false"/>
  <node if="$(arg state_publisher)" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="/robot/joint_states"/>
  </node>
  <include file="$(find baxter_pivoting)/launch/pivot_frames.launch">
    <arg name="side" value="$(arg side)"/>
  </include>
  <node if="$(eval camera_pose != '')" pkg="baxter_pivoting" type="static_frame_publisher" name="camera_pose_publisher"
        args="$(arg camera_pose) $(arg camera_parent) $(arg camera_frame)"/>
  <include file="$(find baxter_pivoting)/launch/tag_angle.launch">
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
    <arg name="image" value="$(arg image)"/>
    <arg name="info" value="$(arg info)"/>
  </include>
  <include file="$(find baxter_pivoting)/launch/planner.launch">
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
  <param name="/pivot/side" value="$(arg side)"/>
</launch>
