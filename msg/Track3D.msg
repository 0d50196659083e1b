# One tracked object, in the frame of the enclosing Track3DArray's header.
# Box conventions as in Detection3D (size.x length, size.y width, size.z height).

uint32 id
geometry_msgs/Pose pose
geometry_msgs/Vector3 size
geometry_msgs/Vector3 velocity

# nuScenes tracking class name (see Detection3D.label).
string label

# Confidence that this is a real object track, in [0, 1] (definition: docs/parameters.md).
float32 tracking_score

# False for a box reported only so that score-ranked metrics see it (a tentative birth, a
# preliminary detection, a residual chain: docs/ros.md "Confirmed and unconfirmed boxes"). The
# tracker nodelet publishes such boxes only with ~publish_unconfirmed; act on confirmed ones.
bool confirmed

float64 age                # seconds since the track was born
uint32 hits                # matched detections so far
float64 time_since_update  # seconds since the last matched detection (0 = matched this sweep)

# Row-major 3x3 covariances of the position (m^2) and velocity ((m/s)^2) estimates.
float64[9] position_covariance
float64[9] velocity_covariance
