# One 3D object detection, in the frame of the enclosing Detection3DArray's header.
# Conventions follow vision_msgs/BoundingBox3D: size.x is the length along the heading,
# size.y the width, size.z the height (m); pose.position is the box centre and
# pose.orientation its heading (a rotation about z).

geometry_msgs/Pose pose
geometry_msgs/Vector3 size

# Velocity of the object (m/s) in the header frame; read only when has_velocity is true.
geometry_msgs/Vector3 velocity
bool has_velocity

# A nuScenes tracking class name: bicycle, bus, car, motorcycle, pedestrian, trailer, truck.
# Any other label is counted as an unknown class and not tracked.
string label

# Detector confidence in [0, 1].
float32 score
