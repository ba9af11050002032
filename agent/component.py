"""Components: the parts of the architecture, each reachable over the bus under its own name.

A :class:`Component` declares its ``name`` and an explicit registry of the request kinds it answers
(:meth:`Component.requests`, a dict kind -> handler) and of the events it listens to
(:meth:`Component.subscriptions`, a dict key -> callback). Its lifecycle has one job per hook:

=================  ==============================================================================
``setup()``        the component's own preparation (open a store, build a parser); no bus traffic
``start(bus)``     ``setup``; serve ``minidiarc/<agent>/<name>/rpc``; subscribe; declare the
                   liveliness token ``minidiarc/<agent>/alive/<name>`` last, so "alive" means "ready"
``stop()``         undeclare the token, the subscriptions and the service (in that order); ``teardown``
``teardown()``     the component's own clean-up
=================  ==============================================================================

Requests are dispatched by ``kind``; an unknown kind or a malformed message gets an error reply and the
component keeps serving. Every component also answers ``ping`` (its name and the kinds it accepts).
Events a component publishes go to ``minidiarc/<agent>/<name>/events/<topic>`` (:meth:`Component.emit`).

To run one component in an OS process of its own (connected as a zenoh client to the hub on 127.0.0.1),
the launcher calls :func:`run_component_process`; the child runs ``python -m minidiarc.agent.component``
(:func:`main`). Processes are started with :mod:`subprocess`, never forked.
"""

from __future__ import annotations

import argparse
import enum
import importlib
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from typing import Any, Callable, Mapping

from .bus import Bus, Service, Subscription, Token, client_config, config_from_file, check_loopback_endpoint
from .errors import BusError, MessageError
from .messages import Message

log = logging.getLogger(__name__)

RequestHandler = Callable[[Message], "Mapping[str, Any] | None"]
EventHandler = Callable[[str, Message], None]

PING = "ping"
"""The request kind every component answers: ``{"component": name, "kinds": [...]}``."""


def rpc_key(name: str) -> str:
    """The key (relative to ``minidiarc/<agent>/``) on which component ``name`` serves requests."""
    return f"{name}/rpc"


def event_key(name: str, topic: str) -> str:
    """The key (relative to ``minidiarc/<agent>/``) of component ``name``'s events on ``topic``."""
    return f"{name}/events/{topic}"


class State(enum.Enum):
    """Where a component is in its lifecycle."""

    CREATED = "created"
    """Built; not on any bus yet."""
    RUNNING = "running"
    """Started: serving, subscribed and declared alive."""
    STOPPED = "stopped"
    """Stopped: nothing declared; may be started again."""


