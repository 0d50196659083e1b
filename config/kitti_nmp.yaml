# The shipped KITTI model (models/kitti.pt; 10 Hz, 3 classes, no velocity; KITTI is CC BY-NC-SA,
# so this model is for non-commercial use) with the thresholds chosen for it on kitti_val
# (docs/benchmarks.md "The learned tracker"): ogr3mot_track --config config/kitti_nmp.yaml ...
extends: tracker_kitti.yaml

classifier: nmp
model_path: ../models/kitti.pt

updater:
  node_threshold: 0.3   # paper: 0.5; a lower bar for detections lets more tracks start (+0.03 AMOTA)
  edge_threshold: 0.4   # paper: 0.5
