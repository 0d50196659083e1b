# KITTI tracking with PointRCNN: 10 Hz, no detector velocity, car / pedestrian / bicycle.
# Only what differs from tracker.yaml.
extends: tracker.yaml
graph:
  use_velocity: false   # PointRCNN gives no velocity
