"""Keeping stdout clean for machine-readable output.

pybullet prints to file descriptor 1 from C (``argv[0]=``), which would corrupt ``--json`` output.
:class:`stdout_to_stderr` points fd 1 at stderr while the simulator may run, and hands back a writer for
the real stdout; C's buffered output is flushed before fd 1 is restored, so nothing leaks at exit.
"""

from __future__ import annotations

import os
import sys


class stdout_to_stderr:
    def __enter__(self):
        sys.stdout.flush()
        self._saved = os.dup(1)
        os.dup2(2, 1)
        self.real = os.fdopen(os.dup(self._saved), "w", encoding="utf-8")
        return self.real

    def __exit__(self, *exc):
        sys.stdout.flush()
        _flush_c_stdio()
        self.real.close()
        os.dup2(self._saved, 1)
        os.close(self._saved)


def _flush_c_stdio() -> None:
    import ctypes
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass
