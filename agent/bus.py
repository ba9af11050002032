"""The bus: minidiarc's one door to Eclipse Zenoh.

This is the only module of the project that imports :mod:`zenoh`. It gives the components four things,
all scoped by agent name so that several robots can share one zenoh network:

- request/reply: a queryable on ``minidiarc/<agent>/<key>`` -- :meth:`Bus.serve`, :meth:`Bus.request`;
- events: put/subscribe on ``minidiarc/<agent>/<key>`` -- :meth:`Bus.publish`, :meth:`Bus.publisher`,
  :meth:`Bus.subscribe`;
- liveliness: a token ``minidiarc/<agent>/alive/<name>`` -- :meth:`Bus.declare_alive`,
  :meth:`Bus.watch_alive`, :meth:`Bus.alive`, :meth:`Bus.wait_alive`;
- the hub: :func:`open_router` on ``tcp/127.0.0.1:PORT``, and :func:`client_config` for the others.

Keys given to :class:`Bus` methods are *relative* to ``minidiarc/<agent>/``; chunks are names (letters,
digits, ``_``, ``-``, ``.``) and subscriptions/watches may use ``*`` and ``**`` chunks. Every payload is
a :mod:`minidiarc.agent.messages` envelope.

Design choices, each following a measured pitfall of zenoh 1.x (docs/architecture.md "Zenoh on loopback"):

- **Loopback by default.** :func:`loopback_config` turns multicast scouting off, sets explicit
  endpoints that must be on ``127.0.0.1``/``localhost`` or a unix socket (anything else raises
  :class:`~minidiarc.agent.errors.BusConfigError`), and limits links to tcp and unix sockets.
  ``Bus()`` without a config is a peer that listens nowhere: it serves everything within its process.
  Several processes meet through one hub: :func:`open_router` (a Python session in router mode; no
  zenohd is needed) and :func:`client_config` for the others. A user deploying across machines passes
  a config file of their own (:func:`config_from_file`).
- **Callbacks never block.** Every zenoh callback only puts the sample or reply on an unbounded queue
  (``indirect=False``: it runs on the zenoh thread and returns at once); queries go to zenoh's own
  channel (no Python, and so no GIL, on zenoh's thread). Handlers run on worker threads the bus owns.
  A handler's exception becomes an error reply and the service keeps serving.
- **Queries are always finalised** (``with query:``), so a caller never waits for a reply that will not
  come; replies are not consolidated (``ConsolidationMode.NONE``), so the first arrives at once.
- **A dead component fails fast.** ``request(..., require_alive=name)`` watches the component's
  liveliness token and gives up as soon as it disappears (about 1-3 ms after the holder dies), instead of
  waiting for the whole timeout. Without any queryable, zenoh itself answers "no replies" at once.
- **Close in finally.** :meth:`Bus.close` is idempotent, undeclares everything, joins the worker threads
  and closes the session; :class:`Bus` is a context manager. Never fork a process that has a bus: use
  ``subprocess`` or multiprocessing's ``spawn`` context.
"""

from __future__ import annotations

import json
import logging
import os
import queue
import random
import re
import socket
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

import zenoh
from zenoh.handlers import Callback, FifoChannel

from .errors import BusConfigError, BusError, BusTimeoutError, MessageError, MinidiarcError, RemoteError
from .messages import ERROR, Message, decode, encode, error_message

log = logging.getLogger(__name__)

ROOT = "minidiarc"
"""The first chunk of every key expression the project uses."""

DEFAULT_TIMEOUT = 5.0
"""Seconds a request waits for its reply unless told otherwise."""

MAX_TIMEOUT = 7 * 24 * 3600.0
"""The longest a request waits (a week); a longer timeout, however large, waits this long."""

LINK_PROTOCOLS = ("tcp", "unixsock-stream")
"""The only link kinds a built config enables."""

ALIVE = "alive"
"""The chunk under which liveliness tokens live: ``minidiarc/<agent>/alive/<name>``."""

_JOIN_TIMEOUT = 2.0
_QUERY_QUEUE = 1 << 16
"""Queries a service's zenoh channel holds before zenoh waits for its workers (effectively unbounded)."""
_ALIVE_CHECK_TIMEOUT = 0.5
_ALIVE_GRACE = 0.25
"""Seconds a request waits for a token its tracker has not seen before it asks the network."""


# --- configuration --------------------------------------------------------------------------------

_TCP_RE = re.compile(r"tcp/(127\.0\.0\.1|localhost):(\d{1,5})\Z")
_UNIX_RE = re.compile(r"unixsock-stream/(/[^#?\s]+)\Z")
_NAME_RE = re.compile(r"[A-Za-z0-9_.\-]+\Z")


