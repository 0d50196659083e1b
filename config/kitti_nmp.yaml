# The shipped KITTI model (models/kitti.pt; 10 Hz, 3 classes, no velocity; KITTI is CC BY-NC-SA,
# so this model is for non-commercial use) with the tracking rules chosen for it by
# cross-validation over kitti_train's sequences, never on kitti_val (docs/benchmarks.md, the
# tenth to seventeenth rounds): ogr3mot_track --config config/kitti_nmp.yaml ...
extends: tracker_kitti.yaml

classifier: nmp
model_path: ../models/kitti.pt

updater:
  node_threshold: 0.4   # paper: 0.5
  edge_threshold: 0.4   # paper: 0.5

# Detections that no track took are reported as one-frame tracks at a low score, so AMOTA's
# low-recall end counts them (thirteenth round); a track born from such a chain keeps its id
# (fourteenth round).
residual_tracks:
  report: true
  score_scale: 0.01
  keep_id_at_birth: true

# A reported id passes to the new track that continues its object within 0.35 s, gated along
# the vanished box's motion (fifteenth to seventeenth rounds).
id_continuity:
  enabled: true
  max_gap: 0.35
  predict_motion: true
