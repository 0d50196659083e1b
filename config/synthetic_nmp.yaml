# The shipped default model (models/synthetic.pt; 2 Hz, 7 classes; trained on generated scenes
# whose detector is drawn per scene from a range, with and without velocities). Its node threshold
# was checked on a separate randomised selection set (docs/benchmarks.md, "A default model trained
# on randomised detectors"); the two tracking rules below were chosen on synthetic_train
# ("Tracking rules at 2 Hz"). The default of tracker.launch, the demo, the bags and any
# nuScenes-format input.
extends: tracker_synthetic.yaml

classifier: nmp
model_path: ../models/synthetic.pt

updater:
  node_threshold: 0.2   # paper: 0.5; a lower bar for detections lets more tracks start (+0.08 AMOTA)
  # Our deviation from the paper's two-step initialisation: a detection with a node probability
  # of 0.4 or more starts a track at once (0.5 when chosen: "Tracking rules at 2 Hz"). And a
  # track lives 3 s unmatched (paper: 3 steps at 2 Hz = 1.5 s). synthetic_train, both rules:
  # AMOTA 0.758 -> 0.889, ID switches 86 -> 30.
  birth_threshold: 0.4
  max_time_since_update: 3.0
  # A birth below 0.5 is tentative until a second detection joins it, and reported at once as an
  # unconfirmed box (report_tentative below): the devkit ranks it by its score, while the nodelet
  # keeps it off `tracks` unless ~publish_unconfirmed (chosen on two selection sets with the
  # regression bag as a constraint: docs/benchmarks.md, twenty-sixth round).
  confirm_threshold: 0.5
  # Tracks are ranked (AMOTA) by the mean node probability of their matched detections, not by
  # their mean detector score (chosen on two selection sets: docs/benchmarks.md, "Track score and
  # births of the default model").
  track_score: classifier

report_tentative: true
