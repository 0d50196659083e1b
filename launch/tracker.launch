<launch>
  <!-- The tracking pipeline in one nodelet manager: tracker + RViz markers (zero-copy between
       them). Detections in, tracks and markers out. -->
  <arg name="manager" default="ogr3mot_manager"/>
  <arg name="start_manager" default="true" doc="false: load into an existing manager"/>
  <arg name="detections" default="detections" doc="input ogr3mot/Detection3DArray topic"/>
  <arg name="tracks" default="tracks" doc="output ogr3mot/Track3DArray topic"/>
  <arg name="fixed_frame" default="odom" doc="tracking frame (detections are moved into it with tf2)"/>
  <arg name="output_frame" default="" doc="when set (e.g. base_link): the tracks also in this frame, on local_tracks"/>
  <arg name="local_tracks" default="local_tracks" doc="output ogr3mot/Track3DArray topic in output_frame"/>
  <arg name="config" default="$(find ogr3mot)/config/tracker.yaml" doc="pipeline YAML (docs/parameters.md)"/>
  <!-- Empty: the config's own value. Given: it overrides the config's key of the same name. -->
  <arg name="classifier" default="" doc="heuristic | nmp (default: the config's 'classifier')"/>
  <arg name="model" default="" doc="TorchScript model for nmp (default: the config's 'model_path')"/>
  <arg name="device" default="" doc="cuda | cpu (default: the config's 'device'; cuda falls back to cpu without a GPU)"/>
  <arg name="markers" default="true"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="screen"/>

  <node pkg="nodelet" type="nodelet" name="ogr3mot_tracker" output="screen"
        args="load ogr3mot/TrackerNodelet $(arg manager)">
    <remap from="detections" to="$(arg detections)"/>
    <remap from="tracks" to="$(arg tracks)"/>
    <remap from="local_tracks" to="$(arg local_tracks)"/>
    <param name="config_file" value="$(arg config)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="output_frame" value="$(arg output_frame)"/>
    <param if="$(eval classifier != '')" name="classifier" value="$(arg classifier)"/>
    <param if="$(eval model != '')" name="model_path" value="$(arg model)"/>
    <param if="$(eval device != '')" name="device" value="$(arg device)"/>
  </node>

  <node if="$(arg markers)" pkg="nodelet" type="nodelet" name="ogr3mot_markers" output="screen"
        args="load ogr3mot/MarkerNodelet $(arg manager)">
    <remap from="detections" to="$(arg detections)"/>
    <remap from="tracks" to="$(arg tracks)"/>
  </node>
</launch>
