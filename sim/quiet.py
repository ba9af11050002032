"""pybullet's C code prints a banner ("pybullet build time ..." on standard error, "argv[0]=" on standard
output); :func:`silenced_output` keeps it from the terminal, the REPL and ``--json`` output."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys


@contextlib.contextmanager
def silenced_output():
    """File descriptors 1 and 2 go to the null device for the duration: what C code writes there (and
    buffers) is dropped. Python's own streams are flushed first, so nothing of theirs is lost."""
    saved = []
    try:
        for stream in (sys.stdout, sys.stderr):
            stream.flush()
        saved = [(fd, os.dup(fd)) for fd in (1, 2)]
    except (OSError, ValueError, AttributeError):   # no real descriptors (captured output): nothing to hide
        for _, copy in saved:
            os.close(copy)
        yield
        return
    try:
        with open(os.devnull, "w") as null:
            for fd, _ in saved:
                os.dup2(null.fileno(), fd)
            try:
                yield
            finally:
                _flush_c_stdio()        # what C buffered goes to the null device, not to the terminal later
    finally:
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)


def _flush_c_stdio() -> None:
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass
