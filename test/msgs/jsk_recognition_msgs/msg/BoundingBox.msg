# An oriented box: pose, size along its own axes, a value (e.g. a score) and an integer label.
Header header
geometry_msgs/Pose pose
geometry_msgs/Vector3 dimensions
float32 value
uint32 label
