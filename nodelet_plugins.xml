<class_libraries>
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
  <!-- Built only where vision_msgs is found (CMake component VISION_MSGS). -->
  <library path="lib/libogr3mot_vision_msgs_adapter">
    <class name="ogr3mot/VisionMsgsAdapterNodelet" type="ogr3mot::ros::VisionMsgsAdapterNodelet"
           base_class_type="nodelet::Nodelet">
      <description>vision_msgs/Detection3DArray (vision_msgs 0.0.x) to ogr3mot detections, classes by a label map.</description>
    </class>
  </library>
  <!-- Built only where jsk_recognition_msgs is found (CMake component JSK). -->
  <library path="lib/libogr3mot_jsk_adapters">
    <class name="ogr3mot/JskBoxesAdapterNodelet" type="ogr3mot::ros::JskBoxesAdapterNodelet"
           base_class_type="nodelet::Nodelet">
      <description>jsk_recognition_msgs/BoundingBoxArray to ogr3mot detections, classes by a label map.</description>
    </class>
    <class name="ogr3mot/JskTrackBoxesNodelet" type="ogr3mot::ros::JskTrackBoxesNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Tracks to jsk_recognition_msgs/BoundingBoxArray (value = score, label = class index).</description>
    </class>
  </library>
  <!-- Built only where autoware_msgs is found (CMake component AUTOWARE). -->
  <library path="lib/libogr3mot_autoware_adapters">
    <class name="ogr3mot/AutowareObjectsAdapterNodelet" type="ogr3mot::ros::AutowareObjectsAdapterNodelet"
           base_class_type="nodelet::Nodelet">
      <description>autoware_msgs/DetectedObjectArray (Autoware.AI 1.14) to ogr3mot detections, classes by a label map.</description>
    </class>
    <class name="ogr3mot/AutowareTrackObjectsNodelet" type="ogr3mot::ros::AutowareTrackObjectsNodelet"
           base_class_type="nodelet::Nodelet">
      <description>Tracks to autoware_msgs/DetectedObjectArray (id, label, score, velocity) for Autoware.AI planners.</description>
    </class>
  </library>
</class_libraries>
