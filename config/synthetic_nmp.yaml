# The shipped default model (models/synthetic.pt; 2 Hz, 7 classes, detector velocities; trained on
# generated data only). Its node threshold was chosen on synthetic_val (docs/benchmarks.md, an
# earlier session); the two tracking rules below on synthetic_train ("Tracking rules at 2 Hz").
# The default of the demo, the bags and any nuScenes-format input.
extends: tracker_synthetic.yaml

classifier: nmp
model_path: ../models/synthetic.pt

updater:
  node_threshold: 0.2   # paper: 0.5; a lower bar for detections lets more tracks start (+0.08 AMOTA)
  # Our deviation from the paper's two-step initialisation: a detection with a node probability
  # of 0.5 or more starts a track at once. And a track lives 3 s unmatched (paper: 3 steps at
  # 2 Hz = 1.5 s). synthetic_train: AMOTA 0.758 -> 0.889, ID switches 86 -> 30.
  birth_threshold: 0.5
  max_time_since_update: 3.0
