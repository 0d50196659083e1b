# ogr3mot pipeline parameters (CLI --config and the tracker nodelet's ~config_file).
# Times are seconds and distances metres, so one file serves 2 Hz, 10 Hz and 20 Hz input.
# This file: nuScenes-like detectors with velocity (CenterPoint, MEGVII), 7 classes.

window_frames: 3              # T, frames in the graph (paper: 3)
reset_on_jump_back: 1.0       # a frame this much older than the last resets the tracker
output_coasting_tracks: true  # also report tracks not matched in the newest frame (docs/benchmarks.md)
held_back_score_scale: 1.0    # ours: coasting and preliminary outputs' tracking_score times this
report_tentative: false       # ours: tentative births reported at once, flagged unconfirmed
min_score: 0.0                # detections below this score never reach the graph
residual_tracks:              # ours: the detections no track took, as low-score tracks (docs/parameters.md)
  report: false
  score_scale: 0.01           # their tracking_score: mean score times this
  score: detection            # detection | classifier | geometric, as updater.track_score
  keep_id_at_birth: false     # a track born from a residual preliminary keeps the residual's id
id_continuity:                # ours: a new id takes a vanished reported id nearby (docs/parameters.md)
  enabled: false
  max_gap: 0.35               # s an id may be unreported and still pass on
  predict_motion: false       # gate centred on the vanished box moved at its last velocity
validator:                    # implausible detections are rejected (counted: out_of_bounds)
  max_range: 500.0            # m from the ego
  max_box_size: 50.0          # m, any box dimension
  max_speed: 100.0            # m/s, detector velocity
budget:                       # per-frame work bound (docs/reliability.md); cuts are counted
  max_detections_per_class: 250  # beyond it a class's lowest scores go (over_budget)
  max_detections_per_frame: 500  # and beyond this, all classes together
  max_edges_per_node: 64      # edges of a node to one other frame, the nearest kept
  max_tracks: 500             # live tracks; a birth beyond is refused (births_over_budget)

classifier: heuristic         # heuristic | oracle (needs ground truth) | nmp
model_path: ""                # TorchScript model for nmp (relative to this file)
device: cuda                  # cuda | cpu; cuda falls back to cpu without a GPU
cpu_threads: 1                # threads of the NMP classifier on the CPU (libtorch and BLAS, process-wide)
cuda_graphs: true             # NMP on CUDA: replay one captured CUDA graph per size bucket (docs/benchmarks.md)
cuda_precision: fp32          # NMP on CUDA: fp32 | tf32 (TF32 matrix products: faster, scores differ ~1e-3)

graph:
  use_velocity: true                 # false for detectors without velocity (PointRCNN)
  track_edges_same_class_only: true  # our addition: nuScenes forbids class changes
  gate_track_edges: true             # our addition: classes.*.track_edge_gate

updater:
  matching: algorithm1          # algorithm1 (paper) | naive (ablation: newest-frame track edges) | mpn (baseline)
  track_score: detection        # tracking_score from: detection (mean detector score) | classifier | geometric
  node_threshold: 0.5           # paper: active at >= 0.5
  edge_threshold: 0.5
  birth_threshold: 1.0          # ours: above this a detection starts a track at once (1 = paper's two steps)
  output_preliminary: false     # ours: also report preliminary detections (under their future track id)
  max_time_since_update: 1.5    # termination (paper: 3 steps at 2 Hz = 1.5 s)
  max_candidates_per_frame: 6   # bounds Algorithm 1's exhaustive search
  seed: 0                       # random tie-break of Algorithm 1

cross_class_duplicates:        # the paper's failure case (iii), off by default (docs/benchmarks.md)
  suppress: false               # drop the lower-scored of two detections of different classes ...
  max_distance: 1.0             # ... whose centres are closer than this (m)

heuristic:
  min_active_score: 0.3         # heuristic classifier: detections at or above are active

# Graph truncation per class: a detection edge exists within max_speed * dt + detection_margin
# (bird's-eye distance); a track edge within track_edge_gate. Optional per class:
# birth_threshold (updater.birth_threshold for that class only).
classes:
  car:        {max_speed: 20.0, detection_margin: 2.0, track_edge_gate: 4.0}
  bus:        {max_speed: 15.0, detection_margin: 3.0, track_edge_gate: 5.0}
  truck:      {max_speed: 20.0, detection_margin: 3.0, track_edge_gate: 5.0}
  trailer:    {max_speed: 15.0, detection_margin: 3.0, track_edge_gate: 5.0}
  motorcycle: {max_speed: 20.0, detection_margin: 1.5, track_edge_gate: 3.0}
  bicycle:    {max_speed: 10.0, detection_margin: 1.5, track_edge_gate: 2.5}
  pedestrian: {max_speed: 3.0,  detection_margin: 1.0, track_edge_gate: 1.5}

kalman_noise_file: kalman_noise_default.yaml
