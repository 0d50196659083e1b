# A box by its centre pose and its size in metres along the box's own axes (vision_msgs 0.0.x).
geometry_msgs/Pose center
geometry_msgs/Vector3 size
