<library path="lib/libogr3mot_nodelets">
  <class name="ogr3mot/DetectionFilterNodelet" type="ogr3mot::ros::DetectionFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Drops and counts detections unfit for tracking; forwards clean arrays zero-copy.</description>
  </class>
</library>
