<!-- The tag angle node alone, with its settings (config/camera.yaml) and the shared tool
     description. For a real camera remap camera/image_raw and camera/camera_info, e.g.
     roslaunch baxter_pivoting tag_angle.launch image:=/kinect2/qhd/image_mono info:=/kinect2/qhd/camera_info -->
<launch>
  <arg name="image" default="camera/image_raw"/>
  <arg name="info" default="camera/camera_info"/>
  <arg name="config" default="$(find baxter_pivoting)/config/camera.yaml"/>
  <group ns="pivot">
    <rosparam command="load" file="$(find baxter_pivoting)/config/tool.yaml"/>
    <node pkg="baxter_pivoting" type="tag_angle" name="tag_angle" output="screen" required="false">
      <rosparam command="load" file="$(arg config)"/>
      <remap from="camera/image_raw" to="$(arg image)"/>
      <remap from="camera/camera_info" to="$(arg info)"/>
    </node>
  </group>
</launch>
