<library path="lib/libogr3mot_nodelets">
  <class name="ogr3mot/TrackerNodelet" type="ogr3mot::ros::TrackerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Online OGR3MOT tracker: detections (tf2 into the fixed frame) to tracks.</description>
  </class>
  <class name="ogr3mot/MarkerNodelet" type="ogr3mot::ros::MarkerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Tracks and detections to RViz markers (boxes, labels, velocities, trails).</description>
  </class>
  <class name="ogr3mot/DetectionFilterNodelet" type="ogr3mot::ros::DetectionFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Drops and counts detections unfit for tracking; forwards clean arrays zero-copy.</description>
  </class>
  <class name="ogr3mot/BevImageNodelet" type="ogr3mot::ros::BevImageNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Tracks, detections and ground truth to a bird's-eye sensor_msgs/Image.</description>
  </class>
</library>
