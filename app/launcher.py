"""The robot: every component of the architecture, started together, and a handle to talk to it.

The class is :class:`Robot`, the assembled robot; ``minidiarc.agent`` is the kernel it is built on. A robot's
``agent`` name scopes its bus keys (``minidiarc/<agent>/...``).

``Robot.start()`` builds the six components -- ``actiondb``, ``modifier``, ``goals``, ``sequencer``,
``body`` and ``nl`` (:data:`ORDER`) -- and connects them through zenoh, in one of two ways:

- **one process** (the default): every component on one shared loopback session that listens nowhere;
- **one process per component** (``processes=True``): the launcher opens a router session on
  ``tcp/127.0.0.1:<free port>`` and spawns each component with :func:`spawn_component` (``subprocess``,
  never fork) as a zenoh client of it -- or, given a zenoh config *file*, opens its own session and every
  child's with that file (a deployment's routers). A component's configuration (robot, store, scene,
  facts) is handed to the child explicitly, as JSON on its stdin (``--config -``), and the child builds
  the component with :data:`FACTORY` from it; the environment carries nothing of it.

Either way the launcher's own session talks to the components exactly as they talk to each other:
:meth:`Robot.submit` is a ``submit`` request to the goal manager, :meth:`Robot.world` a ``holds`` request
to the body. The transcript player, the REPL and the tests build on this and nothing else.

Always stop a robot (``with Robot.start() as agent:`` or ``finally: agent.stop()``): an open zenoh
session can keep a process from exiting.
"""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

from minidiarc.agent import vocabulary as V
from minidiarc.agent.bus import (Bus, check_loopback_endpoint, config_from_file, free_port, loopback_config,
                                 open_router)
from minidiarc.agent.component import Component, ComponentProcess, rpc_key
from minidiarc.agent.errors import BusConfigError, BusError, MinidiarcError
from minidiarc.agent.pool import ComponentPool
from minidiarc.agent.messages import Message
from minidiarc.agent.terms import NAME_RE, Compound, parse_term

log = logging.getLogger(__name__)

FACTORY = "minidiarc.app.launcher:build_component"
"""The factory a component's process builds it with: ``build_component(name, config)``."""

ORDER = (V.ACTIONDB, V.MODIFIER, V.GOALS, V.SEQUENCER, V.BODY, V.NL)
"""The order components start in (and stop in reverse)."""


# --- building components ------------------------------------------------------------------------------

def _actiondb(config):
    from minidiarc.components.actiondb import ActionDB
    return ActionDB(config["db"], people=config.get("people", ()))


def _modifier(config):
    from minidiarc.components.modifier import Modifier
    return Modifier()


def _goals(config):
    from minidiarc.components.goals import GoalManager
    from minidiarc.components.goals.roles import Roles
    roles = config.get("roles")
    if roles is None:
        roles = initial_roles(config.get("robot", "pr2"))
    from minidiarc.components.goals.planning import PlannerConfig
    planner = config.get("planner")
    if planner is None:             # the robot configuration's planner: engine, timeout, actors
        from minidiarc.sim.config import load_robot
        planner = load_robot(config.get("robot", "pr2")).extra.get("planner")
    return GoalManager(facts=config.get("facts", ()), roles=Roles.from_config(roles),
                       planner=PlannerConfig.from_config(planner))


def _sequencer(config):
    from minidiarc.components.sequencer import Sequencer
    return Sequencer()


def _body(config):
    from minidiarc.sim.body import Body
    return Body(robot=config.get("robot", "pr2"), scene=config.get("scene"), pace=config.get("pace"),
                gui=bool(config.get("gui", False)))


def _nl(config):
    from minidiarc.components.nl.component import Language
    return Language(people=config.get("people", ()))


BUILDERS = {V.ACTIONDB: _actiondb, V.MODIFIER: _modifier, V.GOALS: _goals, V.SEQUENCER: _sequencer,
            V.BODY: _body, V.NL: _nl}
"""The registry of components the launcher can build, by name."""


def build_component(name: str, config: Mapping[str, Any]) -> Component:
    """Component ``name`` built from ``config`` (in this process, or as :data:`FACTORY` in its own)."""
    builder = BUILDERS.get(name)
    if builder is None:
        raise BusError(f"unknown component {name!r}; components: {', '.join(BUILDERS)}")
    return builder(dict(config))


