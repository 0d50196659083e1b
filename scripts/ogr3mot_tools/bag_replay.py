"""Plays a bag of scripts/make_bag.py through a running tracker pipeline in lockstep (each frame's
tf and detections, then wait for the tracks of that stamp), and scores the tracks against the
bag's ground truth with CLEAR MOT (MOTA, ID switches) in the bird's-eye plane.

Lockstep makes the result independent of the machine's speed: no frame is dropped because the
classifier is slow (the tracker's queue of one would drop it at bag speed). Pure Python and rospy,
so rostest nodes run it with Debian's interpreter."""
from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

MATCH_DISTANCE_M = 2.0  # centre distance for a ground-truth box and a track to match
SCORED_RANGE_M = 50.0   # only boxes this close to the sensor are scored (nuScenes' car range)


@dataclass
class PlanarBox:
    id: int
    label: str
    x: float
    y: float


@dataclass
class ClearMot:
    frames: int = 0
    ground_truth: int = 0
    matches: int = 0
    false_positives: int = 0
    misses: int = 0
    id_switches: int = 0

    @property
    def mota(self) -> float:
        return 1.0 - (self.misses + self.false_positives + self.id_switches) / max(1, self.ground_truth)


def clear_mot(frames: List[Tuple[List[PlanarBox], List[PlanarBox]]],
              max_distance: float = MATCH_DISTANCE_M) -> ClearMot:
    """CLEAR MOT (Bernardin & Stiefelhagen 2008) over (ground truth, tracks) per frame: matches of
    the last frame are kept while still within max_distance, the rest are paired nearest first;
    only boxes of the same class match; a ground-truth object matched to another track than the
    last time is an ID switch."""
    result = ClearMot()
    previous: Dict[int, int] = {}
    last_track: Dict[int, int] = {}

    def near(g: PlanarBox, t: PlanarBox) -> Optional[float]:
        distance = math.hypot(g.x - t.x, g.y - t.y)
        return distance if g.label == t.label and distance <= max_distance else None

    for truth, tracks in frames:
        result.frames += 1
        result.ground_truth += len(truth)
        by_id = {t.id: t for t in tracks}
        pairs: Dict[int, int] = {}
        for g in truth:
            t = by_id.get(previous.get(g.id, -1))
            if t is not None and t.id not in pairs.values() and near(g, t) is not None:
                pairs[g.id] = t.id
        candidates = sorted((d, g.id, t.id) for g in truth if g.id not in pairs for t in tracks
                            if t.id not in pairs.values() and (d := near(g, t)) is not None)
        for _, g_id, t_id in candidates:
            if g_id not in pairs and t_id not in pairs.values():
                pairs[g_id] = t_id
        for g_id, t_id in pairs.items():
            if g_id in last_track and last_track[g_id] != t_id:
                result.id_switches += 1
            last_track[g_id] = t_id
        result.matches += len(pairs)
        result.misses += len(truth) - len(pairs)
        result.false_positives += len(tracks) - len(pairs)
        previous = pairs
    return result


def planar_boxes(message, centre: Tuple[float, float], max_range: float = SCORED_RANGE_M) -> List[PlanarBox]:
    """Track3DArray (tracks or ground truth) -> boxes within max_range of centre, for scoring."""
    return [PlanarBox(t.id, t.label, t.pose.position.x, t.pose.position.y) for t in message.tracks
            if math.hypot(t.pose.position.x - centre[0], t.pose.position.y - centre[1]) <= max_range]


@dataclass
class BagFrame:
    stamp: object
    tf: list = field(default_factory=list)
    detections: object = None
    ground_truth: object = None

    def sensor_position(self) -> Tuple[float, float]:
        """Where the sensor is in the fixed frame (the frame's tf; the origin without one)."""
        for message in self.tf:
            for transform in message.transforms:
                return transform.transform.translation.x, transform.transform.translation.y
        return 0.0, 0.0


def read_bag_frames(path: str) -> List[BagFrame]:
    import rosbag

    frames: Dict[object, BagFrame] = {}
    with rosbag.Bag(path) as bag:
        for topic, message, _ in bag.read_messages(topics=["/tf", "/detections", "/ground_truth"]):
            stamp = message.transforms[0].header.stamp if topic == "/tf" else message.header.stamp
            frame = frames.setdefault(stamp, BagFrame(stamp))
            if topic == "/tf":
                frame.tf.append(message)
            elif topic == "/detections":
                frame.detections = message
            else:
                frame.ground_truth = message
    return [f for _, f in sorted(frames.items(), key=lambda item: item[0].to_sec()) if f.detections is not None]


