"""Baseline trackers the learned tracker is measured against (docs/baselines.md)."""
from .ab3dmot import Ab3dmotTracker
from .centerpoint import CenterPointTracker
from .common import TrackOutput
from .simpletrack import SimpleTrackTracker

BASELINES = {
    "centerpoint": CenterPointTracker,
    "ab3dmot": Ab3dmotTracker,
    "simpletrack": SimpleTrackTracker,
}

__all__ = ["BASELINES", "Ab3dmotTracker", "CenterPointTracker", "SimpleTrackTracker", "TrackOutput"]
