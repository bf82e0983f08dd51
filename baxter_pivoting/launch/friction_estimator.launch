<!-- The friction estimator alone: the node with its private settings from config/estimator.yaml.
     Offers /pivot/add_observation, /pivot/replay_observations and /pivot/reset_friction, publishes
     the latched /pivot/friction. The shared tool description (config/tool.yaml into /pivot) is
     filled in only where absent, so relaunching this on a running stack keeps its settings.
     It keeps its observations in a file (by default one per launch, in ROS_HOME or /tmp) and
     restores them when it starts, so it respawns: a goal in flight while it is down aborts naming
     it, the next one finds the same estimate back. -->
<launch>
  <arg name="config" default="$(find baxter_pivoting)/config/estimator.yaml"/>
  <!-- The observations file; "" = keep none (a respawned estimator then starts from the prior). -->
  <arg name="observations_file" default="$(optenv ROS_HOME /tmp)/pivot_friction_$(anon observations).yaml"/>
  <arg name="respawn" default="true"/>
  <arg name="respawn_delay" default="1.0"/>  <!-- s before a dead estimator is started again -->
  <group ns="pivot">
    <node pkg="baxter_pivoting" type="friction_estimator" name="friction_estimator" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)" required="$(eval not respawn)"
          launch-prefix="$(find baxter_pivoting)/scripts/load_absent_params $(find baxter_pivoting)/config/tool.yaml /pivot --">
      <rosparam command="load" file="$(arg config)"/>
      <param name="observations_file" value="$(arg observations_file)"/>
    </node>
  </group>
</launch>
