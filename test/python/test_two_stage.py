"""Stage-two labelling (issue 7): when a classifier other than the oracle drives the tracker, the
graphs hold the tracks it made, and their labels follow the ground truth: a track's identity is
the object of most of its matched detections, a track of false positives has only inactive
track edges, and a fragmented object gives two tracks of the same identity."""
from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np
from conftest import REPO_ROOT
from ogr3mot_tools.sequence import Box, Detection, Frame, Sequence, write_sequence

CONFIG = REPO_ROOT / "config" / "tracker.yaml"
# Each object's detections have their own score, so a graph's detections can be told apart.
SCORE = {"A": 0.91, "B": 0.92, "C": 0.93, "ghost": 0.94}


def car(x: float, y: float, who: str) -> Detection:
    return Detection(Box((x, y, 0.0), (1.8, 4.5, 1.6), 0.0), "car", SCORE[who],
                     velocity=(4.0 if who in "AB" else 0.0, 0.0), gt_instance=None if who == "ghost" else who)


def scene() -> Sequence:
    """2 Hz. A drives along y = 0 for 6 frames, then B takes over A's path exactly (an ID switch
    for a tracker that follows motion) for 8 frames; C stands at y = -30 and is missed for 2.5 s
    (longer than termination: fragmented); a ghost of false positives stands at y = 30."""
    frames = []
    for k in range(14):
        t = 0.5 * k
        detections = [car(2.0 * t * 2, 0.0, "A" if k < 6 else "B"), car(0.0, 30.0, "ghost")]
        if k < 4 or k >= 9:
            detections.append(car(0.0, -30.0, "C"))
        frames.append(Frame(f"s-{k}", t, detections=detections))
    return Sequence("stage-two", "hand-made", True, frames)


def who(score: float) -> str:
    return next(name for name, s in SCORE.items() if abs(s - score) < 1e-6)


def test_stage_two_labels_follow_the_tracks_the_driver_made(tmp_path: Path) -> None:
    import ogr3mot_py

    path = tmp_path / "scene.json"
    write_sequence(scene(), path)
    graphs = ogr3mot_py.generate_graphs(str(path), str(CONFIG), driver="heuristic")
    assert len(graphs) == 14

    gt_name = {int(gt): who(s) for g in graphs for gt, s in zip(g["detection_gt"], g["detection_score"]) if gt >= 0}
    identity_by_frame = defaultdict(dict)  # frame -> track id -> object name ("" = false positive)
    for frame, g in enumerate(graphs):
        names = [who(s) for s in g["detection_score"]]
        for track, (track_id, gt) in enumerate(zip(g["track_ids"], g["track_gt"])):
            identity_by_frame[frame][int(track_id)] = gt_name[int(gt)] if gt >= 0 else ""
        # Every track edge is active exactly when its detection is the track's object.
        track_of_edge = g["track_node_track"][g["track_edge_track_node"]]
        for e, (track, detection) in enumerate(zip(track_of_edge, g["track_edge_detection"])):
            expected = g["track_gt"][track] >= 0 and g["track_gt"][track] == g["detection_gt"][detection]
            assert g["label_track_edge"][e] == float(expected)
        np.testing.assert_array_equal(g["label_detection"], [n != "ghost" for n in names])

    last = identity_by_frame[13]
    # The ghost's track exists, has no identity, and all its track edges were inactive.
    assert "" in last.values()
    # A's track continued on B: at frame 8 it is still A's (6 of A against 3 of B) and its edges
    # to B's detections are inactive; by frame 13 B has the majority (8 against 6).
    switched = [t for t, name in identity_by_frame[8].items() if name == "A"]
    assert len(switched) == 1 and last[switched[0]] == "B"
    g = graphs[8]
    track = list(g["track_ids"]).index(switched[0])
    edges = np.flatnonzero(g["track_node_track"][g["track_edge_track_node"]] == track)
    to_b = [e for e in edges if who(g["detection_score"][g["track_edge_detection"][e]]) == "B"]
    assert to_b and all(g["label_track_edge"][e] == 0.0 for e in to_b)
    # C's two fragments are two tracks, both of identity C.
    c_tracks = {t for frame in identity_by_frame.values() for t, name in frame.items() if name == "C"}
    assert len(c_tracks) == 2
