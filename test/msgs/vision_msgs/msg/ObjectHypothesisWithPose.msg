# A class hypothesis: numeric class id, its score and a pose (vision_msgs 0.0.x).
int64 id
float64 score
geometry_msgs/PoseWithCovariance pose