class Component:
    """Base of every component. Subclasses set ``name`` and override :meth:`requests` (and, if they
    listen to events, :meth:`subscriptions`), :meth:`setup` and :meth:`teardown` as needed."""

    name: str = ""
    workers: int = 1
    """Threads answering requests; one means requests are handled one at a time, in order."""

    def __init__(self, name: str | None = None):
        if name is not None:
            self.name = name
        if not self.name:
            raise BusError(f"{type(self).__name__} has no component name")
        self.bus: Bus | None = None
        self.state = State.CREATED
        self._registry: dict[str, RequestHandler] = {}
        self._service: Service | None = None
        self._subscriptions: list[Subscription] = []
        self._token: Token | None = None

    # --- what a subclass declares ---------------------------------------------------------------

    def requests(self) -> Mapping[str, RequestHandler]:
        """The request kinds this component answers: ``{"lookup": self.lookup, ...}``."""
        return {}

    def subscriptions(self) -> Mapping[str, EventHandler]:
        """The events it listens to: ``{event_key("goals", "result"): self.on_result}``, keys
        relative to ``minidiarc/<agent>/`` (``*`` and ``**`` allowed)."""
        return {}

    def setup(self) -> None:
        """Prepare the component's own state; called by :meth:`start` before any bus declaration."""

    def teardown(self) -> None:
        """Release the component's own state; called by :meth:`stop` after every bus undeclaration."""

    # --- lifecycle ------------------------------------------------------------------------------

    def start(self, bus: Bus) -> None:
        if self.state is State.RUNNING:
            raise BusError(f"component {self.name} is already running")
        registry = dict(self.requests())
        if PING in registry:
            raise BusError(f"component {self.name}: the request kind {PING!r} is reserved")
        registry[PING] = self._ping
        self._registry = registry
        self.bus = bus
        self.setup()
        try:
            self._service = bus.serve(rpc_key(self.name), self._dispatch, workers=self.workers,
                                      sender=self.sender)
            for key, callback in self.subscriptions().items():
                self._subscriptions.append(bus.subscribe(key, callback))
            self._token = bus.declare_alive(self.name)
        except Exception:
            self._undeclare()
            self.teardown()
            raise
        self.state = State.RUNNING
        log.debug("component %s started on %s", self.name, bus.prefix)

    def stop(self) -> None:
        """Idempotent."""
        if self.state is not State.RUNNING:
            return
        self.state = State.STOPPED
        try:
            self._undeclare()
        finally:
            self.teardown()

    def _undeclare(self) -> None:
        for entity in [self._token, *reversed(self._subscriptions), self._service]:
            if entity is not None:
                entity.close()
        self._token, self._subscriptions, self._service = None, [], None

    @property
    def sender(self) -> str:
        agent = self.bus.agent if self.bus is not None else "?"
        return f"{agent}/{self.name}"

    # --- talking to others ----------------------------------------------------------------------

    def call(self, component: str, kind: str, body: Mapping[str, Any] | None = None, *,
             timeout: float = 5.0) -> Message:
        """A request to another component's rpc key; fails fast if that component is gone."""
        return self._bus().request(rpc_key(component), kind, body, timeout=timeout,
                                   require_alive=component, sender=self.sender)

    def emit(self, topic: str, kind: str, body: Mapping[str, Any] | None = None) -> Message:
        """Publish an event on ``minidiarc/<agent>/<name>/events/<topic>``."""
        return self._bus().publish(event_key(self.name, topic), kind, body, sender=self.sender)

    def _bus(self) -> Bus:
        if self.bus is None or self.state is not State.RUNNING:
            raise BusError(f"component {self.name} is not running")
        return self.bus

    # --- dispatch -------------------------------------------------------------------------------

    def _dispatch(self, message: Message):
        handler = self._registry.get(message.kind)
        if handler is None:
            raise MessageError(f"component {self.name} does not accept {message.kind!r} requests; "
                               f"it accepts: {', '.join(sorted(self._registry))}")
        return handler(message)

    def _ping(self, message: Message):
        return {"component": self.name, "kinds": sorted(self._registry)}

    def __repr__(self):
        return f"<{type(self).__name__} {self.name} {self.state.value}>"


# --- one component per process --------------------------------------------------------------------

def load_factory(path: str) -> Callable[[], Component]:
    """The callable named ``"package.module:attribute"`` (a Component class or a function making one)."""
    module_name, sep, attr = path.partition(":")
    if not sep or not module_name or not attr:
        raise BusError(f"component factory must be 'package.module:name', found {path!r}")
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise BusError(f"component factory {path!r}: cannot import {module_name}: {e}") from None
    try:
        factory = getattr(module, attr)
    except AttributeError:
        raise BusError(f"component factory {path!r}: {module_name} has no {attr!r}") from None
    if not callable(factory):
        raise BusError(f"component factory {path!r} is not callable")
    return factory


def make_component(factory: Callable[..., Component], name: str | None = None,
                   config: Mapping[str, Any] | None = None) -> Component:
    """What ``factory`` builds: given a configuration, ``factory(name, config)``; else ``factory(name)``,
    or ``factory()`` without a name (a Component class). The configuration travels as an argument, never
    through the process's environment."""
    if config is not None:
        if not name:
            raise BusError("a component's configuration needs its name")
        return factory(name, config)
    return factory(name) if name else factory()


def read_config(text: str) -> dict:
    """A component's configuration from its JSON text (``--config``), or an error that says what is wrong."""
    import json
    try:
        config = json.loads(text)
    except json.JSONDecodeError as e:
        raise BusError(f"the component's configuration is not JSON: {e}") from None
    if not isinstance(config, dict):
        raise BusError(f"the component's configuration must be a JSON object, found {type(config).__name__}")
    return config


def serve_component(component: Component, bus: Bus, stop: threading.Event) -> None:
    """Start ``component`` on ``bus``, wait for ``stop``, stop it. Blocking; the bus stays open."""
    component.start(bus)
    try:
        while not stop.wait(0.2):  # a timed wait lets signal handlers run promptly
            pass
    finally:
        component.stop()


