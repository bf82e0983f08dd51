<!-- The friction estimator alone: the shared tool description into /pivot, the node with its
     private settings from config/estimator.yaml. Offers /pivot/add_observation and
     /pivot/reset_friction, publishes the latched /pivot/friction. -->
<launch>
  <arg name="config" default="$(find baxter_pivoting)/config/estimator.yaml"/>
  <!-- Non-empty: keep the observations in this YAML file (overrides the config's value). -->
  <arg name="observations_file" default=""/>
  <group ns="pivot">
    <rosparam command="load" file="$(find baxter_pivoting)/config/tool.yaml"/>
    <node pkg="baxter_pivoting" type="friction_estimator" name="friction_estimator" output="screen" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <param if="$(eval arg('observations_file') != '')" name="observations_file" value="$(arg observations_file)"/>
    </node>
  </group>
</launch>
