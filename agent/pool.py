"""A pool of component processes, each running one component after another, for a caller that starts many
agents in a row.

A pooled process is ``python -m minidiarc.agent.pool FD`` (subprocess, never fork). It reads jobs from its stdin, one
JSON line each: a component to build with a factory, the agent it belongs to, the zenoh session to open and
the configuration the factory is given (:func:`~minidiarc.agent.component.make_component`; the process's
environment is never touched, so nothing of one job reaches the next). It builds the component anew, opens the session, serves until the line
``stop`` (or until SIGTERM, SIGINT or the end of its stdin), stops the component, closes the session, and
only then writes ``stopped`` to the file descriptor ``FD`` and takes the next job. So every component of
every agent still runs in a process of its own, over zenoh, built from nothing but its configuration --
as the components of one-process agents built one after another in one process are -- while what a new
process would pay again each time (the interpreter, the imports, the files the simulator caches) is paid
once per process. A job that cannot start ends the process with an error on stderr, as a component process
would end.

:class:`ComponentPool` is the parent's side: ``run`` hands a component to an idle process of the pool (or a
new one) and returns a :class:`PooledComponent`, which the parent waits for, stops and kills as it would a
:class:`~minidiarc.agent.component.ComponentProcess`; a stopped component gives its process back.
"""

from __future__ import annotations

import json
import logging
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time
from typing import Mapping

from .bus import Bus, check_loopback_endpoint, client_config, config_from_file
from .component import ComponentProcess, load_factory, make_component, serve_component
from .errors import BusError

log = logging.getLogger(__name__)

STOP = "stop"
STOPPED = "stopped"


# --- the pooled process -----------------------------------------------------------------------------------

def _read_jobs(jobs: queue.Queue, quit: threading.Event) -> None:
    """Jobs from stdin, each with the event its ``stop`` line sets; the end of stdin stops the current
    job and the process."""
    current = threading.Event()
    for line in sys.stdin:
        line = line.strip()
        if line == STOP:
            current.set()
        elif line:
            current = threading.Event()
            jobs.put((json.loads(line), current))
    quit.set()
    current.set()
    jobs.put(None)


def _serve_job(job: Mapping, stop: threading.Event) -> None:
    component = make_component(load_factory(job["factory"]), job.get("name"), job.get("config"))
    config = (config_from_file(job["zenoh_config"]) if job.get("zenoh_config")
              else client_config(check_loopback_endpoint(job["connect"]), wait=float(job.get("wait", 10.0))))
    with Bus(job["agent"], config) as bus:
        serve_component(component, bus, stop)


def main(argv: list[str] | None = None) -> int:
    """``python -m minidiarc.agent.pool FD``: serve jobs from stdin, one after another."""
    argv = sys.argv[1:] if argv is None else argv
    logging.basicConfig(level=os.environ.get("MINIDIARC_LOG", "WARNING"),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    done = os.fdopen(int(argv[0]), "w", buffering=1)
    jobs: queue.Queue = queue.Queue()
    quit = threading.Event()
    current: list[threading.Event] = []

    def on_signal(*_):
        quit.set()
        for event in current:
            event.set()

    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, on_signal)
    threading.Thread(target=_read_jobs, args=(jobs, quit), name="pool-jobs", daemon=True).start()
    while not quit.is_set():
        try:
            item = jobs.get(timeout=0.2)    # a timed wait lets signal handlers run promptly
        except queue.Empty:
            continue
        if item is None:
            break
        job, stop = item
        current[:] = [stop]
        try:
            _serve_job(job, stop)
        except BusError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        done.write(STOPPED + "\n")
    return 0


# --- the parent's side ------------------------------------------------------------------------------------

