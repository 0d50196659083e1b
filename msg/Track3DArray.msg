# The tracker's output for one input sweep; header.stamp equals the input detections' stamp and
# header.frame_id is the tracking (fixed) frame.
std_msgs/Header header
Track3D[] tracks