class ComponentProcess:
    """A component running in a child process; see :func:`run_component_process`."""

    def __init__(self, popen: subprocess.Popen, name: str, agent: str):
        self.popen, self.name, self.agent = popen, name, agent

    @property
    def pid(self) -> int:
        return self.popen.pid

    def running(self) -> bool:
        return self.popen.poll() is None

    def wait_ready(self, bus: Bus, timeout: float = 10.0) -> None:
        """Wait until the component's liveliness token is seen on ``bus`` (the same agent); raise
        :class:`BusError` if the process exits first or nothing is seen within ``timeout`` s."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if not self.running():
                raise BusError(f"component process {self.name or self.pid} exited with code "
                               f"{self.popen.returncode} before it was ready")
            step = min(0.1, max(deadline - time.monotonic(), 0))
            if not self.name:
                time.sleep(step)
            elif bus.wait_alive(self.name, timeout=step):
                return
        raise BusError(f"component process {self.name or self.pid} was not alive within {timeout:g} s"
                       + ("" if self.name else " (its name is unknown: pass name=)"))

    def stop(self, timeout: float = 5.0) -> int:
        """SIGTERM, then SIGKILL after ``timeout`` s; returns the exit code."""
        if self.running():
            self.popen.terminate()
            try:
                return self.popen.wait(timeout)
            except subprocess.TimeoutExpired:
                self.popen.kill()
        return self.popen.wait()

    def kill(self) -> int:
        self.popen.kill()
        return self.popen.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def run_component_process(factory_path: str, agent: str, router_endpoint: str | int, *,
                          name: str | None = None, namespace: str | None = None,
                          wait: float = 10.0, env: Mapping[str, str] | None = None,
                          stdout=None, stderr=None) -> ComponentProcess:
    """Start ``python -m minidiarc.agent.component`` in a new process (subprocess, never fork): it
    opens a zenoh client of the hub at ``router_endpoint`` (``tcp/127.0.0.1:PORT``, or the port),
    builds the component with the factory ``"package.module:name"``, starts it under ``agent`` and
    runs until SIGTERM/SIGINT. Returns at once; call :meth:`ComponentProcess.wait_ready`.
    ``name`` is the component's name, passed to the factory; without it the parent imports the factory
    to read its ``name`` attribute (a Component class has one). ``wait`` is how long the child waits
    for the hub to come up."""
    endpoint = router_endpoint if isinstance(router_endpoint, str) else f"tcp/127.0.0.1:{router_endpoint}"
    check_loopback_endpoint(endpoint)
    argv = [sys.executable, "-m", "minidiarc.agent.component", factory_path,
            "--agent", agent, "--connect", endpoint, "--wait", str(wait)]
    if name is not None:
        argv += ["--name", name]
    if namespace is not None:
        argv += ["--namespace", namespace]
    popen = subprocess.Popen(argv, env=dict(env) if env is not None else None, stdin=subprocess.DEVNULL,
                             stdout=stdout, stderr=stderr)
    guessed = name or _factory_name(factory_path)
    return ComponentProcess(popen, guessed, agent)


def _factory_name(path: str) -> str:
    """The ``name`` attribute of the factory (a Component class has one), or "" when unknown."""
    try:
        factory = load_factory(path)
    except BusError:
        return ""
    name = getattr(factory, "name", "")
    return name if isinstance(name, str) else ""


def main(argv: list[str] | None = None) -> int:
    """``python -m minidiarc.agent.component FACTORY --agent A [--name N [--config JSON|-]]
    (--connect ENDPOINT | --zenoh-config FILE)``."""
    parser = argparse.ArgumentParser(prog="python -m minidiarc.agent.component",
                                     description="Run one minidiarc component in this process.")
    parser.add_argument("factory", help="package.module:name of a Component class or factory")
    parser.add_argument("--agent", default="robot")
    parser.add_argument("--name", help="the component's name (passed to the factory)")
    parser.add_argument("--config", help="the component's configuration as JSON, passed to the factory with "
                                         "the name ('-': read it from stdin)")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--connect", help="the hub's loopback endpoint, tcp/127.0.0.1:PORT")
    where.add_argument("--zenoh-config", help="a zenoh config file of your own")
    parser.add_argument("--namespace")
    parser.add_argument("--wait", type=float, default=10.0, help="seconds to wait for the hub")
    args = parser.parse_args(argv)
    logging.basicConfig(level=os.environ.get("MINIDIARC_LOG", "WARNING"),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    try:
        factory = load_factory(args.factory)
        config = None
        if args.config is not None:
            config = read_config(sys.stdin.read() if args.config == "-" else args.config)
        component = make_component(factory, args.name, config)
        config = (config_from_file(args.zenoh_config) if args.zenoh_config
                  else client_config(args.connect, args.namespace, wait=args.wait))
        with Bus(args.agent, config) as bus:
            serve_component(component, bus, stop)
    except BusError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
