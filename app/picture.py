"""A picture of the scene for people: the body's camera image with what it shows labelled in it.

The body answers a ``snapshot`` with a PNG and, for each object and person it sees, the top centre of
its visible pixels (``sim/picture.py``). The web console lays those labels over the image in the page;
a picture saved to a file (the REPL's ``/picture``) carries them drawn in, the same names at the same
places: a dot on the thing, a leader line up to its name on a light box, and a name that would cover
another moved up until it is clear. Drawing is Pillow's, here in the assembly: the simulator only sees.
"""

from __future__ import annotations

import io
from typing import Iterable, Mapping

from minidiarc.agent.errors import MinidiarcError

SIZE = (800, 600)
"""The size of a saved picture: four times the pixels of the body's default, so small things show."""

_INK, _PAPER, _DOT = (20, 20, 20), (255, 255, 240), (220, 40, 40)


def labelled(png: bytes, labels: Iterable[Mapping], text_size: int | None = None) -> bytes:
    """``png`` with each label (``name``, ``x``, ``y`` in pixels) drawn in; a PNG again."""
    from PIL import Image, ImageDraw, ImageFont
    try:
        image = Image.open(io.BytesIO(png)).convert("RGB")
    except OSError as e:
        raise MinidiarcError(f"the body's picture is not a PNG: {e}") from None
    size = text_size or max(12, image.height // 36)
    font = ImageFont.load_default(size=size)
    draw = ImageDraw.Draw(image)
    placed: list[tuple[int, int, int, int]] = []
    names: list[tuple] = []
    pad, gap = max(2, size // 5), max(6, size // 2)
    for label in sorted(labels, key=lambda l: -l["y"]):           # the nearest (lowest) first, as the console
        x, y, name = int(label["x"]), int(label["y"]), str(label["name"])
        left, top, right, bottom = draw.textbbox((0, 0), name, font=font)
        w, h = right - left + 2 * pad, bottom - top + 2 * pad
        bx = max(0, min(image.width - w, x - w // 2))
        by = y - gap - h
        for _ in range(24):
            if not any(bx < r and l < bx + w and by < b and t < by + h for l, t, r, b in placed):
                break
            by -= h + 2
        by = max(0, by)
        placed.append((bx, by, bx + w, by + h))
        names.append((name, bx, by, w, h, left, top))
        draw.line([(x, y), (min(max(x, bx + 2), bx + w - 2), by + h)], fill=_INK, width=max(1, size // 12))
        draw.ellipse([x - 3, y - 3, x + 3, y + 3], fill=_DOT, outline=_INK)
    for name, bx, by, w, h, left, top in names:       # the names last: no line crosses one
        draw.rectangle([bx, by, bx + w, by + h], fill=_PAPER, outline=_INK)
        draw.text((bx + pad - left, by + pad - top), name, font=font, fill=_INK)
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()
