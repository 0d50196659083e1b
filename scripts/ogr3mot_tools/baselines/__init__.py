"""Baseline trackers the learned tracker is measured against (docs/baselines.md)."""
from .ab3dmot import Ab3dmotTracker
from .centerpoint import CenterPointTracker
from .common import TrackOutput
from .mctrack import MCTrackTracker
from .simpletrack import SimpleTrackTracker

BASELINES = {
    "centerpoint": CenterPointTracker,
    "ab3dmot": Ab3dmotTracker,
    "simpletrack": SimpleTrackTracker,
    "mctrack": MCTrackTracker,
}

__all__ = ["BASELINES", "Ab3dmotTracker", "CenterPointTracker", "MCTrackTracker", "SimpleTrackTracker", "TrackOutput"]
