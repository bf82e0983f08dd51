<!-- The tag angle node alone, with its settings (config/camera.yaml). The shared tool description
     (config/tool.yaml into /pivot) is filled in only where absent, so relaunching this on a running
     stack keeps its settings. For a real camera remap camera/image_raw and camera/camera_info, e.g.
     roslaunch baxter_pivoting tag_angle.launch image:=/kinect2/qhd/image_mono info:=/kinect2/qhd/camera_info
     It holds nothing a restart loses but the current stillness window, so it respawns. -->
<launch>
  <arg name="image" default="camera/image_raw"/>
  <arg name="info" default="camera/camera_info"/>
  <arg name="config" default="$(find baxter_pivoting)/config/camera.yaml"/>
  <arg name="respawn" default="true"/>
  <arg name="respawn_delay" default="1.0"/>
  <group ns="pivot">
    <node pkg="baxter_pivoting" type="tag_angle" name="tag_angle" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)" required="false"
          launch-prefix="$(find baxter_pivoting)/scripts/load_absent_params $(find baxter_pivoting)/config/tool.yaml /pivot --">
      <rosparam command="load" file="$(arg config)"/>
      <remap from="camera/image_raw" to="$(arg image)"/>
      <remap from="camera/camera_info" to="$(arg info)"/>
    </node>
  </group>
</launch>
