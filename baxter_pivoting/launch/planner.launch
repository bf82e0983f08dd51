<!-- The planner alone: /pivot/plan, with config/planner.yaml as its private parameters. `overrides`
     loads a second file on top of them; `shared_overrides` one into /pivot (e.g. the paper's v_max
     21 rad/s grid, config/planner_v21.yaml).
     The shared tool description (config/tool.yaml into /pivot) is filled in only where absent, so
     relaunching this on a running stack keeps its /pivot/initial_friction, /pivot/side, ...
     The planner holds no state but its latest friction estimate (latched on /pivot/friction), so it
     respawns: a goal in flight while it is down aborts naming it, the next one finds it back. -->
<launch>
  <arg name="config" default="$(find baxter_pivoting)/config/planner.yaml"/>
  <arg name="overrides" default=""/>
  <arg name="shared_overrides" default=""/>
  <rosparam if="$(eval shared_overrides != '')" command="load" file="$(arg shared_overrides)" ns="/pivot"/>
  <arg name="respawn" default="true"/>
  <arg name="respawn_delay" default="1.0"/>  <!-- s before a dead planner is started again -->
  <group ns="pivot">
    <node name="planner" pkg="baxter_pivoting" type="planner" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)" required="$(eval not respawn)"
          launch-prefix="$(find baxter_pivoting)/scripts/load_absent_params $(find baxter_pivoting)/config/tool.yaml /pivot --">
      <rosparam command="load" file="$(arg config)"/>
      <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
    </node>
  </group>
</launch>