def spawn_component(factory: str, agent: str, name: str, config: Mapping[str, Any], *,
                    connect: str | None = None, zenoh_file: str | None = None,
                    wait: float = 30.0) -> ComponentProcess:
    """Start component ``name`` of ``agent`` in a process of its own (subprocess, never fork), built by
    ``factory`` from ``config`` (written to its stdin as JSON): a client of the loopback router at
    ``connect``, or a session opened with the user's ``zenoh_file``."""
    argv = [sys.executable, "-m", "minidiarc.agent.component", factory, "--agent", agent, "--name", name,
            "--config", "-"]
    if zenoh_file is not None:
        argv += ["--zenoh-config", str(zenoh_file)]
    elif connect is not None:
        argv += ["--connect", check_loopback_endpoint(connect), "--wait", str(wait)]
    else:
        raise BusError(f"component {name}: give the router to connect to or a zenoh config file")
    return ComponentProcess(popen_with_input(argv, json.dumps(dict(config))), name, agent)


def popen_with_input(argv: list[str], text: str) -> subprocess.Popen:
    """A child process that reads ``text`` on its stdin (then its end): how a child gets its configuration.
    A child that dies before it has read it is seen when it is waited for, not here."""
    popen = subprocess.Popen(argv, stdin=subprocess.PIPE, text=True, encoding="utf-8")
    try:
        popen.stdin.write(text)
        popen.stdin.close()
    except OSError:               # BrokenPipeError: it exited already; its exit code says why
        pass
    return popen


def zenoh_file_and_config(zenoh_config):
    """A ``zenoh_config`` argument (a file's path, a zenoh Config, or None) as (path or None, Config or None)."""
    if zenoh_config is None:
        return None, None
    if isinstance(zenoh_config, (str, os.PathLike)):
        return str(zenoh_config), config_from_file(zenoh_config)
    return None, zenoh_config


def initial_facts(robot: str, facts: Iterable[Compound | str] = ()) -> list[str]:
    """The robot configuration's ``facts`` (if it has any) followed by ``facts``, as canonical text."""
    from minidiarc.sim.config import load_robot
    out = [str(parse_term(f)) for f in load_robot(robot).extra.get("facts", []) or []]
    out += [str(parse_term(f) if isinstance(f, str) else f) for f in facts]
    return out


def scene_names(robot: str) -> list[str]:
    """The named scenes of a robot configuration (``scenes:``), ``default`` (its own scene) first."""
    from minidiarc.sim.config import load_robot
    return ["default", *[n for n in (load_robot(robot).extra.get("scenes") or {}) if n != "default"]]


def named_scene(robot: str, name: str) -> dict:
    """The scene overrides a robot configuration names ``name`` (``default``: none, its own scene)."""
    from minidiarc.sim.config import load_robot
    scenes = {"default": {}, **(load_robot(robot).extra.get("scenes") or {})}
    if name not in scenes:
        raise MinidiarcError(f"the {robot} robot has no scene called {name!r}; its scenes: "
                             f"{', '.join(scene_names(robot))}")
    scene = scenes[name]
    if not isinstance(scene, Mapping):
        raise MinidiarcError(f"robots/{robot}.yaml: scenes: {name}: expected a mapping of scene overrides")
    return dict(scene)


def known_people(robot: str, scene: Mapping | None, roles: Mapping | None, extra: Iterable[str] = ()) -> list[str]:
    """The people the robot knows by name: its scene's (the configuration's and the overrides'), those its
    roles name, and ``extra``; lower case, sorted."""
    from minidiarc.sim.config import load_robot
    names = set(extra)
    for sc in (load_robot(robot).scene, scene or {}):
        people = sc.get("people") if isinstance(sc, Mapping) else None
        names |= set(people or ())
    names |= set(((roles or {}).get("assigned") or {}))
    return sorted({n.lower() for n in names if isinstance(n, str) and NAME_RE.match(n.lower())})


def initial_roles(robot: str, overrides: Mapping[str, str] | None = None) -> dict | None:
    """The speakers' roles: the robot configuration's ``roles`` and ``default_role``, then ``overrides``
    (a transcript's ``roles:``), in the goal manager's JSON form; None (no access control) when the
    configuration names no roles and there are no overrides."""
    from minidiarc.components.goals.roles import Roles
    from minidiarc.sim.config import load_robot
    extra = load_robot(robot).extra
    if "roles" not in extra and "default_role" not in extra and not overrides:
        return None
    roles = Roles(dict(extra.get("roles") or {}), extra.get("default_role") or "user")
    return roles.with_overrides(overrides).to_config()


