# A list of 3D detections (vision_msgs 0.0.x).
Header header
Detection3D[] detections
