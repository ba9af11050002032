"""Helpers of the web console tests: a whole agent on a fresh store, its console and a real HTTP server
on a free loopback port; a small HTTP client on the standard library (real requests, real sockets)."""

from __future__ import annotations

import json
import time
import urllib.error
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from minidiarc.app.launcher import Robot
from minidiarc.app.web.console import Console
from minidiarc.app.web.server import WebServer
from minidiarc.agent import codec
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path

ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts" / "web"
"""Where the browser test leaves its screenshots (gitignored)."""


@dataclass
class Answer:
    status: int
    headers: dict
    body: bytes

    @property
    def json(self):
        return json.loads(self.body.decode("utf-8"))


class Client:
    """Requests to one server; a JSON ``body`` is sent as application/json unless ``raw`` is given."""

    def __init__(self, base: str, headers: dict | None = None):
        self.base = base.rstrip("/")
        self.headers = dict(headers or {})

    def request(self, method: str, path: str, body=None, *, raw: bytes | None = None,
                headers: dict | None = None, timeout: float = 120.0) -> Answer:
        data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
        h = {**self.headers, **(headers or {})}
        if body is not None and raw is None:
            h.setdefault("Content-Type", "application/json")
        req = urllib.request.Request(self.base + path, data=data, method=method, headers=h)
        opener = urllib.request.build_opener(NoRedirect)
        try:
            with opener.open(req, timeout=timeout) as r:
                return Answer(r.status, dict(r.headers), r.read())
        except urllib.error.HTTPError as e:
            return Answer(e.code, dict(e.headers), e.read())

    def get(self, path: str, **kw) -> Answer:
        return self.request("GET", path, **kw)

    def post(self, path: str, body=None, **kw) -> Answer:
        return self.request("POST", path, body, **kw)


class NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kw):
        return None


@dataclass
class Served:
    agent: Robot
    console: Console
    server: WebServer
    client: Client


def serve(tmp_path, token: str | None = None, scripts=(), **agent_options) -> Served:
    db = copy_store(shipped_db_path(), tmp_path / "db")
    if scripts:
        with ScriptStore.open(db) as store:
            for d in scripts:
                store.add(codec.from_dict(d), {"source": "test"})
    agent = Robot.start(db=db, **agent_options)
    console = server = None
    try:
        console = Console(agent.bus)
        server = WebServer(console, port=0, token=token).start()
    except BaseException:
        if console is not None:
            console.close()
        agent.stop()
        raise
    return Served(agent, console, server, Client(server.url))


def close(s: Served) -> None:
    try:
        s.server.stop()
        s.console.close()
    finally:
        s.agent.stop()


def wait_until(check, timeout: float = 20.0, every: float = 0.05):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(every)
    raise AssertionError(f"not within {timeout:g} s: {check}")
