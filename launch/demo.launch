<launch>
  <!-- The full pipeline of launch/tracker.launch plus the bird's-eye image (all nodelets in one
       manager, zero-copy), fed by scripts/track_bag.py (or rosbag play) with a bag of
       scripts/make_bag.py: /tf map <- base_link, /detections, /ground_truth. -->
  <arg name="config" default="$(find ogr3mot)/config/synthetic_nmp.yaml" doc="the default model's settings"/>
  <arg name="classifier" default="nmp" doc="heuristic | nmp"/>
  <arg name="model" default="$(find ogr3mot)/models/synthetic.pt" doc="TorchScript model for nmp"/>
  <arg name="device" default="cuda" doc="cuda | cpu (cuda falls back to cpu without a GPU)"/>
  <arg name="rviz" default="false" doc="also start RViz with rviz/ogr3mot.rviz"/>

  <include file="$(find ogr3mot)/launch/tracker.launch">
    <arg name="fixed_frame" value="odom"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="classifier" value="$(arg classifier)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="device" value="$(arg device)"/>
  </include>

  <node pkg="nodelet" type="nodelet" name="ogr3mot_bev" output="screen"
        args="load ogr3mot/BevImageNodelet ogr3mot_manager"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ogr3mot)/rviz/ogr3mot.rviz"/>
</launch>