def check_loopback_endpoint(endpoint: str) -> str:
    """``endpoint`` if it is ``tcp/127.0.0.1:PORT``, ``tcp/localhost:PORT`` or
    ``unixsock-stream//absolute/path``; otherwise :class:`BusConfigError`."""
    if not isinstance(endpoint, str):
        raise BusConfigError(f"endpoint must be a string, found {type(endpoint).__name__}")
    m = _TCP_RE.match(endpoint)
    if m:
        if not 0 <= int(m.group(2)) <= 65535:
            raise BusConfigError(f"endpoint {endpoint!r}: port {m.group(2)} is out of range 0..65535")
        return endpoint
    if _UNIX_RE.match(endpoint):
        return endpoint
    raise BusConfigError(
        f"endpoint {endpoint!r} is not loopback: expected tcp/127.0.0.1:PORT, tcp/localhost:PORT or "
        f"unixsock-stream//absolute/path (use config_from_file for a deployment across machines)")


def tcp_endpoint(port: int) -> str:
    """``tcp/127.0.0.1:PORT``."""
    if not isinstance(port, int) or isinstance(port, bool) or not 0 < port <= 65535:
        raise BusConfigError(f"port must be an integer in 1..65535, found {port!r}")
    return f"tcp/127.0.0.1:{port}"


PORT_RANGE_ENV = "MINIDIARC_PORT_RANGE"
"""``LOW-HIGH``: :func:`free_port` picks from these ports only. The test suite gives each parallel worker
a range of its own below the kernel's ephemeral ports, so neither another worker nor an outgoing
connection's local port can take a port between the check and the listener's bind."""

_handed: set[int] = set()


def free_port() -> int:
    """A TCP port on 127.0.0.1 that was free a moment ago (for tests and the launcher): any the kernel
    offers, or one of :data:`PORT_RANGE_ENV`'s not handed out before by this process."""
    span = os.environ.get(PORT_RANGE_ENV)
    if not span:
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            s.bind(("127.0.0.1", 0))
            return s.getsockname()[1]
    m = re.fullmatch(r"\s*(\d+)\s*-\s*(\d+)\s*", span)
    low, high = (int(m.group(1)), int(m.group(2))) if m else (0, -1)
    if not 0 < low <= high <= 65535:
        raise BusConfigError(f"{PORT_RANGE_ENV}={span!r}: expected LOW-HIGH, two ports in 1..65535, LOW <= HIGH")
    size = high - low + 1
    start = random.randrange(size)      # processes sharing a range (a test and its child) rarely collide
    for i in range(size):
        port = low + (start + i) % size
        if port in _handed:
            continue
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
        _handed.add(port)
        return port
    raise BusConfigError(f"no free port left in {PORT_RANGE_ENV}={span}")


def loopback_config(mode: str = "peer", listen: Iterable[str] = (), connect: Iterable[str] = (),
                    namespace: str | None = None, *, connect_wait: float | None = None) -> zenoh.Config:
    """A zenoh config that stays on this machine.

    Multicast scouting is off; ``listen`` and ``connect`` are explicit loopback endpoints (an empty
    ``listen`` means the session listens nowhere); links are limited to tcp and unix sockets; gossip
    scouting is on for peers and routers (it can only pass on these loopback locators) and off for
    clients; a router does not wait ``scouting/delay`` on open. ``namespace`` prefixes every key of the
    session (two robots, or parallel test runs). ``connect_wait`` (seconds) makes opening wait and
    retry that long for a ``connect`` endpoint to come up, so a client may start before its hub.
    """
    if mode not in ("peer", "client", "router"):
        raise BusConfigError(f"zenoh mode must be peer, client or router, found {mode!r}")
    if isinstance(listen, str) or isinstance(connect, str):
        raise BusConfigError("listen and connect take a list of endpoints, not one string")
    listen = [check_loopback_endpoint(e) for e in listen]
    connect = [check_loopback_endpoint(e) for e in connect]
    if mode == "client" and not connect:
        raise BusConfigError("a client needs a connect endpoint (the hub's), found none")
    if mode == "client" and listen:
        raise BusConfigError("a client does not listen; give listen endpoints to a peer or router")
    conf: dict[str, Any] = {
        "mode": mode,
        "listen": {"endpoints": listen},
        "connect": {"endpoints": connect},
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": mode != "client"}},
        "transport": {"link": {"protocols": list(LINK_PROTOCOLS)}},
    }
    if mode == "router":
        conf["scouting"]["delay"] = 0
    if connect_wait is not None:
        if connect_wait < 0:
            raise BusConfigError(f"connect_wait must be >= 0 seconds, found {connect_wait!r}")
        conf["connect"]["timeout_ms"] = int(connect_wait * 1000)
        conf["connect"]["exit_on_failure"] = True
        conf["connect"]["retry"] = {"period_init_ms": 50, "period_max_ms": 500,
                                    "period_increase_factor": 1.5}
    if namespace is not None:
        _check_key(namespace, "namespace")
        conf["namespace"] = namespace
    return _build(conf)


