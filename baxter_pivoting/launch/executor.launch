<!-- The executor alone: the /pivot/pivot action server. Loads the shared tool and robot settings
     into /pivot so the node starts on its own; needs /robot_description, Baxter's topics (or the
     simulator), tf with the pivot frame, and the planner, estimator and tag angle nodes. -->
<launch>
  <arg name="side" default="left"/>
  <arg name="csv_path" default=""/>
  <arg name="config" default="$(find baxter_pivoting)/config/executor.yaml"/>
  <!-- A second file loaded over config/executor.yaml (e.g. test/ros/moves_in_velocity_mode.yaml). -->
  <arg name="overrides" default=""/>
  <rosparam command="load" file="$(find baxter_pivoting)/config/tool.yaml" ns="/pivot"/>
  <rosparam command="load" file="$(find baxter_pivoting)/config/robot.yaml" ns="/pivot"/>
  <param name="/pivot/side" value="$(arg side)"/>
  <group ns="pivot">
    <node pkg="baxter_pivoting" type="executor" name="executor" output="screen" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
      <param name="csv_path" value="$(arg csv_path)"/>
    </node>
  </group>
</launch>
