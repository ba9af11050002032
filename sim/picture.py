"""Pictures of the world: a fixed camera and a PNG encoder.

The camera looks at the table, the robot and the people. Rendering uses ``ER_TINY_RENDERER`` (software,
works headless); the PNG is written with zlib alone (8-bit RGB, filter 0 on every row), so no imaging
library is needed. Rendering only reads the simulation.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

from minidiarc.sim.bullet import pybullet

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


def render(client, width: int, height: int, camera: str = "scene") -> tuple[bytes, np.ndarray]:
    """The named camera's view: packed RGB bytes row by row from the top, and the segmentation mask (a
    body id per pixel, -1 for the background) that comes with the same render."""
    eye, target, fov = CAMERAS[camera]
    view = client.computeViewMatrix(eye, target, (0, 0, 1))
    proj = client.computeProjectionMatrixFOV(fov=fov, aspect=width / height, nearVal=0.05, farVal=10.0)
    _, _, rgba, _, seg = client.getCameraImage(width, height, view, proj, renderer=pybullet.ER_TINY_RENDERER)
    pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    mask = np.asarray(seg, dtype=np.int64).reshape(height, width)
    return np.ascontiguousarray(pixels).tobytes(), mask


def render_rgb(client, width: int, height: int, camera: str = "scene") -> bytes:
    """The named camera's view as packed RGB bytes, row by row from the top."""
    return render(client, width, height, camera)[0]


def labels(mask: np.ndarray, bodies: dict[str, int]) -> list[dict]:
    """Where each named body shows in a picture: its visible pixels' centre (``x``, ``y``, in pixels
    from the top left) and how many pixels it covers; a body the camera cannot see has no label.
    The mask packs the link into its high bits (pybullet's ``objectUniqueId + (linkIndex+1) << 24``)."""
    ids = np.where(mask >= 0, mask & ((1 << 24) - 1), -1)
    out = []
    for name, body in bodies.items():
        ys, xs = np.nonzero(ids == body)
        if len(xs):
            out.append({"name": name, "x": int(round(float(xs.mean()))), "y": int(round(float(ys.min()))),
                        "pixels": int(len(xs))})
    return out
