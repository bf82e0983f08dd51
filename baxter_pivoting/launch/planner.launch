<!-- The planner alone: /pivot/plan, with the tool description in /pivot and config/planner.yaml
     as its private parameters. `overrides` loads a second file on top (e.g. config/planner_v21.yaml,
     the paper's v_max 21 rad/s set-up). -->
<launch>
  <arg name="config" default="$(find baxter_pivoting)/config/planner.yaml"/>
  <arg name="overrides" default=""/>
  <group ns="pivot">
    <rosparam command="load" file="$(find baxter_pivoting)/config/tool.yaml" ns="/pivot"/>
    <node name="planner" pkg="baxter_pivoting" type="planner" output="screen" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
    </node>
  </group>
</launch>
