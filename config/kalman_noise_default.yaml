# Hand-set per-class Kalman noise (variances), the fallback until scripts/estimate_kalman_noise.py
# has written estimates from training data. State order: x y z yaw length width height vx vy vz
# yaw_rate; box measurement: x y z yaw length width height; velocity measurement: vx vy.
# Process noise is per second of prediction (covariance grows by process_per_second * dt).
source: hand-set defaults
correct_yaw_flips: true
measure_velocity: true
classes:
  car: &vehicle
    initial: [1.0, 1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 10.0, 10.0, 1.0, 1.0]
    process_per_second: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 2.0, 2.0, 0.1, 0.5]
    box_measurement: [0.25, 0.25, 0.25, 0.1, 0.1, 0.1, 0.1]
    velocity_measurement: [0.5, 0.5]
  bus: *vehicle
  truck: *vehicle
  trailer: *vehicle
  motorcycle: *vehicle
  bicycle: &vulnerable
    initial: [0.5, 0.5, 0.5, 1.0, 0.2, 0.2, 0.2, 4.0, 4.0, 1.0, 2.0]
    process_per_second: [0.1, 0.1, 0.1, 0.5, 0.01, 0.01, 0.01, 1.0, 1.0, 0.1, 1.0]
    box_measurement: [0.1, 0.1, 0.1, 0.3, 0.05, 0.05, 0.05]
    velocity_measurement: [0.3, 0.3]
  pedestrian: *vulnerable
