# The shipped default model (models/synthetic.pt; 2 Hz, 7 classes, detector velocities; trained on
# generated data only) with the threshold chosen for it on synthetic_val (docs/benchmarks.md).
# The default of the demo, the bags and any nuScenes-format input.
extends: tracker_synthetic.yaml

classifier: nmp
model_path: ../models/synthetic.pt

updater:
  node_threshold: 0.2   # paper: 0.5; a lower bar for detections lets more tracks start (+0.08 AMOTA)
