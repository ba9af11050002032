"""Waiting for a person's Ctrl-C (or a service manager's SIGTERM): how long-running commands end.

``up``, ``component`` and ``web`` serve until asked to stop; each waits here, so all three stop the same
way and return normally (their ``finally`` blocks close the zenoh sessions).
"""

from __future__ import annotations

import signal
import threading


def wait_for_interrupt() -> None:
    """Block until SIGTERM or Ctrl-C; SIGTERM's previous handler is put back afterwards."""
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        while not stop.wait(0.2):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)
