"""A World on a thread of its own.

pybullet clients are not thread-safe, so :class:`SimThread` creates its :class:`World` on one dedicated
thread and runs every call there, in order: ``submit(fn, *args)`` queues ``fn(world, *args)`` and returns
a :class:`concurrent.futures.Future`. Bus callbacks (on zenoh's threads) hand work over this way and
never touch pybullet themselves.
"""

from __future__ import annotations

import queue
import threading
from concurrent.futures import Future
from typing import Any, Callable

from minidiarc.agent.errors import SimulationError
from minidiarc.sim.world import World

_STOP = object()


class SimThread:
    """Owns one World (built with ``World(*args, **kwargs)``) and the one thread that may touch it."""

    def __init__(self, *world_args: Any, **world_kwargs: Any):
        self._jobs: queue.SimpleQueue = queue.SimpleQueue()
        self._closed = False
        self._lock = threading.Lock()
        ready: Future = Future()
        self._thread = threading.Thread(target=self._run, args=(ready, world_args, world_kwargs),
                                        name="minidiarc-sim", daemon=True)
        self._thread.start()
        ready.result()  # re-raises the World's construction error here, in the caller's thread

    @property
    def ident(self) -> int | None:
        """The thread id every pybullet call runs on."""
        return self._thread.ident

    def is_alive(self) -> bool:
        return self._thread.is_alive()

    def submit(self, fn: Callable[..., Any], *args: Any) -> Future:
        """Run ``fn(world, *args)`` on the simulation thread; the future holds its result or exception."""
        future: Future = Future()
        with self._lock:
            if self._closed:
                raise SimulationError("the simulation thread is closed")
            self._jobs.put((future, fn, args))
        return future

    def close(self, timeout: float = 10.0) -> None:
        """Finish queued work, close the World and stop the thread."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            self._jobs.put(_STOP)
        self._thread.join(timeout)

    def __enter__(self) -> "SimThread":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _make(self, *args: Any, **kwargs: Any):
        """Build what the thread owns (a subclass may own another kind of world)."""
        return World(*args, **kwargs)

    def _run(self, ready: Future, world_args, world_kwargs) -> None:
        try:
            world = self._make(*world_args, **world_kwargs)
        except BaseException as e:  # handed to the constructor's caller, not lost
            self._closed = True
            ready.set_exception(e)
            return
        ready.set_result(None)
        try:
            while True:
                job = self._jobs.get()
                if job is _STOP:
                    break
                future, fn, args = job
                if not future.set_running_or_notify_cancel():
                    continue
                try:
                    future.set_result(fn(world, *args))
                except BaseException as e:
                    future.set_exception(e)
        finally:
            world.close()
