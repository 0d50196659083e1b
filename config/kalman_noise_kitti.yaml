# Per-class Kalman noise (variances) estimated from training data; see
# config/kalman_noise_default.yaml for the layout.
source: scripts/estimate_kalman_noise.py on 0000, 0002, 0003, 0004, 0005, 0007, 0009, 0017, 0020
correct_yaw_flips: true
measure_velocity: true
classes:
  bicycle:
    initial: [0.006754, 0.003628, 0.00787, 0.008697, 0.017841, 0.033541, 0.006861, 4.0, 4.0, 1.0, 2.0]
    process_per_second: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 2.431012, 0.849724, 1.829355, 0.217564]
    box_measurement: [0.006754, 0.003628, 0.00787, 0.008697, 0.017841, 0.033541, 0.006861]
    velocity_measurement: [0.3, 0.3]
  bus:
    initial: [1.0, 1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 10.0, 10.0, 1.0, 1.0]
    process_per_second: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 2.0, 2.0, 0.1, 0.5]
    box_measurement: [0.25, 0.25, 0.25, 0.1, 0.1, 0.1, 0.1]
    velocity_measurement: [0.5, 0.5]
  car:
    initial: [0.037039, 0.014449, 0.006249, 0.010091, 0.078254, 0.007729, 0.007977, 7.175906, 3.720775, 1.0, 1.0]
    process_per_second: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 2.315699, 1.633468, 1.808145, 0.025303]
    box_measurement: [0.037039, 0.014449, 0.006249, 0.010091, 0.078254, 0.007729, 0.007977]
    velocity_measurement: [0.5, 0.5]
  motorcycle:
    initial: [1.0, 1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 10.0, 10.0, 1.0, 1.0]
    process_per_second: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 2.0, 2.0, 0.1, 0.5]
    box_measurement: [0.25, 0.25, 0.25, 0.1, 0.1, 0.1, 0.1]
    velocity_measurement: [0.5, 0.5]
  pedestrian:
    initial: [0.009299, 0.005445, 0.00459, 0.032176, 0.05208, 0.028848, 0.009594, 0.227333, 0.439068, 1.0, 2.0]
    process_per_second: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.735065, 0.624909, 1.258061, 1.051368]
    box_measurement: [0.009299, 0.005445, 0.00459, 0.032176, 0.05208, 0.028848, 0.009594]
    velocity_measurement: [0.3, 0.3]
  trailer:
    initial: [1.0, 1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 10.0, 10.0, 1.0, 1.0]
    process_per_second: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 2.0, 2.0, 0.1, 0.5]
    box_measurement: [0.25, 0.25, 0.25, 0.1, 0.1, 0.1, 0.1]
    velocity_measurement: [0.5, 0.5]
  truck:
    initial: [1.0, 1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 10.0, 10.0, 1.0, 1.0]
    process_per_second: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 2.0, 2.0, 0.1, 0.5]
    box_measurement: [0.25, 0.25, 0.25, 0.1, 0.1, 0.1, 0.1]
    velocity_measurement: [0.5, 0.5]