def router_config(port_or_endpoint: int | str, namespace: str | None = None) -> zenoh.Config:
    """A hub: router mode, listening on one loopback endpoint (a port means ``tcp/127.0.0.1:PORT``)."""
    return loopback_config("router", listen=[_endpoint(port_or_endpoint)], namespace=namespace)


def client_config(port_or_endpoint: int | str, namespace: str | None = None,
                  wait: float = 10.0) -> zenoh.Config:
    """A client of the hub at ``port_or_endpoint``; opening waits up to ``wait`` s for the hub to be up
    (retrying every 50-500 ms) and then fails. After a hub restart the client reconnects by itself."""
    return loopback_config("client", connect=[_endpoint(port_or_endpoint)], namespace=namespace,
                           connect_wait=wait)


def config_from_file(path: str | os.PathLike) -> zenoh.Config:
    """A user's own zenoh config file (JSON5), for a deployment across machines.

    It is taken as the user wrote it: it may name other hosts, enable multicast scouting or leave the
    listen endpoints of a peer or router at zenoh's default (all interfaces; a client listens nowhere) --
    that is the user's choice, and a warning is logged for the last two. The loopback rule of this project binds the built-in defaults, not a file
    the user passes on purpose.
    """
    p = Path(path)
    if not p.is_file():
        raise BusConfigError(f"{p}: no such zenoh config file")
    try:
        config = zenoh.Config.from_file(str(p))
    except zenoh.ZError as e:
        raise BusConfigError(f"{p}: not a valid zenoh config: {e}") from None
    info = config_json(config)
    if (info.get("scouting") or {}).get("multicast", {}).get("enabled") is not False:
        log.warning("%s: multicast scouting is enabled (zenoh's default); this session will send "
                    "UDP multicast scouting packets", p)
    if info.get("mode", "peer") != "client" and not isinstance((info.get("listen") or {}).get("endpoints"), list):
        # a client opens no listener: only a peer or a router would take zenoh's default, every interface
        log.warning("%s: no explicit listen endpoints; zenoh will listen on all interfaces", p)
    return config


def connect_within(config: zenoh.Config, seconds: float) -> zenoh.Config:
    """``config`` opening within ``seconds`` or failing: its ``connect/timeout_ms`` lowered to that (a one-off
    client such as ``minidiarc say`` should not wait a deployment's long start-up timeout on a dead router)."""
    if seconds < 0:
        raise BusConfigError(f"the wait must be >= 0 seconds, found {seconds!r}")
    given = (config_json(config).get("connect") or {}).get("timeout_ms")
    wanted = int(seconds * 1000)
    if not isinstance(given, (int, float)) or given < 0 or given > wanted:
        config.insert_json5("connect/timeout_ms", json.dumps(wanted))
    return config


def config_json(config: zenoh.Config) -> dict:
    """The whole of ``config`` as a plain dict (for inspection and tests)."""
    return json.loads(str(config))


def _endpoint(port_or_endpoint: int | str) -> str:
    if isinstance(port_or_endpoint, str):
        return check_loopback_endpoint(port_or_endpoint)
    return tcp_endpoint(port_or_endpoint)


def _build(conf: dict) -> zenoh.Config:
    try:
        return zenoh.Config.from_json5(json.dumps(conf))
    except zenoh.ZError as e:  # pragma: no cover - our dict is fixed; kept for a clear message
        raise BusConfigError(f"zenoh refused the config {conf}: {e}") from None


def _check_key(key: str, what: str = "key", wildcards: bool = False) -> str:
    if not isinstance(key, str) or not key:
        raise BusError(f"{what} must be a non-empty string, found {key!r}")
    for chunk in key.split("/"):
        if wildcards and chunk in ("*", "**"):
            continue
        if not _NAME_RE.match(chunk):
            allowed = " or a '*'/'**' chunk" if wildcards else ""
            raise BusError(f"{what} {key!r}: chunk {chunk!r} must be letters, digits, '_', '-', '.'{allowed}")
    return key


# --- worker threads -------------------------------------------------------------------------------

_STOP = object()
_DONE = object()


class _Gone:
    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name


def _join_all(threads: list[threading.Thread], timeout: float) -> None:
    """Join ``threads`` within ``timeout`` s in all; one still running is logged and left (a daemon)."""
    deadline = time.monotonic() + timeout
    for t in threads:
        if t is threading.current_thread():
            continue
        t.join(max(deadline - time.monotonic(), 0))
        if t.is_alive():
            log.warning("%s did not finish within %g s; left running (daemon)", t.name, timeout)