@dataclass
class Replay:
    answered: int = 0
    frames: int = 0
    latencies_s: List[float] = field(default_factory=list)
    scored: List[Tuple[List[PlanarBox], List[PlanarBox]]] = field(default_factory=list)
    tracks: List[object] = field(default_factory=list)  # per frame played: its Track3DArray or None
    unconfirmed: int = 0  # boxes with confirmed false among the answers
    diagnostics: Dict[str, str] = field(default_factory=dict)


class LockstepPlayer:
    """Publishes /tf, <detections> and <ground_truth>; collects <tracks> and the tracker's
    diagnostics (stage latencies)."""

    def __init__(self, detections: str = "detections", tracks: str = "tracks", ground_truth: str = "ground_truth",
                 answer_timeout_s: float = 30.0) -> None:
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray
        from ogr3mot.msg import Detection3DArray, Track3DArray
        from tf2_msgs.msg import TFMessage

        self.timeout = answer_timeout_s
        self.lock = threading.Condition()
        self.answers: Dict[object, object] = {}
        self.diagnostics: Dict[str, str] = {}
        self.tf = rospy.Publisher("/tf", TFMessage, queue_size=100)
        self.detections = rospy.Publisher(detections, Detection3DArray, queue_size=10)
        self.ground_truth = rospy.Publisher(ground_truth, Track3DArray, queue_size=10)
        self.subscribers = [rospy.Subscriber(tracks, Track3DArray, self._on_tracks),
                            rospy.Subscriber("/diagnostics", DiagnosticArray, self._on_diagnostics)]

    def _on_tracks(self, message) -> None:
        with self.lock:
            self.answers[message.header.stamp] = message
            self.lock.notify_all()

    def _on_diagnostics(self, message) -> None:
        for status in message.status:
            if status.name.endswith("tracker"):
                self.diagnostics = {v.key: v.value for v in status.values}

    def wait_for_pipeline(self, timeout_s: float = 60.0) -> bool:
        deadline = time.time() + timeout_s
        while self.detections.get_num_connections() == 0 or self.tf.get_num_connections() == 0:
            if time.time() > deadline:
                return False
            time.sleep(0.1)
        time.sleep(0.5)  # the tf listener's and tracker's subscriptions settle
        return True

    def play(self, frames: List[BagFrame]) -> Replay:
        replay = Replay()
        for frame in frames:
            replay.frames += 1
            for tf in frame.tf:
                self.tf.publish(tf)
            if frame.ground_truth is not None:
                self.ground_truth.publish(frame.ground_truth)
            start = time.time()
            self.detections.publish(frame.detections)
            with self.lock:
                answered = self.lock.wait_for(lambda: frame.stamp in self.answers, timeout=self.timeout)
                tracks = self.answers.pop(frame.stamp, None)
            replay.tracks.append(tracks)
            if not answered:
                continue
            replay.answered += 1
            replay.unconfirmed += sum(not t.confirmed for t in tracks.tracks)
            replay.latencies_s.append(time.time() - start)
            if frame.ground_truth is not None:
                centre = frame.sensor_position()
                replay.scored.append((planar_boxes(frame.ground_truth, centre), planar_boxes(tracks, centre)))
        time.sleep(1.5)  # one more diagnostics period
        replay.diagnostics = dict(self.diagnostics)
        return replay


def summary(replay: Replay, mot: ClearMot) -> str:
    latencies = sorted(replay.latencies_s) or [float("nan")]
    lines = [f"{'frames answered':<24}{replay.answered}/{replay.frames}",
             f"{'MOTA':<24}{mot.mota:.3f}  (matches {mot.matches}, misses {mot.misses}, "
             f"false positives {mot.false_positives}, ground truth {mot.ground_truth}, within {SCORED_RANGE_M:.0f} m)",
             f"{'ID switches':<24}{mot.id_switches}",
             f"{'answer latency (ms)':<24}median {1000 * latencies[len(latencies) // 2]:.1f}, "
             f"max {1000 * latencies[-1]:.1f}"]
    for key in ("graph build (ms, mean)", "classify (ms, mean)", "update (ms, mean)", "frame processing (ms, mean)",
                "frame processing (ms, max)", "active tracks", "unconfirmed boxes withheld"):
        if key in replay.diagnostics:
            lines.append(f"{key:<30}{replay.diagnostics[key]}")
    return "\n".join(lines)
