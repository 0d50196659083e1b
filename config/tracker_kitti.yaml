# KITTI tracking with PointRCNN: 10 Hz, no detector velocity, car / pedestrian / bicycle.
# Only what differs from tracker.yaml.
extends: tracker.yaml
output_coasting_tracks: false  # at 10 Hz coasting boxes cost more than they gain (docs/benchmarks.md)
graph:
  use_velocity: false   # PointRCNN gives no velocity
kalman_noise_file: kalman_noise_kitti.yaml   # scripts/estimate_kalman_noise.py on kitti_train