class _Workers:
    """``count`` threads taking items from an unbounded queue and calling ``work(item)``."""

    def __init__(self, name: str, work: Callable[[Any], None], count: int = 1):
        if count < 1:
            raise BusError(f"{name}: at least one worker thread is needed, found {count}")
        self.queue: queue.SimpleQueue = queue.SimpleQueue()
        self._work = work
        self._threads = [threading.Thread(target=self._run, name=f"{name}#{i}", daemon=True)
                         for i in range(count)]
        for t in self._threads:
            t.start()

    def _run(self):
        while True:
            item = self.queue.get()
            if item is _STOP:
                return
            try:
                self._work(item)
            except Exception:  # the worker must survive anything a handler does
                log.exception("%s: unhandled error", threading.current_thread().name)

    def stop(self, timeout: float = _JOIN_TIMEOUT) -> list:
        """Stop after the queued items; return what was queued too late to be handled."""
        for _ in self._threads:
            self.queue.put(_STOP)
        _join_all(self._threads, timeout)
        left = []
        while True:
            try:
                item = self.queue.get_nowait()
            except queue.Empty:
                return left
            if item is not _STOP:
                left.append(item)


# --- declared things ------------------------------------------------------------------------------

def _undeclare(handle, what: str) -> None:
    """Undeclare a zenoh entity; failing because the session is closing under it is logged, not raised."""
    try:
        handle.undeclare()
    except Exception as e:
        log.debug("%s: undeclare: %s", what, e)


class _Entity:
    """Something declared on a bus; closing it undeclares it. Closing the bus closes it too."""

    def __init__(self, bus: "Bus", key: str):
        self.bus, self.key = bus, key
        self._closed = False
        self._close_lock = threading.Lock()

    def close(self) -> None:
        with self._close_lock:
            if self._closed:
                return
            self._closed = True
        try:
            self._close()
        finally:
            self.bus._forget(self)

    undeclare = close

    def _close(self) -> None:  # pragma: no cover - every subclass defines it
        raise NotImplementedError

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        state = "closed" if self._closed else "open"
        return f"<{type(self).__name__} {self.key} {state}>"


Handler = Callable[[Message], "Mapping[str, Any] | None"]


class Service(_Entity):
    """A queryable answering requests on one key; see :meth:`Bus.serve`."""

    def __init__(self, bus: "Bus", key: str, handler: Handler, workers: int, sender: str):
        super().__init__(bus, key)
        if workers < 1:
            raise BusError(f"serve:{key}: at least one worker thread is needed, found {workers}")
        self._handler, self._sender = handler, sender
        self.handled = 0  # requests answered, errors included
        self._closing = False
        # zenoh's own channel, not a Python callback: a query arriving needs no GIL on zenoh's thread, and
        # the worker waits in zenoh with the GIL released (a Python queue fed from a callback made every
        # request take the GIL once more, which cost ~0.3 ms per modification in one process)
        self._queryable = bus._session.declare_queryable(key, FifoChannel(_QUERY_QUEUE))
        # the workers wait on the channel itself: a thread inside the queryable's recv() holds it
        # borrowed, and undeclaring it would fail ("Already borrowed") for as long as one waits
        self._channel = self._queryable.handler
        # one worker at a time waits in the channel, the others on a Python lock: a thread waiting in
        # zenoh's recv() wakes every few ms to check for signals, and takes the GIL each time (hundreds of
        # workers in a team's process made every request wait behind those wake-ups)
        self._receiving = threading.Lock()
        self._threads = [threading.Thread(target=self._run, name=f"serve:{key}#{i}", daemon=True)
                         for i in range(workers)]
        for t in self._threads:
            t.start()

    def _run(self) -> None:
        while True:
            try:
                with self._receiving:
                    query = self._channel.recv()
            except zenoh.ZError:          # undeclared, and every query queued before has been taken
                return
            if self._closing:             # arrived too late: finalise it, never leave a caller waiting
                self._refuse(query)
                continue
            try:
                self._answer(query)
            except Exception:  # the worker must survive anything a handler does
                log.exception("%s: unhandled error", threading.current_thread().name)

    def _refuse(self, query) -> None:
        try:
            with query:
                query.reply_err(encode(error_message(BusError(f"{self.key} is closing"))))
        except Exception as e:
            log.debug("%s: late query: %s", self.key, e)

    def _answer(self, query) -> None:
        with query:  # always finalised, whatever happens below
            try:
                payload = query.payload
                data = payload.to_bytes() if payload is not None else b""
                try:
                    request = decode(data)
                except MessageError as e:
                    log.info("%s: malformed request: %s", self.key, e)
                    query.reply_err(encode(error_message(e, "", self._sender)))
                    return
                try:
                    body = self._handler(request)
                    if body is None:
                        body = {}
                    if not isinstance(body, Mapping):
                        raise MessageError(f"the handler of {self.key} returned {type(body).__name__}, "
                                           f"expected a reply body (a dict)")
                    out = encode(request.reply(body, self._sender))
                except Exception as e:
                    if isinstance(e, MinidiarcError):
                        log.info("%s: %s request failed: %s: %s", self.key, request.kind, type(e).__name__, e)
                    else:
                        log.exception("%s: the handler of %s raised", self.key, request.kind)
                    query.reply_err(encode(request.error_reply(e, self._sender)))
                    return
                query.reply(self.key, out)
            except Exception:
                log.exception("%s: could not reply", self.key)
            finally:
                self.handled += 1

    def _close(self) -> None:
        self._closing = True
        try:   # undeclaring drops what the channel holds: refuse those first, so no caller is left waiting
            while (query := self._channel.try_recv()) is not None:
                self._refuse(query)
        except zenoh.ZError:
            pass
        _undeclare(self._queryable, self.key)   # its channel closes: the workers stop
        _join_all(self._threads, _JOIN_TIMEOUT)


