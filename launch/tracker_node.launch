<launch>
  <!-- The tracker as a plain node, for systems without a nodelet manager. -->
  <arg name="detections" default="detections"/>
  <arg name="tracks" default="tracks"/>
  <arg name="fixed_frame" default="odom"/>
  <arg name="config" default="$(find ogr3mot)/config/tracker.yaml"/>
  <arg name="classifier" default="heuristic"/>
  <node pkg="ogr3mot" type="ogr3mot_tracker_node" name="ogr3mot_tracker" output="screen">
    <remap from="detections" to="$(arg detections)"/>
    <remap from="tracks" to="$(arg tracks)"/>
    <param name="config_file" value="$(arg config)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="classifier" value="$(arg classifier)"/>
  </node>
</launch>