# --- results -------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class GoalResult:
    """What the goal manager answered: ``status`` (succeeded|failed|cancelled|...), the justification
    predicate, and the reply payload for the language component."""
    id: str
    goal: Compound
    status: str
    justification: Compound | None
    reply: dict = field(default_factory=dict)
    speaker: str = ""

    @property
    def ok(self) -> bool:
        return self.status == V.Status.SUCCEEDED.value

    @property
    def reason(self):
        return V.reason_of(self.justification) if self.justification is not None else None

    @classmethod
    def from_body(cls, body: Mapping[str, Any]) -> "GoalResult":
        just = body.get("justification")
        return cls(body["id"], parse_term(body["goal"]), body["status"],
                   parse_term(just) if just else None, dict(body.get("reply") or {}), body.get("speaker", ""))


# --- the robot -------------------------------------------------------------------------------------------

class Robot:
    """A running robot (every component, one process or many); build it with :meth:`start`."""

    def __init__(self, bus: Bus, config: dict, processes: bool, pool: ComponentPool | None = None):
        self.bus = bus
        self.config = config
        self.processes = processes
        self.pool = pool
        self.components: dict[str, Component] = {}
        self.children: dict[str, ComponentProcess] = {}
        self._lock = threading.Lock()
        self._stopped = False

    @classmethod
    def start(cls, robot: str = "pr2", db: str | os.PathLike | None = None, scene: Mapping | None = None,
              facts: Iterable[Compound | str] = (), processes: bool = False, zenoh_config=None,
              agent: str = "robot", pace: float | None = None, ready_timeout: float = 60.0,
              gui: bool = False, roles: Mapping[str, str] | None = None,
              people: Iterable[str] = (), pool: ComponentPool | None = None) -> "Robot":
        """Start every component and wait until they serve and the body's primitives are known.

        ``db`` is the store directory (default ``~/.local/share/minidiarc/<robot>/``, seeded from the
        shipped scripts); ``scene`` overrides the robot's default scene; ``facts`` are initial beliefs
        (after the robot configuration's own); ``zenoh_config`` replaces the in-process session's
        loopback config (one process only); ``pace`` slows the body to simulated seconds per wall second;
        ``gui`` opens the pybullet window and runs the body at real time; ``roles`` (speaker: role)
        override the robot configuration's roles (only a ``supervisor`` may change skills); ``people``
        are names the robot knows as persons besides those of its scene and roles (a transcript's speakers);
        ``pool`` (with ``processes``) runs the components in processes that ran the components of agents
        started before (:mod:`minidiarc.agent.pool`), each built anew from this agent's configuration.
        """
        from minidiarc.components.actiondb import default_db_dir
        db_dir = Path(db) if db is not None else default_db_dir(robot)
        config = {"robot": robot, "db": str(db_dir), "scene": dict(scene or {}),
                  "facts": initial_facts(robot, facts), "pace": pace if pace is not None or not gui else 1.0,
                  "gui": gui, "roles": initial_roles(robot, roles)}
        config["people"] = known_people(robot, config["scene"], config["roles"], people)
        zfile, zconf = zenoh_file_and_config(zenoh_config)
        if processes and zconf is not None and zfile is None:
            raise BusConfigError("with processes, give the zenoh config as a file: each component's "
                                 "process opens its session with it")
        if processes and zfile is not None:
            bus = Bus(agent, zconf)
            config["zenoh_file"] = zfile
        elif processes:
            port = free_port()
            bus = open_router(port, agent=agent)
            config["router"] = port
        else:
            bus = Bus(agent, zconf if zconf is not None else loopback_config())
        self = cls(bus, config, processes, pool if processes else None)
        try:
            if processes:
                for name in ORDER:
                    self.children[name] = self._spawn(name)
                for name in ORDER:
                    self.children[name].wait_ready(bus, timeout=ready_timeout)
            else:
                for name in ORDER:
                    self._start_here(name)
            self.wait_primitives(ready_timeout)
        except BaseException:
            self.stop()
            raise
        return self

    # --- components ------------------------------------------------------------------------------

    def _start_here(self, name: str) -> None:
        component = build_component(name, self.config)
        component.start(self.bus)
        self.components[name] = component

    def _spawn(self, name: str) -> ComponentProcess:
        start = spawn_component if self.pool is None else self.pool.run
        if self.config.get("zenoh_file"):
            return start(FACTORY, self.bus.agent, name, self.config, zenoh_file=self.config["zenoh_file"])
        return start(FACTORY, self.bus.agent, name, self.config, connect=f"tcp/127.0.0.1:{self.config['router']}")

    def wait_primitives(self, timeout: float = 30.0) -> list[str]:
        """Wait until the action database knows what the body can perform; return those names."""
        deadline = time.monotonic() + timeout
        last: Exception | None = None
        while time.monotonic() < deadline:
            try:
                names = self.call(V.ACTIONDB, "primitives", timeout=2.0).body["performable"]
                if names:
                    return list(names)
            except MinidiarcError as e:
                last = e
            time.sleep(0.02)
        raise BusError(f"the body's primitives did not reach the action database within {timeout:g} s"
                       + (f" ({last})" if last else ""))

    def kill(self, name: str) -> int:
        """SIGKILL a component's process (``processes=True`` only); returns its exit code."""
        child = self.children.get(name)
        if child is None:
            raise BusError(f"{name} does not run in a process of its own")
        return child.kill()

    def restart(self, name: str, timeout: float = 60.0) -> None:
        """Start ``name`` again (after it died or was killed), and wait until it serves."""
        with self._lock:
            if self.processes:
                old = self.children.get(name)
                if old is not None and old.running():
                    old.stop()
                self.children[name] = self._spawn(name)
                self.children[name].wait_ready(self.bus, timeout=timeout)
            else:
                old = self.components.pop(name, None)
                if old is not None:
                    old.stop()
                self._start_here(name)
        if name == V.BODY:
            self.wait_primitives(timeout)

    # --- talking to it ---------------------------------------------------------------------------

    def call(self, component: str, kind: str, body: Mapping[str, Any] | None = None,
             timeout: float = 10.0) -> Message:
        """A request to one component (fails fast when it is gone)."""
        return self.bus.request(rpc_key(component), kind, body, timeout=timeout, require_alive=component)

    def submit(self, goal: Compound | str, speaker: str = "", timeout: float = 600.0) -> GoalResult:
        """Give the goal manager a goal and wait for its result."""
        text = str(parse_term(goal) if isinstance(goal, str) else goal)
        reply = self.call(V.GOALS, "submit", {"goal": text, "speaker": speaker, "wait": True,
                                              "timeout": timeout}, timeout=timeout + 5.0)
        return GoalResult.from_body(reply.body)

    def hear(self, text: str, speaker: str = "brad", timeout: float = 600.0) -> dict:
        """Say ``text`` to the robot as ``speaker``: the language component understands it, the goal
        manager acts on it, and the reply comes back in English (``text``) with the goal and status."""
        return dict(self.call(V.NL, "hear", {"text": text, "speaker": speaker, "timeout": timeout},
                              timeout=timeout + 10.0).body)

    def world(self, formula: Compound | str) -> bool:
        """Ground truth in the simulator."""
        return bool(self.call(V.BODY, "holds", {"formula": str(formula)}).body["value"])

    def world_facts(self) -> frozenset[Compound]:
        return frozenset(parse_term(t) for t in self.call(V.BODY, "facts").body["facts"])

    def beliefs(self) -> frozenset[Compound]:
        return frozenset(parse_term(t) for t in self.call(V.GOALS, "beliefs").body["facts"])

    def believes(self, formula: Compound | str) -> bool:
        """Whether the goal manager believes ``formula`` (closed world: ``not(F)`` when F is not believed)."""
        return bool(self.call(V.GOALS, "believes", {"formulas": [str(formula)]}).body["values"][0])

    def snapshot(self, path: str | os.PathLike) -> Path:
        """Write a PNG picture of the scene to ``path``."""
        return Path(self.call(V.BODY, "snapshot", {"path": str(Path(path).resolve())}).body["path"])

    def script(self, name: str) -> dict:
        """The current version of a script, as a codec dict."""
        found = self.call(V.ACTIONDB, "lookup", {"name": name}).body
        if not found.get("found"):
            raise BusError(f"no script named {name!r}")
        return dict(found["script"])

    # --- stopping ---------------------------------------------------------------------------------

    def stop(self) -> None:
        """Stop every component and close the session. Idempotent."""
        with self._lock:
            stopped_already, self._stopped = self._stopped, True
        if stopped_already:
            return
        try:
            for name in reversed(ORDER):
                for part, what in ((self.children.pop(name, None), "the %s process"),
                                   (self.components.pop(name, None), "%s")):
                    if part is not None:
                        try:
                            part.stop()
                        except Exception:
                            log.exception("stopping " + what, name)
        finally:
            self.bus.close()

    def __enter__(self) -> "Robot":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
