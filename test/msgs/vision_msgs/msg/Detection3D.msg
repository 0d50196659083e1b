# One 3D detection: class hypotheses, the box and the points it came from (vision_msgs 0.0.x).
Header header
ObjectHypothesisWithPose[] results
BoundingBox3D bbox
sensor_msgs/PointCloud2 source_cloud
