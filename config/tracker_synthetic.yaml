# The project's synthetic scenes (scripts/generate_synthetic.py): 2 Hz, 7 classes, velocities.
# Only what differs from tracker.yaml.
extends: tracker.yaml
kalman_noise_file: kalman_noise_synthetic.yaml  # scripts/estimate_kalman_noise.py on synthetic_train
