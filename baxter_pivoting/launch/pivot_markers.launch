<!-- rviz markers of the pivot on /pivot/markers: the tool at its measured (and, on the simulator,
     true) angle, the goal region, the planned landing and the friction estimate. -->
<launch>
  <node pkg="baxter_pivoting" type="pivot_markers" name="pivot_markers" ns="pivot" output="log">
    <rosparam command="load" file="$(find baxter_pivoting)/config/markers.yaml"/>
  </node>
</launch>
