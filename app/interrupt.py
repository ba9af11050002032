"""Waiting for a person's Ctrl-C (or a service manager's SIGTERM): how long-running commands end.

``up``, ``component`` and ``web`` serve until asked to stop; each waits here, so all three stop the same
way and return normally (their ``finally`` blocks close the zenoh sessions).
"""

from __future__ import annotations

import signal
import threading


def wait_for_interrupt(ready=None) -> None:
    """Block until SIGTERM or Ctrl-C; SIGTERM's previous handler is put back afterwards. ``ready`` (the line
    saying the service is up) is called inside the wait, so a Ctrl-C right after it is read still stops the
    service normally."""
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        if ready is not None:
            ready()
        while not stop.wait(0.2):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)
