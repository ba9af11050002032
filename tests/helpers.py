"""What the tests of components and of the whole robot share: starting components on a real loopback bus,
asking them, giving the goal manager goals and the language component utterances.

The bus itself is the ``bus`` fixture of ``tests/conftest.py``; the body without physics is
:class:`minidiarc.sim.scripted.ScriptedBody`, shipped beside the real one.
"""

from __future__ import annotations

import threading
import time
from contextlib import contextmanager
from pathlib import Path

from minidiarc.agent import codec
from minidiarc.app.launcher import GoalResult
from minidiarc.agent.component import rpc_key
from minidiarc.agent.store import ScriptStore
from minidiarc.components.actiondb import ActionDB
from minidiarc.components.goals import GoalManager
from minidiarc.components.goals.roles import Roles
from minidiarc.components.modifier import Modifier
from minidiarc.components.nl.component import Language
from minidiarc.components.sequencer import Sequencer
from minidiarc.sim.scripted import ScriptedBody

ASK_TIMEOUT = 10.0
"""How long one request may take: a component answers in milliseconds, so this only bounds a hang."""

GOAL_TIMEOUT = 30.0
"""How long a goal or an utterance may take: it runs a whole script, perhaps with a modification."""


@contextmanager
def started(bus, *components):
    """Start components on ``bus`` (in order), stop them (in reverse) afterwards."""
    done = []
    try:
        for c in components:
            c.start(bus)
            done.append(c)
        yield components
    finally:
        for c in reversed(done):
            c.stop()


def ask(bus, component: str, kind: str, body=None, timeout: float = ASK_TIMEOUT):
    return bus.request(rpc_key(component), kind, body, timeout=timeout, require_alive=component)


class Background:
    """A call run on a thread of its own, for a test that acts while it blocks (a goal held in a step)."""

    def __init__(self, fn, *args, **kw):
        self._box: dict = {}
        self._thread = threading.Thread(target=self._run, args=(fn, args, kw), daemon=True)
        self._thread.start()

    def _run(self, fn, args, kw):
        try:
            self._box["value"] = fn(*args, **kw)
        except BaseException as e:          # handed to the test by result()
            self._box["error"] = e

    @property
    def done(self) -> bool:
        return not self._thread.is_alive()

    def result(self, timeout: float = GOAL_TIMEOUT):
        """What the call returned (or raise what it raised), once it has finished."""
        self._thread.join(timeout)
        if self._thread.is_alive():
            raise TimeoutError(f"the call in the background did not finish within {timeout:g} s")
        if "error" in self._box:
            raise self._box["error"]
        return self._box["value"]


def wait_performable(bus, timeout: float = ASK_TIMEOUT) -> list[str]:
    """The primitives the action database has heard a body announce, once there are some."""
    deadline = time.monotonic() + timeout
    while True:
        performable = ask(bus, "actiondb", "primitives").body["performable"]
        if performable or time.monotonic() > deadline:
            return performable
        time.sleep(0.01)


def submit(bus, goal: str, speaker: str = "brad", timeout: float = GOAL_TIMEOUT, **kw) -> GoalResult:
    body = ask(bus, "goals", "submit", {"goal": goal, "speaker": speaker, **kw}, timeout=timeout).body
    return GoalResult.from_body(body)


def hear(bus, text: str, speaker: str = "brad", timeout: float = GOAL_TIMEOUT) -> dict:
    return dict(ask(bus, "nl", "hear", {"text": text, "speaker": speaker}, timeout=timeout).body)


def current(bus, name: str):
    """The current version of script ``name`` in the action database, or None."""
    found = ask(bus, "actiondb", "lookup", {"name": name}).body
    return codec.from_dict(found["script"]) if found.get("found") else None


def history(bus, name: str | None = None) -> list[dict]:
    return ask(bus, "actiondb", "history", {"name": name} if name else {}).body["records"]


def seed(db: Path, *texts: str) -> None:
    """Add scripts (script-file text) to the store in ``db`` the way a transcript brings them along."""
    with ScriptStore.open(db) as store:
        for t in texts:
            store.add(codec.loads(t), {"source": "test"})


@contextmanager
def robot(bus, db: Path, roles: Roles | None = None, facts=(), body: ScriptedBody | None = None):
    """Every component on ``bus``, with a scripted body (``body``, or one that performs everything);
    yields the body once the action database has heard what it can perform."""
    body = body or ScriptedBody()
    with started(bus, ActionDB(db), Modifier(), GoalManager(facts=list(facts), roles=roles), Sequencer(), body,
                 Language()):
        wait_performable(bus)
        yield body