class _Pooled:
    def __init__(self, name: str, env: Mapping[str, str] | None):
        read, write = os.pipe()
        try:
            self.popen = subprocess.Popen([sys.executable, "-m", "minidiarc.agent.pool", str(write)],
                                          stdin=subprocess.PIPE, pass_fds=(write,), text=True,
                                          env=dict(env) if env is not None else None)
        finally:
            os.close(write)
        self.done = os.fdopen(read, "r")
        self.name = name

    def alive(self) -> bool:
        return self.popen.poll() is None

    def send(self, line: str) -> bool:
        try:
            self.popen.stdin.write(line + "\n")
            self.popen.stdin.flush()
            return True
        except (BrokenPipeError, ValueError, OSError):
            return False

    def wait_stopped(self, timeout: float) -> bool:
        """Whether the process said its component stopped within ``timeout`` s."""
        ready, _, _ = select.select([self.done], [], [], timeout)
        return bool(ready) and self.done.readline().strip() == STOPPED

    def end(self, timeout: float = 5.0) -> None:
        """Close its stdin (it ends after its job, if any) and wait; kill it if it does not end in time."""
        try:
            self.popen.stdin.close()
        except OSError:
            pass
        try:
            self.popen.wait(timeout)
        except subprocess.TimeoutExpired:
            self.popen.kill()
            self.popen.wait()
        self.close_pipes()

    def close_pipes(self) -> None:
        for f in (self.popen.stdin, self.done):
            try:
                f.close()
            except OSError:
                pass


class PooledComponent(ComponentProcess):
    """A component running in a pooled process: waited for like a component process; :meth:`stop` stops
    the component and gives the process back to the pool, :meth:`kill` kills the process."""

    def __init__(self, proc: _Pooled, pool: "ComponentPool", name: str, agent: str):
        super().__init__(proc.popen, name, agent)
        self.proc, self.pool = proc, pool
        self._stopped = False

    def running(self) -> bool:
        return not self._stopped and super().running()

    def stop(self, timeout: float = 5.0) -> int:
        if self._stopped:
            return 0
        self._stopped = True
        if self.proc.alive() and self.proc.send(STOP) and self.proc.wait_stopped(timeout):
            self.pool._give_back(self.proc)
            return 0
        self.pool._forget(self.proc)
        code = ComponentProcess.stop(self, timeout)
        self.proc.close_pipes()
        return code

    def kill(self) -> int:
        self._stopped = True
        self.pool._forget(self.proc)
        code = super().kill()
        self.proc.close_pipes()
        return code


class ComponentPool:
    """The component processes of a caller that starts agents one after another (each with ``env``, by
    default this process's environment); close it (``with ComponentPool() as pool:``) to end them."""

    def __init__(self, env: Mapping[str, str] | None = None):
        self.env = env
        self._idle: dict[str, list[_Pooled]] = {}
        self._all: list[_Pooled] = []
        self._lock = threading.Lock()

    def run(self, factory: str, agent: str, name: str, config: Mapping | None = None, *,
            connect: str | None = None, zenoh_file: str | None = None, wait: float = 30.0) -> "PooledComponent":
        """Start component ``name`` of ``agent`` (built by ``factory`` from ``config``, a JSON object, if
        given) in an idle process that ran a component of that name before, or in a new one."""
        job = {"factory": factory, "agent": agent, "name": name, "wait": wait}
        if config is not None:
            job["config"] = dict(config)
        if zenoh_file is not None:
            job["zenoh_config"] = str(zenoh_file)
        elif connect is not None:
            job["connect"] = check_loopback_endpoint(connect)
        else:
            raise BusError(f"component {name}: give the router to connect to or a zenoh config file")
        line = json.dumps(job)
        while True:
            proc = self._take(name)
            if proc.send(line):
                return PooledComponent(proc, self, name, agent)
            self._forget(proc)

    def _take(self, name: str) -> _Pooled:
        with self._lock:
            idle = self._idle.get(name, [])
            while idle:
                proc = idle.pop()
                if proc.alive():
                    return proc
            proc = _Pooled(name, self.env)
            self._all.append(proc)
            return proc

    def _give_back(self, proc: _Pooled) -> None:
        with self._lock:
            self._idle.setdefault(proc.name, []).append(proc)

    def _forget(self, proc: _Pooled) -> None:
        with self._lock:
            if proc in self._all:
                self._all.remove(proc)
            for idle in self._idle.values():
                if proc in idle:
                    idle.remove(proc)

    def close(self, timeout: float = 5.0) -> None:
        """End every process (each finishes the component it runs, if any, first)."""
        with self._lock:
            pool, self._all, self._idle = self._all, [], {}
        deadline = time.monotonic() + timeout
        for proc in pool:
            proc.end(max(0.1, deadline - time.monotonic()))

    def __enter__(self) -> "ComponentPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


if __name__ == "__main__":
    sys.exit(main())
