"""A team: several robots in one scene, each its own agent, all on one zenoh network.

Each robot of a team is a whole agent under its own name on the bus (``minidiarc/<robot>/...``): its own
language component, goal manager and beliefs, modifier, sequencer and body. What they share:

- **the scene** -- every body is a view of one :class:`~minidiarc.sim.team.TeamScene` (one pybullet
  world, on one thread); a primitive step for a teammate is done by the teammate
  (:class:`~minidiarc.sim.team_body.TeamBody`);
- **the skills** (``skills: shared``, the default, as in DIARC's two-Nao demonstration) -- one store,
  served to each robot by its own action database component (:class:`SharedActionDB`), so a change
  taught to one robot is used by the others at once, and the store's versioned commits keep two
  concurrent changes through two robots from losing either. ``skills: own`` gives each robot its own
  store.

:class:`Team` starts it in one process (every session a client of one loopback router the team opens) or
with ``processes=True``: per robot a process for each of ``modifier``, ``goals``, ``sequencer``, ``nl``,
plus one process holding all the bodies (the scene) and one holding the action databases (the store).
``zenoh_config`` (a file) makes every session -- this process's and every child's -- open with that
file instead, for routers of the user's own (:func:`serve_host` is what the two host processes run).

:class:`TeamDialogue` is the person's side: who an utterance is addressed to, and who answers.
"""

from __future__ import annotations

import json
import logging
import os
import re
import subprocess
import sys
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml

from minidiarc.agent import vocabulary as V, yamlsafe
from minidiarc.agent.bus import Bus, client_config, config_from_file, free_port, open_router
from minidiarc.agent.component import Component, ComponentProcess
from minidiarc.agent.errors import BusError, MinidiarcError, ScriptFileError
from minidiarc.agent.pool import ComponentPool
from minidiarc.agent.store import ScriptStore, copy_store, seed_store, shipped_db_path
from minidiarc.agent.terms import Compound, Const, parse_term
from minidiarc.app.launcher import (FACTORY, ORDER, Robot, build_component, initial_facts, initial_roles,
                                          popen_with_input, spawn_component)
from minidiarc.components.actiondb import ActionDB

log = logging.getLogger(__name__)

SKILLS = ("shared", "own")
TEAM_KEYS = ("robots", "skills", "speaker", "scene", "db", "roles")
ROBOT_KEYS = ("kind", "place")
PER_ROBOT = (V.MODIFIER, V.GOALS, V.SEQUENCER, V.NL)
"""The components each robot runs on its own; the bodies and the action databases run in two hosts."""
HOSTS = ("bodies", "store")
HOST_PARTS = {"bodies": V.BODY, "store": V.ACTIONDB}
FRONT = "front"
"""The component a running team answers ``say`` on: ``minidiarc/<team>/front/rpc``."""
TEAM_AGENT = "team"
_NAME_RE = re.compile(r"[a-z][a-z0-9_]*\Z")


# --- the configuration ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class TeamConfig:
    """Robots by name (``kind`` is a robot configuration, ``place`` an optional ``[x, y, yaw]``)."""
    robots: Mapping[str, str]
    places: Mapping[str, tuple] = field(default_factory=dict)
    skills: str = "shared"
    speaker: str = "brad"
    scene: Mapping[str, Any] = field(default_factory=dict)
    db: str | None = None
    roles: Mapping[str, str] = field(default_factory=dict)   # speaker: role, over the robots' own

    def to_json(self) -> dict:
        return {"robots": dict(self.robots), "places": {k: list(v) for k, v in self.places.items()},
                "skills": self.skills, "speaker": self.speaker, "scene": dict(self.scene), "db": self.db,
                "roles": dict(self.roles)}

    @classmethod
    def from_json(cls, d: Mapping) -> "TeamConfig":
        return cls(dict(d["robots"]), {k: tuple(v) for k, v in (d.get("places") or {}).items()},
                   d.get("skills", "shared"), d.get("speaker", "brad"), dict(d.get("scene") or {}), d.get("db"),
                   dict(d.get("roles") or {}))