class _Listening(_Entity):
    """An entity whose zenoh subscriber feeds a worker queue: closing undeclares it, then stops the workers."""

    def _close(self) -> None:
        _undeclare(self._subscriber, self.key)
        self._workers.stop()


class Subscription(_Listening):
    """A subscriber whose callback ``callback(key, message)`` runs on a worker thread; see
    :meth:`Bus.subscribe`. ``key`` is relative to ``minidiarc/<agent>/``."""

    def __init__(self, bus: "Bus", key: str, callback: Callable[[str, Message], None]):
        super().__init__(bus, key)
        self._callback = callback
        self.received = 0
        self.dropped = 0  # malformed messages, logged and dropped
        self._workers = _Workers(f"sub:{key}", self._deliver)
        try:
            self._subscriber = bus._session.declare_subscriber(
                key, Callback(self._workers.queue.put, indirect=False))
        except Exception:
            self._workers.stop()
            raise

    def _deliver(self, sample) -> None:
        key = str(sample.key_expr)
        try:
            message = decode(sample.payload.to_bytes())
        except MessageError as e:
            self.dropped += 1
            log.warning("%s: dropped a malformed event on %s: %s", self.key, key, e)
            return
        self.received += 1
        try:
            self._callback(self.bus.relative(key), message)
        except Exception:
            log.exception("%s: the subscriber callback raised on %s", self.key, key)



class Publisher(_Entity):
    """A declared publisher on one key (cheaper than :meth:`Bus.publish` for many events), which can
    also tell whether anyone subscribes -- use :meth:`wait_for_subscribers` before the first event
    when it must not be lost (declarations propagate asynchronously)."""

    def __init__(self, bus: "Bus", key: str, sender: str):
        super().__init__(bus, key)
        self._sender = sender
        self._publisher = bus._session.declare_publisher(key)

    def publish(self, kind: str, body: Mapping[str, Any] | None = None) -> Message:
        if self._closed:
            raise BusError(f"publisher {self.key} is closed")
        msg = Message(kind, body or {}, sender=self._sender)
        self._publisher.put(encode(msg))
        return msg

    @property
    def has_subscribers(self) -> bool:
        return bool(self._publisher.matching_status.matching)

    def wait_for_subscribers(self, timeout: float = 2.0) -> bool:
        """True as soon as a subscriber matches this key; False after ``timeout`` s."""
        deadline = time.monotonic() + timeout
        while not self.has_subscribers:
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.002)
        return True

    def _close(self) -> None:
        _undeclare(self._publisher, self.key)


class Token(_Entity):
    """A liveliness token: others see ``name`` alive while it is declared and its process lives."""

    def __init__(self, bus: "Bus", key: str, name: str):
        super().__init__(bus, key)
        self.name = name
        self._token = bus._session.liveliness().declare_token(key)

    def _close(self) -> None:
        _undeclare(self._token, self.key)


class Watch(_Listening):
    """A liveliness watcher; ``on_change(name, alive)`` runs on a worker thread; see
    :meth:`Bus.watch_alive`."""

    def __init__(self, bus: "Bus", key: str, on_change: Callable[[str, bool], None]):
        super().__init__(bus, key)
        self._on_change = on_change
        self._workers = _Workers(f"watch:{key}", self._deliver)
        try:
            self._subscriber = bus._session.liveliness().declare_subscriber(
                key, Callback(self._workers.queue.put, indirect=False), history=True)
        except Exception:
            self._workers.stop()
            raise

    def _deliver(self, sample) -> None:
        name = self.bus._alive_name(str(sample.key_expr))
        try:
            self._on_change(name, sample.kind == zenoh.SampleKind.PUT)
        except Exception:
            log.exception("%s: the liveliness callback raised for %s", self.key, name)



