"""Sequence frames as the ROS messages the tracker pipeline takes (docs/ros.md): detections in
the sensor frame, the tf of the ego motion (fixed frame <- sensor), and the ground truth as
Track3DArray in the fixed frame. Shared by make_bag.py and play_sequence.py; needs rospy and the
package's generated messages (source a built workspace's devel/setup.bash)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .sequence import Box, Frame

FIXED_FRAME = "odom"
SENSOR_FRAME = "base_link"


def rotation_matrix(q: tuple[float, float, float, float]) -> np.ndarray:
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def yaw_quaternion(yaw: float):
    from geometry_msgs.msg import Quaternion

    return Quaternion(0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


@dataclass
class FrameMessages:
    tf: object            # tf2_msgs/TFMessage: fixed <- sensor at the frame's stamp
    detections: object    # ogr3mot/Detection3DArray in the sensor frame
    ground_truth: object  # ogr3mot/Track3DArray in the fixed frame (id = instance number)


class FrameConverter:
    """Keeps the instance numbering of the ground truth across frames."""

    def __init__(self, fixed_frame: str = FIXED_FRAME, sensor_frame: str = SENSOR_FRAME) -> None:
        self.fixed_frame, self.sensor_frame = fixed_frame, sensor_frame
        self.instance_ids: dict[str, int] = {}

    def convert(self, frame: Frame):
        import rospy
        from geometry_msgs.msg import TransformStamped
        from ogr3mot.msg import Detection3D, Detection3DArray, Track3D, Track3DArray
        from tf2_msgs.msg import TFMessage

        stamp = rospy.Time.from_sec(frame.timestamp)
        rotation = rotation_matrix(frame.ego_rotation)
        origin = np.asarray(frame.ego_translation, dtype=float)
        ego_yaw = math.atan2(rotation[1, 0], rotation[0, 0])

        tf = TransformStamped()
        tf.header.stamp, tf.header.frame_id, tf.child_frame_id = stamp, self.fixed_frame, self.sensor_frame
        tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z = origin
        w, x, y, z = frame.ego_rotation
        tf.transform.rotation.w, tf.transform.rotation.x, tf.transform.rotation.y, tf.transform.rotation.z = w, x, y, z

        detections = Detection3DArray()
        detections.header.stamp, detections.header.frame_id = stamp, self.sensor_frame
        for d in frame.detections:
            message = Detection3D()
            centre = rotation.T @ (np.asarray(d.box.translation) - origin)
            self._fill_box(message, Box(tuple(centre), d.box.size, d.box.yaw - ego_yaw))
            if d.velocity is not None:
                vx, vy, _ = rotation.T @ np.array([d.velocity[0], d.velocity[1], 0.0])
                message.velocity.x, message.velocity.y, message.has_velocity = vx, vy, True
            message.label, message.score = d.object_class, d.score
            detections.detections.append(message)

        truth = Track3DArray()
        truth.header.stamp, truth.header.frame_id = stamp, self.fixed_frame
        for g in frame.ground_truth:
            message = Track3D()
            message.id = self.instance_ids.setdefault(g.instance, len(self.instance_ids) + 1)
            self._fill_box(message, g.box)
            if g.velocity is not None:
                message.velocity.x, message.velocity.y = g.velocity
            message.label, message.tracking_score, message.confirmed = g.object_class, 1.0, True
            truth.tracks.append(message)
        return FrameMessages(TFMessage([tf]), detections, truth)

    @staticmethod
    def _fill_box(message, box: Box) -> None:
        message.pose.position.x, message.pose.position.y, message.pose.position.z = box.translation
        message.pose.orientation = yaw_quaternion(box.yaw)
        width, length, height = box.size
        message.size.x, message.size.y, message.size.z = length, width, height