def team_config(data: Any, where: str) -> TeamConfig:
    """Check a team as YAML gives it: ``robots: {dempster: nao, shafer: {kind: nao, place: [x, y, yaw]}}``,
    ``skills: shared|own``, optional ``speaker``, ``scene``, ``db``."""
    from minidiarc.sim.config import available_robots
    if not isinstance(data, dict):
        raise ScriptFileError(where, None, f"a team is a mapping with keys {', '.join(TEAM_KEYS)}")
    for key in data:
        if key not in TEAM_KEYS:
            raise ScriptFileError(where, None, f"team: unknown key {key!r}; expected one of {', '.join(TEAM_KEYS)}")
    robots = data.get("robots")
    if not isinstance(robots, dict) or not robots:
        raise ScriptFileError(where, None, "robots: expected a mapping of robot name to kind, such as "
                                           "{dempster: nao, shafer: nao}")
    kinds, places = {}, {}
    known = available_robots()
    for name, spec in robots.items():
        if not isinstance(name, str) or not _NAME_RE.match(name) or name in V.COMPONENTS or name == "self":
            raise ScriptFileError(where, None, f"robots: {name!r} cannot name a robot (lower-case letters, "
                                               f"digits and '_', not a component's name)")
        if isinstance(spec, str):
            spec = {"kind": spec}
        if not isinstance(spec, dict) or "kind" not in spec or set(spec) - set(ROBOT_KEYS):
            raise ScriptFileError(where, None, f"robots: {name}: expected a kind ({', '.join(known)}) or "
                                               f"{{kind: K, place: [x, y, yaw]}}")
        if spec["kind"] not in known:
            raise ScriptFileError(where, None, f"robots: {name}: unknown kind {spec['kind']!r}; "
                                               f"kinds: {', '.join(known)}")
        kinds[name] = spec["kind"]
        if "place" in spec:
            p = spec["place"]
            if (not isinstance(p, list) or len(p) != 3
                    or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in p)):
                raise ScriptFileError(where, None, f"robots: {name}: place must be [x, y, yaw], found {p!r}")
            places[name] = tuple(float(v) for v in p)
    skills = data.get("skills", "shared")
    if skills not in SKILLS:
        raise ScriptFileError(where, None, f"skills: expected shared or own, found {skills!r}")
    scene = data.get("scene") or {}
    if not isinstance(scene, dict):
        raise ScriptFileError(where, None, "scene: expected a mapping")
    speaker = data.get("speaker", "brad")
    db = data.get("db")
    roles = data.get("roles") or {}
    if not isinstance(roles, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in roles.items()):
        raise ScriptFileError(where, None, "roles: expected a mapping of speaker: role, such as {laura: supervisor}")
    return TeamConfig(kinds, places, skills, str(speaker).lower(), scene,
                      str(Path(str(db)).expanduser()) if db is not None else None,
                      {k.lower(): v for k, v in roles.items()})


def load_team(path: str | os.PathLike) -> TeamConfig:
    p = Path(path)
    return team_config(yamlsafe.load(yamlsafe.read(p), str(p)), str(p))


def as_robot(formula: Compound, robot: str) -> Compound:
    """``formula`` as ``robot`` itself says it: its name becomes ``self`` (teammates keep their names)."""
    me = Const(robot)

    def walk(t):
        if t == me:
            return V.SELF
        if type(t) is Compound:
            return Compound(t.functor, tuple(walk(a) for a in t.args))
        return t
    return walk(formula)


def names_in(formula, names: Iterable[str]) -> list[str]:
    """The robot ``names`` a formula mentions, in the order they appear."""
    wanted, out = set(names), []

    def walk(t):
        if type(t) is Const and t.name in wanted and t.name not in out:
            out.append(t.name)
        elif type(t) is Compound:
            for a in t.args:
                walk(a)
    walk(formula)
    return out