class _AliveTracker:
    """The bus's own record of live tokens, kept for fail-fast requests and :meth:`Bus.wait_alive`.

    Its callback only updates a counter under a short lock and wakes waiting requests by putting a
    marker on their queue -- nothing in it blocks.
    """

    def __init__(self, bus: "Bus"):
        self._bus = bus
        self._count: Counter[str] = Counter()
        self._waiters: dict[str, set] = {}
        self._cond = threading.Condition()
        self._subscriber = bus._session.liveliness().declare_subscriber(
            bus.key(f"{ALIVE}/**", wildcards=True), Callback(self._on_sample, indirect=False), history=True)

    def _on_sample(self, sample) -> None:
        name = self._bus._alive_name(str(sample.key_expr))
        with self._cond:
            if sample.kind == zenoh.SampleKind.PUT:
                self._count[name] += 1
                self._cond.notify_all()
                return
            self._count[name] -= 1
            if self._count[name] > 0:
                return
            del self._count[name]
            boxes = list(self._waiters.get(name, ()))
        for box in boxes:
            box.put(_Gone(name))

    def is_alive(self, name: str) -> bool:
        with self._cond:
            return self._count[name] > 0

    def add_waiter(self, name: str, box) -> None:
        with self._cond:
            self._waiters.setdefault(name, set()).add(box)

    def remove_waiter(self, name: str, box) -> None:
        with self._cond:
            boxes = self._waiters.get(name)
            if boxes is not None:
                boxes.discard(box)
                if not boxes:
                    del self._waiters[name]

    def wait(self, name: str, timeout: float) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: self._count[name] > 0, timeout)

    def close(self) -> None:
        _undeclare(self._subscriber, "alive tracker")


# --- the bus --------------------------------------------------------------------------------------

