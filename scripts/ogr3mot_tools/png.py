"""Writes an 8-bit RGB PNG from raw BGR or RGB rows with zlib alone, so ROS nodes running on
Debian's interpreter (no OpenCV or Pillow there) can save a sensor_msgs/Image."""
import struct
import zlib
from pathlib import Path


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def write_png(path: Path, width: int, height: int, pixels: bytes, step: int, bgr: bool = True) -> None:
    rows = []
    for y in range(height):
        row = bytearray(pixels[y * step:y * step + 3 * width])
        if bgr:
            row[0::3], row[2::3] = row[2::3], row[0::3]
        rows.append(b"\x00" + bytes(row))  # filter type 0 per row
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
                           + _chunk(b"IDAT", zlib.compress(b"".join(rows), 6)) + _chunk(b"IEND", b""))


def write_image_message(path: Path, image) -> None:
    """sensor_msgs/Image in bgr8 or rgb8 -> PNG."""
    if image.encoding not in ("bgr8", "rgb8"):
        raise ValueError(f"cannot save a {image.encoding} image")
    write_png(path, image.width, image.height, bytes(image.data), image.step, bgr=image.encoding == "bgr8")