# --- the shared store -----------------------------------------------------------------------------------

class SharedStore:
    """One store opened once, and the one lock its writers take, for several action databases."""

    def __init__(self, db: str | os.PathLike):
        self.db = Path(db)
        self.store = ScriptStore.open(self.db)
        self.lock = threading.RLock()

    def close(self) -> None:
        self.store.close()


class SharedActionDB(ActionDB):
    """One robot's action database over a store the team shares: its own primitives register (what its
    body can do), the team's scripts, versions and history, one writer lock for all."""

    def __init__(self, shared: SharedStore, name: str | None = None):
        super().__init__(shared.db, name)
        self.shared = shared
        self._lock = shared.lock

    def setup(self) -> None:
        self.store = self.shared.store

    def teardown(self) -> None:
        self.store = None


def _agent_types(db: Path, robots: Iterable[str]) -> None:
    """Declare the robots as agents in a store's types file, so scripts may name them."""
    from minidiarc.agent.types import load_types
    path = db / "types.yaml"
    data = load_types(path if path.is_file() else shipped_db_path() / "types.yaml").to_dict()
    missing = [r for r in robots if r not in data["constants"]]
    if missing:
        data["constants"].update({r: "agent" for r in missing})
        path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


def store_dirs(team: TeamConfig, base: Path | None) -> dict[str, Path]:
    """Where each robot's store lives: ``base`` for all (shared skills) or ``base/<robot>`` each (own);
    ``base`` is by default ``~/.local/share/minidiarc/team-<robots>/``."""
    names = list(team.robots)
    if base is None:
        base = Path.home() / ".local" / "share" / "minidiarc" / ("team-" + "-".join(names))
    return {n: Path(base) if team.skills == "shared" else Path(base) / n for n in names}


def prepare_stores(team: TeamConfig, base: Path | None, scratch: Path | None,
                   scripts: Iterable = ()) -> dict[str, Path]:
    """The store directory of each robot: one for all (shared) or one each (own). With ``scratch``, fresh
    copies of ``base`` (or the shipped scripts) there, with ``scripts`` added."""
    names = list(team.robots)
    if scratch is None:
        dirs = store_dirs(team, base)
        for d in set(dirs.values()):
            seed_store(d)
            _agent_types(d, names)
        return dirs
    scripts = list(scripts)
    dirs = {}
    for key in (["team"] if team.skills == "shared" else names):
        d = copy_store(base or shipped_db_path(), scratch / key)
        _agent_types(d, names)
        if scripts:
            with ScriptStore.open(d) as store:
                for s in scripts:
                    store.add(s, {"source": "transcript"})
        dirs[key] = d
    return {n: dirs["team"] if team.skills == "shared" else dirs[n] for n in names}


# --- the running team -----------------------------------------------------------------------------------

def _robot_config(team: TeamConfig, robot: str, db: Path, facts, roles, pace) -> dict:
    kind = team.robots[robot]
    own = [str(as_robot(parse_term(f) if isinstance(f, str) else f, robot)) for f in facts]
    return {"robot": kind, "db": str(db), "scene": dict(team.scene), "facts": initial_facts(kind, own),
            "pace": pace, "gui": False, "roles": initial_roles(kind, roles)}


