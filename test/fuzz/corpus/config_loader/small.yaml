window_frames: 2
updater:
  node_threshold: 0.4
classes:
  car: {max_speed: 25.0}
