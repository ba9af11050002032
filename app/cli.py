"""The ``minidiarc`` command line (the contract: docs/architecture.md "The command line").

Each subcommand is a function registered in :data:`COMMANDS` (an explicit table) that returns an exit
code; every :class:`MinidiarcError` becomes one line ``error: ...`` and a non-zero exit, never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from rich.console import Console

from minidiarc.app.interrupt import wait_for_interrupt
from minidiarc.app.stores import given_store, given_team_stores
from minidiarc.agent.errors import MinidiarcError

console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)


def fail(message: str) -> int:
    err_console.print(f"error: {message}", markup=False, soft_wrap=True)
    return 1


# --- modify -----------------------------------------------------------------------------------------

def cmd_modify(args) -> int:
    from minidiarc.app.describe import change_line
    from minidiarc.agent.modification import parse_modification
    from minidiarc.agent.store import ScriptStore
    predicates = list(args.predicates)
    if args.from_file:
        predicates += _lines(args.from_file)
    if not predicates:
        return fail("no modification predicate given (as arguments or with --from FILE)")
    failed = 0
    with ScriptStore.open(given_store(args.db)) as store:
        for text in predicates:
            try:
                outcome = store.modify(parse_modification(text), {"source": "minidiarc modify"})
            except MinidiarcError as e:
                failed += 1
                err_console.print(f"error: {text}: {e}", markup=False, soft_wrap=True)
                continue
            console.print(change_line(outcome), markup=False, soft_wrap=True)
    return 1 if failed else 0


def _lines(path: str) -> list[str]:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise MinidiarcError(f"cannot read {path}: {e.strerror}") from None
    return [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]


# --- scripts ----------------------------------------------------------------------------------------

def cmd_scripts(args) -> int:
    from minidiarc.agent import codec
    from minidiarc.app.describe import script_table
    from minidiarc.agent.store import ScriptStore, shipped_db_path
    db = given_store(args.db) if args.db else shipped_db_path()
    if args.action == "export":
        return _export(args, db)
    if args.pddl or args.goal or args.fact or args.world:
        return fail(f"--pddl, --goal, --fact and --world go with 'scripts export', not 'scripts {args.action}'")
    with ScriptStore.open(db, writable=False) as store:
        if args.action == "list":
            if args.name:
                return fail("'scripts list' takes no NAME")
            for name in store.names():
                s = store.lookup(name)
                kind = "primitive" if s.primitive else f"{len(s.steps)} step(s)"
                n = len(store.live_versions(name))
                versions = f", {n} versions" if n > 1 else ""
                console.print(f"{s.head}  [{kind}{versions}]", markup=False)
            return 0
        if not args.name:
            return fail("'scripts show' needs the NAME of a script")
        if args.name not in store:
            import difflib
            close = difflib.get_close_matches(args.name, store.names(), n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            return fail(f"no script named {args.name!r} in {db}{hint}")
        versions = store.live_versions(args.name) if args.all_versions else (store.current(args.name),)
        if args.format == "yaml":
            sys.stdout.write(codec.dumps_all(v.script for v in versions))
        else:
            for v in versions:
                console.print(script_table(v.script, title=f"{v.name} (version {v.number}, {v.event})"))
        return 0


def _export(args, db) -> int:
    """The current scripts as domain.pddl and problem.pddl (the facts the initial state, the goals the goal)."""
    from minidiarc.agent.planning import build, pddl
    from minidiarc.agent.store import ScriptStore
    from minidiarc.agent.terms import parse_formula
    if not args.pddl:
        return fail("'scripts export' needs --pddl DIR, the directory to write domain.pddl and problem.pddl in")
    if args.name:
        return fail("'scripts export' takes no NAME: it exports every current script")
    goal = [parse_formula(g) for g in args.goal or ()]
    facts = [parse_formula(f) for f in args.fact or ()]
    with ScriptStore.open(db, writable=False) as store:
        scripts = [store.lookup(n) for n in store.names()]
        if args.world:
            facts += _ground_truth(args.world, store.types, scripts)
        model = build(store.types, scripts, facts, goal)
    domain, problem = pddl.write(model, args.pddl)
    console.print(f"wrote {domain} ({len(scripts)} actions) and {problem}", markup=False, soft_wrap=True)
    for line in model.unsaid:
        console.print(f"  not in STRIPS, named in the domain's comment: {line}", markup=False, soft_wrap=True)
    return 0


def _ground_truth(robot: str, types, scripts) -> list:
    """The simulator's ground truth of ``robot``'s default scene, as facts over what the store can name
    (predicates its scripts or types use, constants its types know): the initial state "on request"."""
    from minidiarc.agent.planning.model import known_predicates
    from minidiarc.sim.world import World
    from minidiarc.sim.quiet import silenced_output
    with silenced_output():
        world = World(robot)
    try:
        truth = world.facts()
    finally:
        world.close()
    usable = known_predicates(types, scripts)
    signatures = types.predicates or {}

    def fits(f) -> bool:
        names = [getattr(a, "name", None) for a in f.args]
        if f.functor not in usable or any(n not in types.constants for n in names):
            return False
        wanted = signatures.get(f.functor)
        return wanted is None or all(types.is_subtype(types.constants[n], w) for n, w in zip(names, wanted))
    return [f for f in truth if fits(f)]


# --- eval -------------------------------------------------------------------------------------------

def cmd_eval(args) -> int:
    from rich.progress import Progress
    from minidiarc.agent.evaluation.run import evaluate
    if args.scripts < 1 or args.mods < 1:
        return fail("--scripts and --mods must be at least 1")
    total = args.scripts * args.mods
    with Progress(console=err_console, transient=True, disable=not err_console.is_terminal) as bar:
        task = bar.add_task("modifying and comparing", total=total)
        report = evaluate(args.scripts, args.mods, args.seed, progress=lambda n: bar.advance(task, n))
    for m in report.mismatches[:5]:
        err_console.print(f"mismatch in {m.script}, modification {m.index + 1}: {m.modification}\n"
                          f"  expected {m.expected}\n  got      {m.actual}", markup=False, soft_wrap=True)
    console.print(f"{report.matched}/{report.total}", markup=False)
    return 0 if report.ok else 1


# --- up / component -----------------------------------------------------------------------------------

def cmd_up(args) -> int:
    from minidiarc.app.launcher import Robot
    if args.team:
        return _up_team(args)
    if args.no_bodies:
        return fail("--no-bodies is for a team (--team FILE)")
    zconf = args.zenoh_config
    if args.listen:
        if args.processes or zconf:
            return fail("--listen is for one process without --zenoh-config (with --processes the agent's "
                        "router is on a port of its own)")
        from minidiarc.agent.bus import loopback_config
        zconf = loopback_config("router", listen=[args.listen])
    if args.db:
        given_store(args.db, args.robot)
    agent = Robot.start(robot=args.robot, db=args.db, processes=args.processes, zenoh_config=zconf, agent=args.agent)
    try:
        where = (f"router tcp/127.0.0.1:{agent.config['router']}" if agent.config.get("router")
                 else f"one process, listening on {args.listen}" if args.listen else
                 "one process" if not args.processes else f"the network of {args.zenoh_config}")
        said = f"minidiarc agent {args.agent!r} ({args.robot}, {where}, store {agent.config['db']}) is up; Ctrl-C stops it"
        wait_for_interrupt(lambda: console.print(said, markup=False, soft_wrap=True))
    finally:
        agent.stop()
    return 0


# --- teams: up --team, component bodies|store, router, say ----------------------------------------------

def _stop_on_signals():
    import signal
    import threading
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    return stop


def _up_team(args) -> int:
    from minidiarc.agent.bus import Bus, config_from_file
    from minidiarc.app.team import TEAM_AGENT, load_team
    from minidiarc.app.team_dialogue import TeamDialogue, TeamFront
    team = load_team(args.team)
    if args.listen and args.zenoh_config:
        return fail("give --listen (the team's own router) or --zenoh-config FILE, not both")
    given_team_stores(team, args.db)
    dialogue = TeamDialogue.open(team, db=args.db, processes=args.processes, zenoh_config=args.zenoh_config,
                                 listen=args.listen or "tcp/127.0.0.1:7447", bodies=not args.no_bodies)
    front_bus = None
    import gc
    gc.freeze()     # what startup built (lexicon, grammars, stores, scenes) lives as long as the team: no full
    #                 collection needs to walk it again
    try:
        hub = dialogue.team.hub
        front_bus = hub if hub is not None else Bus(TEAM_AGENT, config_from_file(args.zenoh_config))
        front = TeamFront(dialogue)
        front.start(front_bus)
        where = dialogue.team.endpoint or f"the network of {args.zenoh_config}"
        said = (f"minidiarc team {', '.join(dialogue.robots)} ({'processes' if args.processes else 'one process'}, "
                f"skills {team.skills}) is up on {where}; Ctrl-C stops it")
        try:
            wait_for_interrupt(lambda: console.print(said, markup=False, soft_wrap=True))
        finally:
            front.stop()
    finally:
        if front_bus is not None and front_bus is not dialogue.team.hub:
            front_bus.close()
        dialogue.close()
    return 0


def _component_host(args) -> int:
    from minidiarc.app.team import load_team, serve_host
    if not args.team:
        return fail(f"the component {args.name} is a team's: give --team FILE")
    if bool(args.connect) == bool(args.zenoh_config):
        return fail("give exactly one of --connect tcp/127.0.0.1:PORT (the team's router) or --zenoh-config FILE")
    team = load_team(args.team)
    dbs = {}
    if args.name == "store":
        from minidiarc.app.team import prepare_stores
        given_team_stores(team, args.db)
        base = Path(args.db).expanduser() if args.db else (Path(team.db) if team.db else None)
        dbs = {r: str(d) for r, d in prepare_stores(team, base, None).items()}
    where = {"file": args.zenoh_config} if args.zenoh_config else {"connect": args.connect}
    stop = _stop_on_signals()
    console.print(f"the {args.name} of team {', '.join(team.robots)} are up; Ctrl-C stops them", markup=False,
                  soft_wrap=True)
    serve_host(args.name, {"team": team.to_json(), "zenoh": where, "dbs": dbs}, stop)
    return 0


def _router_bus(listen: list[str], connect: list[str]):
    """A router session on the endpoints given: loopback ones through the project's checked config; any
    other (a deployment across machines) as the user asked, still without multicast scouting."""
    import json
    import tempfile
    from minidiarc.agent.bus import Bus, config_from_file, loopback_config
    from minidiarc.agent.errors import BusConfigError
    try:
        return Bus("router", loopback_config("router", listen=listen, connect=connect))
    except BusConfigError:
        if all(e.startswith(("tcp/127.", "tcp/localhost:", "unixsock-stream/")) for e in listen + connect):
            raise
    conf = {"mode": "router", "listen": {"endpoints": listen}, "connect": {"endpoints": connect},
            "scouting": {"multicast": {"enabled": False}, "delay": 0}}
    with tempfile.NamedTemporaryFile("w", suffix=".json5", delete=False) as f:
        json.dump(conf, f)
    try:
        return Bus("router", config_from_file(f.name))
    finally:
        os.unlink(f.name)


def cmd_router(args) -> int:
    stop = _stop_on_signals()
    with _router_bus(args.listen, args.connect):
        console.print(f"zenoh router listening on {', '.join(args.listen)}"
                      + (f", connected to {', '.join(args.connect)}" if args.connect else "")
                      + "; Ctrl-C stops it", markup=False, soft_wrap=True)
        while not stop.wait(0.2):
            pass
    return 0


def cmd_say(args) -> int:
    from minidiarc.agent import vocabulary as V
    from minidiarc.agent.bus import Bus, client_config, config_from_file, connect_within
    from minidiarc.agent.component import rpc_key
    from minidiarc.agent.errors import BusError, BusTimeoutError
    from minidiarc.app.team import FRONT, TEAM_AGENT

    def zconf():
        if not args.zenoh_config:
            return client_config(args.connect, wait=args.wait)
        return connect_within(config_from_file(args.zenoh_config), args.wait)
    speaker = args.speaker.lower()
    where = args.zenoh_config or args.connect
    try:
        bus = Bus(TEAM_AGENT, zconf())
    except BusError:
        return fail(f"nothing answers at {where}: no zenoh router answered within {args.wait:g} s (is "
                    f"'minidiarc router' or 'minidiarc up' running there?)")
    with bus:
        team, agents = _who_answers(bus, args.robot, FRONT, V.NL, TEAM_AGENT)
        if team:
            out = bus.request(rpc_key(FRONT), "say", {"text": args.text, "speaker": speaker, "robot": args.robot},
                              timeout=args.timeout, require_alive=FRONT).body
    if not team:
        others = f" (agents here: {', '.join(sorted(agents))})" if agents else ""
        if args.robot is not None and args.robot not in agents:
            return fail(f"neither a team nor an agent called {args.robot} answers at {where}{others}")
        if args.robot is None and len(agents) != 1:
            return fail(f"several agents answer at {where}{others}: name one with --robot" if agents else
                        f"nothing answers at {where}: is an agent or a team ('minidiarc up') running there?")
        name = args.robot or next(iter(agents))
        with Bus(name, zconf()) as bus:
            try:
                if not bus.wait_alive(V.NL, timeout=5.0):
                    raise BusTimeoutError(rpc_key(V.NL), 5.0)
                out = bus.request(rpc_key(V.NL), "hear", {"text": args.text, "speaker": speaker,
                                                          "timeout": args.timeout},
                                  timeout=args.timeout + 5.0, require_alive=V.NL).body
            except BusTimeoutError:
                return fail(f"the agent {name} at {where} did not answer")
    console.print(out["text"], markup=False, soft_wrap=True)
    return 0 if out.get("ok") else 1


def _who_answers(bus, robot: str | None, front: str, language: str, team_agent: str,
                 timeout: float = 5.0) -> tuple[bool, frozenset[str]]:
    """Who ``say`` talks to: a team (its front is alive; it addresses the robots itself), else the agents
    whose language component is alive. Asked again until one of them is there (a session just opened may
    not have heard of them yet) or ``timeout`` s pass; ``robot``, when given, must be among the agents."""
    import time
    deadline = time.monotonic() + timeout
    while True:
        if bus.alive(front):
            return True, frozenset()
        agents = bus.agents_alive(language) - {team_agent}
        if (robot in agents if robot else agents) or time.monotonic() > deadline:
            return bus.alive(front), agents
        time.sleep(0.1)


def cmd_component(args) -> int:
    import threading
    from minidiarc.agent.bus import Bus, client_config, config_from_file
    from minidiarc.agent.component import serve_component
    from minidiarc.app.launcher import BUILDERS, build_component, initial_facts
    from minidiarc.app.team import HOSTS
    if args.name in HOSTS:
        return _component_host(args)
    if args.name not in BUILDERS:
        return fail(f"unknown component {args.name!r}; components: {', '.join(BUILDERS)}, "
                    f"and a team's {' and '.join(HOSTS)}")
    if bool(args.connect) == bool(args.zenoh_config):
        return fail("give exactly one of --connect tcp/127.0.0.1:PORT (the agent's router) or --zenoh-config FILE")
    config = {"robot": args.robot, "facts": initial_facts(args.robot)}
    if args.name == "actiondb":
        from minidiarc.components.actiondb import default_db_dir
        config["db"] = str(given_store(args.db, args.robot) if args.db else default_db_dir(args.robot))
    elif args.db:
        return fail(f"--db is for the component that holds the store (actiondb), not {args.name}")
    zconf = config_from_file(args.zenoh_config) if args.zenoh_config else client_config(args.connect)
    component = build_component(args.name, config)
    import signal
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    with Bus(args.agent, zconf) as bus:
        console.print(f"component {args.name} of agent {args.agent!r} is up; Ctrl-C stops it", markup=False, soft_wrap=True)
        serve_component(component, bus, stop)
    return 0


# --- parse, play, repl, bench ------------------------------------------------------------------------

def cmd_parse(args) -> int:
    from minidiarc.components.nl import parse_dialogue
    lines = list(args.utterances)
    if args.from_file:
        try:
            lines += Path(args.from_file).read_text(encoding="utf-8").splitlines()
        except OSError as e:
            return fail(f"cannot read {args.from_file}: {e.strerror}")
    if not lines:
        return fail("no utterance given (as arguments or with --from FILE)")
    lines = [ln for ln in lines if ln.strip()]
    out = parse_dialogue(lines, robot=args.robot, speaker=args.speaker.lower())
    for line in out:
        console.print(line, markup=False, soft_wrap=True)
    return 1 if any(line.startswith("error:") for line in out) else 0


def cmd_play(args) -> int:
    if not args.json:
        return _play(args, None)
    from minidiarc.app.stdio import stdout_to_stderr
    with stdout_to_stderr() as out:
        return _play(args, out)


def _play(args, json_out) -> int:
    import json
    from minidiarc.app.dialogue import Dialogue
    from minidiarc.app.player import play, render
    from minidiarc.app.transcript import load_transcript, transcript_paths
    from minidiarc.agent.pool import ComponentPool
    transcripts = [load_transcript(p) for p in transcript_paths(args.paths)]
    if not transcripts:
        return fail("no transcripts found in " + ", ".join(args.paths))
    results = []
    with ComponentPool() as pool:   # with --processes, each transcript's components in the last one's processes
        for t in transcripts:
            def open_session(t=t):
                if t.team is not None:
                    return _open_team_transcript(t, args.processes, pool)
                speakers = {t.speaker} | {turn.speaker for turn in t.turns if turn.speaker}
                return Dialogue.open(robot=t.robot, scene=t.scene, scripts=t.scripts, facts=t.facts,
                                     processes=args.processes, fresh=True, roles=t.roles or None,
                                     people=sorted(s for s in speakers if s), pool=pool)
            snapshots = Path(args.snapshots) if args.snapshots else None
            result = play(t, open_session, snapshots)
            results.append(result)
            if not args.json:
                render(console, result, verbose=not args.quiet)
    passed = sum(r.ok for r in results)
    if json_out is not None:
        json_out.write(json.dumps({"ok": passed == len(results), "transcripts": [r.to_json() for r in results]},
                                  indent=2) + "\n")
    else:
        checks_ok = sum(r.counts[0] for r in results)
        checks_bad = sum(r.counts[1] for r in results)
        console.print(f"transcripts: {passed} passed, {len(results) - passed} failed "
                      f"({checks_ok} checks passed, {checks_bad} failed)", markup=False)
    return 0 if passed == len(results) else 1


def _open_team_transcript(t, processes: bool, pool):
    from dataclasses import replace
    from minidiarc.app.team_dialogue import TeamDialogue
    team = replace(t.team, scene=t.scene, speaker=t.speaker)
    return TeamDialogue.open(team, scripts=t.scripts, facts=t.facts, processes=processes, fresh=True,
                             roles=t.roles or None, pool=pool if processes else None)


def _open_repl_team(args):
    from minidiarc.app.team import load_team
    from minidiarc.app.team_dialogue import TeamDialogue
    if args.gui:
        raise MinidiarcError("--gui shows one robot's scene; a team's repl runs headless")
    return TeamDialogue.open(load_team(args.team), db=args.db, processes=args.processes)


def cmd_repl(args) -> int:
    import signal
    from minidiarc.app.dialogue import Dialogue
    from minidiarc.app.repl import THEME, Repl
    from rich.console import Console
    # Ctrl-C must reach the thread reading the terminal: the zenoh and simulator threads started now
    # inherit a mask that blocks SIGINT, so the kernel can deliver it only to this (main) thread.
    if args.team:
        from minidiarc.app.team import load_team
        given_team_stores(load_team(args.team), args.db)
    elif args.db is not None:
        given_store(args.db, args.robot)
    scene = None
    if args.scene:
        from minidiarc.app.launcher import named_scene
        if args.team:
            return fail("--scene names one robot's scene; a team's scene is its file's")
        scene = named_scene(args.robot, args.scene)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        dialogue = _open_repl_team(args) if args.team else \
            Dialogue.open(robot=args.robot, db=args.db, processes=args.processes, gui=args.gui, scene=scene)
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    with dialogue:
        repl = Repl(dialogue, speaker=args.speaker.lower(), console=Console(theme=THEME, highlight=False),
                    snapshots=Path(args.snapshots) if args.snapshots else None)
        return repl.run()


def cmd_web(args) -> int:
    """The web console: starts the agent (or joins a running one) and serves the page until Ctrl-C."""
    from minidiarc.app.web.command import run
    return run(args, console)


def cmd_bench(args) -> int:
    from minidiarc.bench.command import run
    return run(args)


# --- the table ----------------------------------------------------------------------------------------

COMMANDS = {"modify": cmd_modify, "scripts": cmd_scripts, "eval": cmd_eval, "up": cmd_up,
            "component": cmd_component, "router": cmd_router, "say": cmd_say, "parse": cmd_parse, "play": cmd_play,
            "repl": cmd_repl, "bench": cmd_bench, "web": cmd_web}


def robot_help() -> str:
    """``--robot``'s help: the robot configurations shipped, read off the package (never a stale list)."""
    from minidiarc.sim.config import available_robots
    return f"the robot configuration ({', '.join(available_robots())})"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="minidiarc", description="A robot whose skills you change by telling it.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    m = sub.add_parser("modify", help="apply modification predicates to a script store")
    m.add_argument("--db", required=True, help="the store directory")
    m.add_argument("--from", dest="from_file", metavar="FILE", help="a file of predicates, one per line")
    m.add_argument("predicates", nargs="*", metavar="PREDICATE")

    s = sub.add_parser("scripts", help="list the scripts of a store, show one, or export them as PDDL")
    s.add_argument("action", choices=("list", "show", "export"))
    s.add_argument("name", nargs="?", metavar="NAME")
    s.add_argument("--all-versions", action="store_true", help="every live version, oldest first")
    s.add_argument("--format", choices=("yaml", "text"), default="text")
    s.add_argument("--db", help="the store directory (default: the shipped scripts)")
    s.add_argument("--pddl", metavar="DIR", help="export: where to write domain.pddl and problem.pddl")
    s.add_argument("--goal", action="append", metavar="FORMULA", help="export: a goal formula (repeatable)")
    s.add_argument("--fact", action="append", metavar="FORMULA", help="export: an initial fact (repeatable)")
    s.add_argument("--world", metavar="ROBOT", help="export: add the simulator's ground truth of ROBOT's scene "
                                                     "(pr2, nao, kinova) to the initial state")

    e = sub.add_parser("eval", help="the paper's random evaluation against an independent reference")
    e.add_argument("--scripts", type=int, default=50)
    e.add_argument("--mods", type=int, default=9)
    e.add_argument("--seed", type=int, default=0)

    u = sub.add_parser("up", help="run the whole agent until Ctrl-C")
    u.add_argument("--robot", default="pr2", help=robot_help())
    u.add_argument("--processes", action="store_true", help="each component in its own OS process")
    u.add_argument("--db", help="the store directory (default ~/.local/share/minidiarc/ROBOT/)")
    u.add_argument("--agent", default="robot", help="the agent's name on the bus")
    u.add_argument("--zenoh-config", metavar="FILE",
                   help="a zenoh config file of your own, for every session (spawned components too)")
    u.add_argument("--team", metavar="FILE", help="a team of robots (YAML: robots, skills, speaker, scene, db)")
    u.add_argument("--listen", metavar="EP", help="where 'minidiarc say' finds it: a loopback endpoint (a team: "
                                                  "its router's, default tcp/127.0.0.1:7447)")
    u.add_argument("--no-bodies", action="store_true",
                   help="a team's bodies run elsewhere ('minidiarc component bodies --team FILE')")

    r = sub.add_parser("repl", help="talk to the robot on the simulated body")
    r.add_argument("--robot", default="pr2", help=robot_help())
    r.add_argument("--speaker", default="brad", help="who is talking")
    r.add_argument("--db", help="the store directory (default ~/.local/share/minidiarc/ROBOT/)")
    r.add_argument("--gui", action="store_true", help="open the pybullet window (needs a display)")
    r.add_argument("--snapshots", metavar="DIR", help="write a PNG of the scene after each turn")
    r.add_argument("--scene", metavar="NAME", help="start with a named scene of the robot's (kinova: set-the-table, "
                                                   "clear-the-plate)")
    r.add_argument("--processes", action="store_true", help="each component in its own OS process")
    r.add_argument("--team", metavar="FILE", help="talk to a team of robots (YAML: robots, skills, ...)")

    ro = sub.add_parser("router", help="a zenoh router alone, for components spread over machines")
    ro.add_argument("--listen", action="append", required=True, metavar="EP", help="an endpoint to listen on")
    ro.add_argument("--connect", action="append", default=[], metavar="EP", help="another router to join")

    sa = sub.add_parser("say", help="one utterance to a running team or agent; prints the reply")
    sa.add_argument("text", metavar="TEXT")
    sa.add_argument("--robot", metavar="NAME", help="the robot (or agent) addressed")
    sa.add_argument("--speaker", default="brad", help="who is talking")
    sa.add_argument("--zenoh-config", metavar="FILE", help="a zenoh config file (a client of the team's router)")
    sa.add_argument("--connect", default="tcp/127.0.0.1:7447", metavar="EP", help="the team's loopback router")
    sa.add_argument("--timeout", type=float, default=600.0, help="seconds to wait for the reply")
    sa.add_argument("--wait", type=float, default=5.0,
                    help="seconds to wait for the network (a router; with --zenoh-config, at most its timeout_ms)")

    pl = sub.add_parser("play", help="run transcripts; non-zero if any check fails")
    pl.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    pl.add_argument("--processes", action="store_true", help="each component in its own OS process")
    pl.add_argument("--json", action="store_true", help="one JSON object with every turn and check")
    pl.add_argument("--snapshots", metavar="DIR", help="write a PNG of the scene after each turn")
    pl.add_argument("--quiet", action="store_true", help="show only failed checks")

    pa = sub.add_parser("parse", help="print the goal predicate of each utterance (confirm: a reading the robot "
                                      "would ask about first; error: a refusal)")
    pa.add_argument("utterances", nargs="*", metavar="UTTERANCE")
    pa.add_argument("--speaker", default="brad")
    pa.add_argument("--robot", default="pr2", help="whose scripts a correction is grounded in (pr2, nao, kinova)")
    pa.add_argument("--from", dest="from_file", metavar="FILE", help="one utterance a line, one dialogue")

    w = sub.add_parser("web", help="the web console: chat, camera, skills and goals in a browser")
    from minidiarc.app.web.command import add_arguments as add_web_arguments
    add_web_arguments(w)

    b = sub.add_parser("bench", help="the benchmarks")
    from minidiarc.bench.command import add_arguments
    add_arguments(b)

    c = sub.add_parser("component", help="run one component, joining an agent elsewhere")
    c.add_argument("name", metavar="NAME", help="actiondb, modifier, goals, sequencer, body, nl; "
                                                 "a team's bodies or store (with --team)")
    c.add_argument("--team", metavar="FILE", help="the team file (for bodies and store)")
    c.add_argument("--agent", default="robot", help="the agent's name on the bus")
    c.add_argument("--connect", metavar="EP", help="the agent's router, tcp/127.0.0.1:PORT")
    c.add_argument("--zenoh-config", metavar="FILE", help="a zenoh config file of your own")
    c.add_argument("--robot", default="pr2", help="the robot configuration (body, initial facts)")
    c.add_argument("--db", help="the store directory (actiondb)")
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return COMMANDS[args.command](args)
    except MinidiarcError as e:
        return fail(str(e).splitlines()[0] if "\n" in str(e) and len(str(e)) > 300 else str(e).replace("\n", " "))
    except KeyboardInterrupt:
        return fail("interrupted")


if __name__ == "__main__":
    sys.exit(main())