class Bus:
    """One zenoh session for one agent; all keys are scoped ``minidiarc/<agent>/...``.

    ``Bus(agent="robot")`` is a loopback peer listening nowhere: it connects the components of one
    process. Pass ``config=client_config(port)`` (or :func:`open_router` for the hub) to span processes.
    Close it (or use ``with``) in every case: a process with an open session may hang at exit.
    """

    def __init__(self, agent: str = "robot", config: zenoh.Config | None = None, *, sender: str | None = None):
        if not isinstance(agent, str) or not _NAME_RE.match(agent):
            raise BusError(f"agent name must be letters, digits, '_', '-', '.', found {agent!r}")
        if config is None:
            config = loopback_config()
        if not isinstance(config, zenoh.Config):
            raise BusConfigError(f"config must be a zenoh.Config (see loopback_config), "
                                 f"found {type(config).__name__}")
        self.agent = agent
        self.prefix = f"{ROOT}/{agent}"
        self.sender = sender if sender is not None else f"{agent}/{os.getpid()}"
        self._lock = threading.Lock()
        self._entities: list[_Entity] = []
        self._tracker: _AliveTracker | None = None
        self._closed = False
        try:
            self._session = zenoh.open(config)
        except zenoh.ZError as e:
            raise BusError(f"cannot open the zenoh session for agent {agent!r}: {e}") from None

    # --- keys -----------------------------------------------------------------------------------

    def key(self, relative: str, wildcards: bool = False) -> str:
        """``minidiarc/<agent>/<relative>``, checked."""
        return f"{self.prefix}/{_check_key(relative, wildcards=wildcards)}"

    def relative(self, key: str) -> str:
        """The part of a full key after ``minidiarc/<agent>/``."""
        head = self.prefix + "/"
        return key[len(head):] if key.startswith(head) else key

    def _alive_name(self, key: str) -> str:
        return self.relative(key)[len(ALIVE) + 1:]

    # --- request / reply ------------------------------------------------------------------------

    def serve(self, key: str, handler: Handler, *, workers: int = 1, sender: str | None = None) -> Service:
        """Answer requests on ``key``: ``handler(message) -> reply body`` runs on ``workers`` threads
        (one by default: requests are handled one at a time, in order). An exception becomes an error
        reply ``{"error": ClassName, "message": str}``; a malformed request gets an error reply naming
        the problem; the service keeps serving in every case."""
        return self._add(lambda: Service(self, self.key(key), handler, workers, sender or self.sender))

    def request(self, key: str, kind: str, body: Mapping[str, Any] | None = None, *,
                timeout: float = DEFAULT_TIMEOUT, require_alive: str | None = None,
                sender: str | None = None) -> Message:
        """Send a ``kind`` request with ``body`` to the service on ``key`` and return its reply.

        Raises :class:`BusTimeoutError` when no reply comes within ``timeout`` s -- at once when nothing
        serves the key, and, with ``require_alive=name``, as soon as the liveliness token ``name`` is
        missing or disappears; :class:`RemoteError` when the service answers with an error; and
        :class:`MessageError` when the request cannot be encoded or the reply cannot be decoded.
        """
        msg = Message(kind, body or {}, sender=sender or self.sender)
        return self._exchange(key, encode(msg), timeout, require_alive)

    def request_bytes(self, key: str, payload: bytes, *, timeout: float = DEFAULT_TIMEOUT,
                      require_alive: str | None = None) -> Message:
        """Like :meth:`request` with a ready-made payload, sent as it is (tools, and tests of how a
        service treats malformed bytes)."""
        return self._exchange(key, bytes(payload), timeout, require_alive)

    def _exchange(self, key: str, payload: bytes, timeout: float, require_alive: str | None) -> Message:
        self._check_open()
        if not timeout > 0:
            raise BusError(f"timeout must be > 0 seconds, found {timeout!r}")
        timeout = min(timeout, MAX_TIMEOUT)   # zenoh and the queues refuse huge timeouts (1e308 s)
        full = self.key(key)
        box: queue.SimpleQueue = queue.SimpleQueue()
        tracker = self._alive_tracker() if require_alive else None
        if tracker is not None:
            _check_key(require_alive, "liveliness name")
            tracker.add_waiter(require_alive, box)  # before the check: a death after it is not missed
        try:
            # a tracker just made (a client that has only now connected) may not have heard of the
            # live tokens yet: give their history a moment before asking the network
            if tracker is not None and not tracker.is_alive(require_alive) \
                    and not tracker.wait(require_alive, min(timeout, _ALIVE_GRACE)) \
                    and not self.alive(require_alive, timeout=min(timeout, _ALIVE_CHECK_TIMEOUT)):
                raise _no_reply(full, timeout, f"{require_alive} is not alive")
            self._session.get(full, Callback(box.put, lambda: box.put(_DONE), indirect=False),
                              payload=payload, timeout=timeout,
                              consolidation=zenoh.ConsolidationMode.NONE)
            deadline = time.monotonic() + timeout + 0.5  # zenoh times out first; this is a safety net
            while True:
                try:
                    item = box.get(timeout=max(deadline - time.monotonic(), 0))
                except queue.Empty:
                    raise _no_reply(full, timeout, "") from None
                if item is _DONE:
                    raise _no_reply(full, timeout, "nothing serves it, or it did not answer")
                if isinstance(item, _Gone):
                    raise _no_reply(full, timeout, f"{item.name} is gone")
                return _reply_message(item, full, timeout)
        except zenoh.ZError as e:
            raise BusError(f"request on {full} failed: {e}") from None
        finally:
            if tracker is not None:
                tracker.remove_waiter(require_alive, box)

    # --- events ---------------------------------------------------------------------------------

    def publish(self, key: str, kind: str, body: Mapping[str, Any] | None = None, *,
                sender: str | None = None) -> Message:
        """Put one event on ``key``. A subscriber declared in another process a moment ago may not be
        reached yet: use :meth:`publisher` and :meth:`Publisher.wait_for_subscribers` when that matters."""
        self._check_open()
        msg = Message(kind, body or {}, sender=sender or self.sender)
        try:
            self._session.put(self.key(key), encode(msg))
        except zenoh.ZError as e:
            raise BusError(f"publish on {self.key(key)} failed: {e}") from None
        return msg

    def publisher(self, key: str, *, sender: str | None = None) -> Publisher:
        return self._add(lambda: Publisher(self, self.key(key), sender or self.sender))

    def subscribe(self, key: str, callback: Callable[[str, Message], None]) -> Subscription:
        """Call ``callback(relative_key, message)`` on a worker thread for each event matching ``key``
        (``*``/``**`` allowed). Malformed events are logged and dropped; a callback's exception is
        logged, never propagated."""
        return self._add(lambda: Subscription(self, self.key(key, wildcards=True), callback))

    # --- liveliness -----------------------------------------------------------------------------

    def declare_alive(self, name: str) -> Token:
        """Declare ``minidiarc/<agent>/alive/<name>``; it disappears when closed or when the process dies."""
        return self._add(lambda: Token(self, self.key(f"{ALIVE}/{_check_key(name, 'liveliness name')}"), name))

    def watch_alive(self, pattern: str, on_change: Callable[[str, bool], None]) -> Watch:
        """Call ``on_change(name, alive)`` for every token matching ``pattern`` (``*``/``**`` allowed)
        that appears or disappears -- tokens alive already are reported first (history)."""
        _check_key(pattern, "liveliness pattern", wildcards=True)
        return self._add(lambda: Watch(self, self.key(f"{ALIVE}/{pattern}", wildcards=True), on_change))

    def alive(self, name: str, timeout: float = _ALIVE_CHECK_TIMEOUT) -> bool:
        """Whether the token ``name`` is alive now (asks the network; a few hundred µs on loopback)."""
        return bool(self._alive_query(_check_key(name, "liveliness name"), timeout, first=True))

    def alive_names(self, pattern: str = "**", timeout: float = _ALIVE_CHECK_TIMEOUT) -> frozenset[str]:
        """The names of the live tokens matching ``pattern``."""
        return frozenset(self._alive_query(_check_key(pattern, "liveliness pattern", True), timeout, False))

    def agents_alive(self, name: str, timeout: float = _ALIVE_CHECK_TIMEOUT) -> frozenset[str]:
        """The agents on the network (any, not only this session's) whose token ``name`` is alive: who
        answers when nobody is named (``minidiarc say`` finding the one agent that runs)."""
        keys = self._live_keys(f"{ROOT}/*/{ALIVE}/{_check_key(name, 'liveliness name')}", timeout, False)
        return frozenset(k.split("/")[1] for k in keys)

    def wait_alive(self, name: str, timeout: float = 5.0) -> bool:
        """Wait until the token ``name`` is alive; False after ``timeout`` s."""
        _check_key(name, "liveliness name")
        tracker = self._alive_tracker()
        return tracker.wait(name, 0) or self.alive(name) or tracker.wait(name, timeout)

    def _alive_query(self, rel: str, timeout: float, first: bool) -> list[str]:
        return [self._alive_name(k) for k in self._live_keys(self.key(f"{ALIVE}/{rel}", wildcards=True),
                                                             timeout, first)]

    def _live_keys(self, keyexpr: str, timeout: float, first: bool) -> list[str]:
        """The keys of the live tokens matching ``keyexpr`` (a full key expression); the first only."""
        self._check_open()
        box: queue.SimpleQueue = queue.SimpleQueue()
        try:
            self._session.liveliness().get(keyexpr, Callback(box.put, lambda: box.put(_DONE), indirect=False),
                                           timeout=timeout)
        except zenoh.ZError as e:
            raise BusError(f"liveliness query {keyexpr} failed: {e}") from None
        keys = []
        deadline = time.monotonic() + timeout + 0.5
        while True:
            try:
                item = box.get(timeout=max(deadline - time.monotonic(), 0))
            except queue.Empty:
                return keys
            if item is _DONE:
                return keys
            if item.ok is not None:
                keys.append(str(item.ok.key_expr))
                if first:
                    return keys

    def _alive_tracker(self) -> _AliveTracker:
        with self._lock:
            self._check_open()
            if self._tracker is None:
                self._tracker = _AliveTracker(self)
            return self._tracker

    # --- lifecycle ------------------------------------------------------------------------------

    def _check_open(self) -> None:
        if self._closed:
            raise BusError(f"the bus of agent {self.agent!r} is closed")

    def _add(self, make: Callable[[], _Entity]):
        self._check_open()
        try:
            entity = make()
        except zenoh.ZError as e:
            raise BusError(f"zenoh refused the declaration: {e}") from None
        with self._lock:
            self._entities.append(entity)
        return entity

    def _forget(self, entity: _Entity) -> None:
        with self._lock:
            if entity in self._entities:
                self._entities.remove(entity)

    def close(self) -> None:
        """Undeclare everything (newest first), join the worker threads, close the session.
        Idempotent."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            entities, self._entities = list(reversed(self._entities)), []
            tracker, self._tracker = self._tracker, None
        try:
            for entity in entities:
                try:
                    entity.close()
                except Exception:
                    log.exception("closing %r", entity)
            if tracker is not None:
                tracker.close()
        finally:
            try:
                self._session.close()
            except zenoh.ZError as e:
                log.warning("closing the zenoh session of %s: %s", self.agent, e)

    def __enter__(self) -> "Bus":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self):
        return f"<Bus {self.prefix} {'closed' if self._closed else 'open'}>"


def open_router(port_or_endpoint: int | str, agent: str = "router", namespace: str | None = None) -> Bus:
    """The hub of a multi-process agent: a :class:`Bus` in router mode listening on
    ``tcp/127.0.0.1:PORT`` (or the loopback endpoint given). Other processes open
    ``Bus(agent, client_config(port))``. Close it when done."""
    return Bus(agent, router_config(port_or_endpoint, namespace))


# --- replies --------------------------------------------------------------------------------------

def _no_reply(key: str, timeout: float, why: str) -> BusTimeoutError:
    err = BusTimeoutError(key, timeout)
    if why:
        err.args = (f"no reply on {key}: {why}",)
    err.reason = why
    return err


def _reply_message(reply, key: str, timeout: float) -> Message:
    sample = reply.ok
    if sample is not None:
        try:
            msg = decode(sample.payload.to_bytes())
        except MessageError as e:
            raise MessageError(f"malformed reply from {key}: {e}") from None
        if msg.kind == ERROR:
            raise _remote(msg, key)
        return msg
    data = reply.err.payload.to_bytes()
    try:
        msg = decode(data)
    except MessageError:
        # not one of ours: zenoh's own error reply, "Timeout" when the service was too slow
        text = data.decode("utf-8", "replace")
        if text.strip().lower() == "timeout":
            raise _no_reply(key, timeout, f"the service did not answer within {timeout:g} s") from None
        raise RemoteError("ZenohError", text, key) from None
    if msg.kind != ERROR:
        raise MessageError(f"malformed reply from {key}: an error reply of kind {msg.kind!r}")
    raise _remote(msg, key)


def _remote(msg: Message, key: str) -> RemoteError:
    kind = msg.body.get("error")
    text = msg.body.get("message")
    return RemoteError(kind if isinstance(kind, str) else "Error", text if isinstance(text, str) else "", key)