class Team:
    """A running team; build it with :meth:`start`, stop it (``with``) in every case."""

    def __init__(self, team: TeamConfig, stores: dict[str, Path], processes: bool, zenoh_file: str | None):
        self.team, self.stores, self.processes, self.zenoh_file = team, stores, processes, zenoh_file
        self.agents: dict[str, Robot] = {}
        self.hub: Bus | None = None
        self.endpoint: str | None = None
        self.hosts: dict[str, subprocess.Popen] = {}
        self.pace: float | None = None
        self.pool: ComponentPool | None = None
        self._scene = None
        self._shared: list[SharedStore] = []
        self._stopped = False

    @property
    def robots(self) -> list[str]:
        return list(self.team.robots)

    @classmethod
    def start(cls, team: TeamConfig, stores: Mapping[str, Path], *, facts: Iterable = (),
              roles: Mapping[str, str] | None = None, processes: bool = False,
              zenoh_config: str | os.PathLike | None = None, listen: str | None = None, bodies: bool = True,
              pace: float | None = None, ready_timeout: float = 90.0, pool: ComponentPool | None = None) -> "Team":
        """Start every robot. ``zenoh_config``: a file every session opens with; else the team's own
        router listens on ``listen`` (a loopback endpoint; default a free port) and every session is its
        client. ``bodies=False``: the scene runs elsewhere (``minidiarc component bodies``). ``pool`` (with
        ``processes``): each robot's own components in processes that ran components of teams before."""
        zfile = str(zenoh_config) if zenoh_config is not None else None
        self = cls(team, dict(stores), processes, zfile)
        self.pace, self.pool = pace, pool
        facts = list(facts)
        try:
            if zfile is None:
                self.endpoint = listen or f"tcp/127.0.0.1:{free_port()}"
                self.hub = open_router(self.endpoint, agent=TEAM_AGENT)
            roles = {**team.roles, **(roles or {})} or None
            configs = {r: _robot_config(team, r, self.stores[r], facts, roles, pace) for r in team.robots}
            for r in team.robots:
                self.agents[r] = Robot(self._bus(r), configs[r], processes)
            if processes:
                self._spawn_all(configs, bodies)
            else:
                self._start_here(configs, bodies)
            for r in team.robots:
                self.agents[r].wait_primitives(ready_timeout)
        except BaseException:
            self.stop()
            raise
        return self

    def _zenoh(self):
        return config_from_file(self.zenoh_file) if self.zenoh_file else client_config(self.endpoint)

    def _bus(self, robot: str) -> Bus:
        return Bus(robot, self._zenoh())

    def _where(self) -> dict:
        return {"file": self.zenoh_file} if self.zenoh_file else {"connect": self.endpoint}

    def _start_here(self, configs: dict, bodies: bool) -> None:
        parts = build_host_parts(self.team, {r: a.bus for r, a in self.agents.items()},
                                 HOSTS if bodies else ("store",), {r: c["db"] for r, c in configs.items()},
                                 self.pace)
        self._scene, self._shared = parts.scene, parts.shared
        for r, agent in self.agents.items():
            for name in ORDER:
                component = parts.components.get((r, name)) or (build_component(name, configs[r])
                                                                if name in PER_ROBOT else None)
                if component is None:
                    continue
                component.start(agent.bus)
                agent.components[name] = component

    def _spawn_all(self, configs: dict, bodies: bool) -> None:
        where = self._where()
        for host in HOSTS if bodies else ("store",):
            config = {"team": self.team.to_json(), "host": host, "zenoh": where,
                      "dbs": {r: c["db"] for r, c in configs.items()}, "pace": self.pace}
            self.hosts[host] = popen_with_input([sys.executable, "-m", "minidiarc.app.team", host],
                                                json.dumps(config))
        start = spawn_component if self.pool is None else self.pool.run
        for r, agent in self.agents.items():
            for name in PER_ROBOT:
                agent.children[name] = start(FACTORY, r, name, configs[r], **_spawn_where(where))
        for r, agent in self.agents.items():
            for name in PER_ROBOT:
                agent.children[name].wait_ready(agent.bus, timeout=90.0)
            for host, popen in self.hosts.items():
                ComponentProcess(popen, HOST_PARTS[host], r).wait_ready(agent.bus, timeout=90.0)

    # --- control ------------------------------------------------------------------------------------

    def agent(self, robot: str) -> Robot:
        try:
            return self.agents[robot]
        except KeyError:
            raise BusError(f"there is no robot called {robot} in this team") from None

    def kill(self, robot: str, component: str) -> None:
        """End one robot's component: SIGKILL its process, or stop it in this process."""
        agent = self.agent(robot)
        if self.processes:
            agent.kill(component)
        else:
            c = agent.components.pop(component, None)
            if c is not None:
                c.stop()

    def stop(self) -> None:
        if self._stopped:
            return
        self._stopped = True
        try:
            for agent in self.agents.values():
                try:
                    agent.stop()
                except Exception:
                    log.exception("stopping %s", agent.bus.agent)
            for popen in self.hosts.values():
                popen.terminate()
            for popen in self.hosts.values():
                try:
                    popen.wait(10)
                except subprocess.TimeoutExpired:
                    popen.kill()
                    popen.wait()
            if self._scene is not None:
                self._scene.close()
            for s in self._shared:
                s.close()
        finally:
            if self.hub is not None:
                self.hub.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def _spawn_where(where: dict) -> dict:
    return {"zenoh_file": where["file"]} if "file" in where else {"connect": where["connect"]}


