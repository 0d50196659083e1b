# ogr3mot pipeline parameters (CLI --config and the tracker nodel_file).
# Times are seconds and distances metres, so one file serves 2 Hz, 10 Hz and 20 Hz input.
# This file: nuScenes-like detectors with velocity (CenterPoint, MEGVII), 7 classes.

window_frames: 3              # T, frames in the graph (paper: 3)
reset_on_jump_back: 1.0       # a frame this much older than the last resets the track.3         # heuristic classifier: detections at or above are active

? Graph truncation per class: a detection edge exists within max_speed * dt + detection_margin
# (bird's-eye distance); a track edge within track_edge_gate.
classes:
  car:        {max_speed: 20.0, detection_margin: 2.0, track_edge_gate: 4.0}
  bus:        {max_speed: 15.0, detection_margin: 3.0, track_edge_gate: 5.0}
  truck:      {max_speed: 20.0, detection_margin: 3.0, track_edge_gate: 5.0}
  trailer:    {max_speed: 15.0, detection_margin: 3.0, track_edge_gate: 5.0}
  motorcycle: {max_speed: 20.0, detection_margin: 1.5, track_edge_gate: 3.0}
  bicycle:    {max_speed: 10.0, detection_margin: 1.5, track_edge_gate: 2.5}
  pedestrian: {max_speed: 3.0,  detection_margin: 1.0, track_edge_gate: 1.5}

