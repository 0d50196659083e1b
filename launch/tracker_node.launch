<launch>
  <!-- The tracker as a plain node, for systems without a nodelet manager. -->
  <!-- The same arguments as tracker.launch (no manager, no markers). -->
  <arg name="detections" default="detections" doc="input ogr3mot/Detection3DArray topic"/>
  <arg name="tracks" default="tracks" doc="output ogr3mot/Track3DArray topic"/>
  <arg name="fixed_frame" default="odom" doc="tracking frame (detections are moved into it with tf2)"/>
  <arg name="output_frame" default="" doc="when set (e.g. base_link): the tracks also in this frame, on local_tracks"/>
  <arg name="local_tracks" default="local_tracks" doc="output ogr3mot/Track3DArray topic in output_frame"/>
  <arg name="tf_timeout" default="0.2" doc="s (wall time) detections may wait for their transform, then dropped and counted"/>
  <arg name="tf_queue_size" default="5" doc="detections waiting for transforms; the oldest is dropped and counted beyond"/>
  <arg name="deadline" default="0.1" doc="s, end-to-end latency budget reported by the diagnostics"/>
  <arg name="input_timeout" default="1.0" doc="s (wall time) without detections after the first before the diagnostics warn"/>
  <arg name="publish_unconfirmed" default="false" doc="also publish boxes reported only for ranking (Track3D.confirmed false: tentative births, preliminaries, residual chains)"/>
  <!-- The default: the shipped learned model (2 Hz rules, cuda with a CPU fallback), ahead of the
       heuristic on every held-out detector profile (docs/benchmarks.md). The heuristic with the
       paper's rules: config:=$(find ogr3mot)/config/tracker.yaml. -->
  <arg name="config" default="$(find ogr3mot)/config/synthetic_nmp.yaml" doc="pipeline YAML (docs/parameters.md)"/>
  <!-- Empty: the config's own value. Given: it overrides the config's key of the same name. -->
  <arg name="classifier" default="" doc="heuristic | nmp (default: the config's 'classifier')"/>
  <arg name="model" default="" doc="TorchScript model for nmp (default: the config's 'model_path')"/>
  <arg name="device" default="" doc="cuda | cpu (default: the config's 'device')"/>
  <node pkg="ogr3mot" type="ogr3mot_tracker_node" name="ogr3mot_tracker" output="screen">
    <remap from="detections" to="$(arg detections)"/>
    <remap from="tracks" to="$(arg tracks)"/>
    <remap from="local_tracks" to="$(arg local_tracks)"/>
    <param name="config_file" value="$(arg config)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="output_frame" value="$(arg output_frame)"/>
    <param name="tf_timeout" value="$(arg tf_timeout)"/>
    <param name="tf_queue_size" value="$(arg tf_queue_size)"/>
    <param name="deadline" value="$(arg deadline)"/>
    <param name="input_timeout" value="$(arg input_timeout)"/>
    <param name="publish_unconfirmed" value="$(arg publish_unconfirmed)"/>
    <param if="$(eval classifier != '')" name="classifier" value="$(arg classifier)"/>
    <param if="$(eval model != '')" name="model_path" value="$(arg model)"/>
    <param if="$(eval device != '')" name="device" value="$(arg device)"/>
  </node>
</launch>