@dataclass
class HostParts:
    components: dict = field(default_factory=dict)     # (robot, component name) -> Component
    scene: Any = None
    shared: list = field(default_factory=list)


def build_host_parts(team: TeamConfig, buses: Mapping[str, Bus], hosts: Iterable[str],
                     dbs: Mapping[str, str], pace: float | None = None) -> HostParts:
    """The bodies (one shared scene) and the action databases (the shared store, or one each) of a team."""
    out = HostParts()
    hosts = tuple(hosts)
    if "bodies" in hosts:
        from minidiarc.sim.team import SceneThread
        from minidiarc.sim.team_body import TeamBody
        out.scene = SceneThread(dict(team.robots), team.places, team.scene)
        for r, kind in team.robots.items():
            out.components[(r, V.BODY)] = TeamBody(r, kind, out.scene, lambda: buses, pace=pace)
    if "store" in hosts:
        if team.skills == "shared":
            shared = SharedStore(next(iter(dbs.values())))
            out.shared.append(shared)
            for r in team.robots:
                out.components[(r, V.ACTIONDB)] = SharedActionDB(shared)
        else:
            for r in team.robots:
                out.components[(r, V.ACTIONDB)] = ActionDB(dbs[r])
    return out


def serve_host(host: str, config: Mapping, stop: threading.Event) -> None:
    """Run one host of a team (``bodies`` or ``store``) until ``stop``: a bus per robot, the part of each."""
    team = TeamConfig.from_json(config["team"])
    where = config["zenoh"]
    zconf = (lambda: config_from_file(where["file"])) if "file" in where else \
        (lambda: client_config(where["connect"], wait=30.0))
    buses: dict[str, Bus] = {}
    started: list[Component] = []
    parts = HostParts()
    try:
        for r in team.robots:
            buses[r] = Bus(r, zconf())
        parts = build_host_parts(team, buses, (host,), config.get("dbs") or {}, config.get("pace"))
        for (r, _), component in parts.components.items():
            component.start(buses[r])
            started.append(component)
        while not stop.wait(0.2):
            pass
    finally:
        for c in reversed(started):
            try:
                c.stop()
            except Exception:
                log.exception("stopping %s", c)
        if parts.scene is not None:
            parts.scene.close()
        for s in parts.shared:
            s.close()
        for b in buses.values():
            b.close()


def main(argv: list[str] | None = None) -> int:
    """``python -m minidiarc.app.team bodies|store``: a team's host, configured by the JSON on its stdin."""
    import signal
    argv = sys.argv[1:] if argv is None else argv
    logging.basicConfig(level=os.environ.get("MINIDIARC_LOG", "WARNING"),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    if len(argv) != 1 or argv[0] not in HOSTS:
        print(f"usage: python -m minidiarc.app.team {'|'.join(HOSTS)}", file=sys.stderr)
        return 2
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    try:
        config = json.loads(sys.stdin.read())
        serve_host(argv[0], config, stop)
    except (MinidiarcError, KeyError, json.JSONDecodeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
