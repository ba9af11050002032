"""Pictures of the world: a fixed camera and a PNG encoder.

The camera looks at the table, the robot and the people. Rendering uses ``ER_TINY_RENDERER`` (software,
works headless); the PNG is written with zlib alone (8-bit RGB, filter 0 on every row), so no imaging
library is needed. Rendering only reads the simulation.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pybullet

CAMERA_EYE = (-0.4, 2.0, 1.5)        # across the table from the people, above it
CAMERA_TARGET = (-0.55, -0.2, 0.55)  # between the robot's end of the table and brad
CAMERA_FOV = 55.0

#: named views (eye, target, field of view); a robot configuration's ``camera`` key picks one
CAMERAS = {"scene": (CAMERA_EYE, CAMERA_TARGET, CAMERA_FOV),
           "table": ((0.35, 0.0, 1.45), (-0.2, 0.02, 0.62), 50.0)}   # the table top seen from across it


def encode_png(width: int, height: int, rgb: bytes) -> bytes:
    """A PNG of ``height`` rows of ``width`` RGB pixels (``rgb`` holds ``3*width*height`` bytes)."""
    if len(rgb) != 3 * width * height:
        raise ValueError(f"expected {3 * width * height} bytes of RGB for {width}x{height}, got {len(rgb)}")
    stride = 3 * width
    raw = b"".join(b"\x00" + rgb[r * stride:(r + 1) * stride] for r in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6))
            + chunk(b"IEND", b""))


def render_rgb(client, width: int, height: int, camera: str = "scene") -> bytes:
    """The view of the named camera as packed RGB bytes, row by row from the top."""
    eye, target, fov = CAMERAS[camera]
    view = client.computeViewMatrix(eye, target, (0, 0, 1))
    proj = client.computeProjectionMatrixFOV(fov=fov, aspect=width / height, nearVal=0.05, farVal=10.0)
    _, _, rgba, _, _ = client.getCameraImage(width, height, view, proj, renderer=pybullet.ER_TINY_RENDERER)
    pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    return np.ascontiguousarray(pixels).tobytes()
