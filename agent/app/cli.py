"""The ``minidiarc`` command line (DESIGN.md's contract).

Each subcommand is a function registered in :data:`COMMANDS` (an explicit table) that returns an exit
code; every :class:`MinidiarcError` becomes one line ``error: ...`` and a non-zero exit, never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from rich.console import Console

from minidiarc.agent.errors import MinidiarcError

console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)


def fail(message: str) -> int:
    err_console.print(f"error: {message}", markup=False, soft_wrap=True)
    return 1


# --- modify -----------------------------------------------------------------------------------------

def cmd_modify(args) -> int:
    from minidiarc.agent.app.describe import change_line
    from minidiarc.agent.modification import parse_modification
    from minidiarc.agent.store import ScriptStore
    predicates = list(args.predicates)
    if args.from_file:
        predicates += _lines(args.from_file)
    if not predicates:
        return fail("no modification predicate given (as arguments or with --from FILE)")
    failed = 0
    with ScriptStore.open(args.db) as store:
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
    from minidiarc.agent.app.describe import script_table
    from minidiarc.agent.store import ScriptStore, shipped_db_path
    db = args.db or shipped_db_path()
    if args.action == "export":
        return _export(args, db)
    if args.pddl or args.goal or args.fact:
        return fail(f"--pddl, --goal and --fact go with 'scripts export', not 'scripts {args.action}'")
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
        model = build(store.types, scripts, facts, goal)
    domain, problem = pddl.write(model, args.pddl)
    console.print(f"wrote {domain} ({len(scripts)} actions) and {problem}", markup=False, soft_wrap=True)
    for line in model.unsaid:
        console.print(f"  not in STRIPS, named in the domain's comment: {line}", markup=False, soft_wrap=True)
    return 0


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

def _wait_for_interrupt() -> None:
    import signal
    import threading
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        while not stop.wait(0.2):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)


def cmd_up(args) -> int:
    from minidiarc.agent.bus import config_from_file
    from minidiarc.agent.app.launcher import Agent
    zconf = config_from_file(args.zenoh_config) if args.zenoh_config else None
    agent = Agent.start(robot=args.robot, db=args.db, processes=args.processes, zenoh_config=zconf,
                        agent=args.agent)
    try:
        where = f"router tcp/127.0.0.1:{agent.config['router']}" if args.processes else "one process"
        console.print(f"minidiarc agent {args.agent!r} ({args.robot}, {where}, store {agent.config['db']}) "
                      f"is up; Ctrl-C stops it", markup=False, soft_wrap=True)
        _wait_for_interrupt()
    finally:
        agent.stop()
    return 0


def cmd_component(args) -> int:
    import threading
    from minidiarc.agent.bus import Bus, client_config, config_from_file
    from minidiarc.agent.component import serve_component
    from minidiarc.agent.app.launcher import BUILDERS, build_component, initial_facts
    if args.name not in BUILDERS:
        return fail(f"unknown component {args.name!r}; components: {', '.join(BUILDERS)}")
    if bool(args.connect) == bool(args.zenoh_config):
        return fail("give exactly one of --connect tcp/127.0.0.1:PORT (the agent's router) or --zenoh-config FILE")
    config = {"robot": args.robot, "facts": initial_facts(args.robot)}
    if args.name == "actiondb":
        from minidiarc.components.actiondb import default_db_dir
        config["db"] = args.db or str(default_db_dir(args.robot))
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
    from minidiarc.components.nl import parse_lines
    lines = list(args.utterances)
    if args.from_file:
        try:
            lines += Path(args.from_file).read_text(encoding="utf-8").splitlines()
        except OSError as e:
            return fail(f"cannot read {args.from_file}: {e.strerror}")
    if not lines:
        return fail("no utterance given (as arguments or with --from FILE)")
    lines = [ln for ln in lines if ln.strip()]
    out = parse_lines(lines, speaker=args.speaker.lower())
    for line in out:
        console.print(line, markup=False, soft_wrap=True)
    return 1 if any(line.startswith("error:") for line in out) else 0


def cmd_play(args) -> int:
    if not args.json:
        return _play(args, None)
    from minidiarc.agent.app.stdio import stdout_to_stderr
    with stdout_to_stderr() as out:
        return _play(args, out)


def _play(args, json_out) -> int:
    import json
    from minidiarc.agent.app.dialogue import Dialogue
    from minidiarc.agent.app.player import play, render
    from minidiarc.agent.app.transcript import load_transcript, transcript_paths
    transcripts = [load_transcript(p) for p in transcript_paths(args.paths)]
    if not transcripts:
        return fail("no transcripts found in " + ", ".join(args.paths))
    results = []
    for t in transcripts:
        def open_session(t=t):
            return Dialogue.open(robot=t.robot, scene=t.scene, scripts=t.scripts, facts=t.facts,
                                 processes=args.processes, fresh=True, roles=t.roles or None)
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


def cmd_repl(args) -> int:
    import signal
    from minidiarc.agent.app.dialogue import Dialogue
    from minidiarc.agent.app.repl import THEME, Repl
    from rich.console import Console
    # Ctrl-C must reach the thread reading the terminal: the zenoh and simulator threads started now
    # inherit a mask that blocks SIGINT, so the kernel can deliver it only to this (main) thread.
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        dialogue = Dialogue.open(robot=args.robot, db=args.db, processes=args.processes, gui=args.gui)
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    with dialogue:
        repl = Repl(dialogue, speaker=args.speaker.lower(), console=Console(theme=THEME, highlight=False),
                    snapshots=Path(args.snapshots) if args.snapshots else None)
        return repl.run()


def cmd_bench(args) -> int:
    from minidiarc.bench.command import run
    return run(args)


# --- the table ----------------------------------------------------------------------------------------

COMMANDS = {"modify": cmd_modify, "scripts": cmd_scripts, "eval": cmd_eval, "up": cmd_up,
            "component": cmd_component, "parse": cmd_parse, "play": cmd_play, "repl": cmd_repl, "bench": cmd_bench}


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

    e = sub.add_parser("eval", help="the paper's random evaluation against an independent reference")
    e.add_argument("--scripts", type=int, default=50)
    e.add_argument("--mods", type=int, default=9)
    e.add_argument("--seed", type=int, default=0)

    u = sub.add_parser("up", help="run the whole agent until Ctrl-C")
    u.add_argument("--robot", default="pr2", help="the robot configuration (pr2, nao)")
    u.add_argument("--processes", action="store_true", help="each component in its own OS process")
    u.add_argument("--db", help="the store directory (default ~/.local/share/minidiarc/ROBOT/)")
    u.add_argument("--agent", default="robot", help="the agent's name on the bus")
    u.add_argument("--zenoh-config", metavar="FILE", help="a zenoh config file of your own (one process)")

    r = sub.add_parser("repl", help="talk to the robot on the simulated body")
    r.add_argument("--robot", default="pr2", help="the robot configuration (pr2, nao)")
    r.add_argument("--speaker", default="brad", help="who is talking")
    r.add_argument("--db", help="the store directory (default ~/.local/share/minidiarc/ROBOT/)")
    r.add_argument("--gui", action="store_true", help="open the pybullet window (needs a display)")
    r.add_argument("--snapshots", metavar="DIR", help="write a PNG of the scene after each turn")
    r.add_argument("--processes", action="store_true", help="each component in its own OS process")

    pl = sub.add_parser("play", help="run transcripts; non-zero if any check fails")
    pl.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    pl.add_argument("--processes", action="store_true", help="each component in its own OS process")
    pl.add_argument("--json", action="store_true", help="one JSON object with every turn and check")
    pl.add_argument("--snapshots", metavar="DIR", help="write a PNG of the scene after each turn")
    pl.add_argument("--quiet", action="store_true", help="show only failed checks")

    pa = sub.add_parser("parse", help="print the goal predicate of each utterance")
    pa.add_argument("utterances", nargs="*", metavar="UTTERANCE")
    pa.add_argument("--speaker", default="brad")
    pa.add_argument("--from", dest="from_file", metavar="FILE", help="one utterance a line, one dialogue")

    b = sub.add_parser("bench", help="the benchmarks")
    from minidiarc.bench.command import add_arguments
    add_arguments(b)

    c = sub.add_parser("component", help="run one component, joining an agent elsewhere")
    c.add_argument("name", metavar="NAME", help="actiondb, modifier, goals, sequencer or body")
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
