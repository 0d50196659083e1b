# All detections of one sensor sweep. header.stamp is the sweep time; header.frame_id the frame
# the boxes are given in (transformed into the tracking frame with tf2 at that stamp).
std_msgs/Header header
Detection3D[] detections
