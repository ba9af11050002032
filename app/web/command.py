"""``minidiarc web``: start the agent (or join a running one) and serve the console until Ctrl-C."""

from __future__ import annotations

import argparse

from minidiarc.agent.errors import MinidiarcError


def add_arguments(p: argparse.ArgumentParser) -> None:
    which = p.add_mutually_exclusive_group()
    from minidiarc.app.cli import robot_help
    which.add_argument("--robot", default="pr2", help=robot_help())
    which.add_argument("--team", metavar="FILE", help="a team of robots; the page talks to the robot --agent names "
                                                      "(default the team's first)")
    p.add_argument("--port", type=int, default=8765, help="the port to serve on (0: any free one)")
    p.add_argument("--host", default="127.0.0.1",
                   help="the address to serve on (default 127.0.0.1; any other asks for the printed token)")
    p.add_argument("--db", help="the store directory (default ~/.local/share/minidiarc/ROBOT/)")
    p.add_argument("--processes", action="store_true", help="each component in its own OS process")
    p.add_argument("--agent", help="the agent's name on the bus (default robot; with --team, one of its robots)")
    p.add_argument("--speaker", default="brad", help="who the page talks as at first")
    p.add_argument("--zenoh-config", metavar="FILE",
                   help="join a running agent through this zenoh config instead of starting one")


def run(args, out) -> int:
    """Serve until interrupted; ``out`` is the rich console the command line prints on."""
    from minidiarc.app.interrupt import wait_for_interrupt
    from minidiarc.app.launcher import Robot
    from minidiarc.app.stores import given_store, given_team_stores
    from minidiarc.agent.bus import Bus, config_from_file
    from minidiarc.agent import vocabulary as V
    from .console import Console
    from .server import WebServer, speaker_of, Refused

    if not 0 <= args.port <= 65535:
        raise MinidiarcError(f"--port must be from 0 to 65535, not {args.port}")
    try:
        speaker = speaker_of(args.speaker)
    except Refused as e:
        raise MinidiarcError(f"--speaker: {e.reason}") from None
    agent = team = console = server = None
    try:
        if args.team:
            from minidiarc.app.team import load_team
            from minidiarc.app.team_dialogue import TeamDialogue
            if args.zenoh_config:
                raise MinidiarcError("--team starts a team: join a running one's robot with --zenoh-config "
                                     "and --agent NAME instead")
            config = load_team(args.team)
            robot = args.agent or config.robots[0]
            if robot not in config.robots:
                raise MinidiarcError(f"--agent: there is no robot called {robot} in {args.team} "
                                     f"(its robots: {', '.join(config.robots)})")
            given_team_stores(config, args.db)
            team = TeamDialogue.open(config, db=args.db, processes=args.processes)
            args.agent = robot
            console = Console(team.team.agent(robot).bus)
            where = f"robot {robot} of the team {', '.join(config.robots)}"
        elif args.zenoh_config:
            if args.processes or args.db:
                raise MinidiarcError("--zenoh-config joins a running agent: --processes and --db belong to "
                                     "the command that started it")
            args.agent = args.agent or "robot"
            bus = Bus(args.agent, config_from_file(args.zenoh_config))
            console = Console(bus, owns_bus=True)
            if not bus.wait_alive(V.NL, timeout=10.0):
                raise MinidiarcError(f"no agent {args.agent!r} answers through {args.zenoh_config} "
                                     "(its language component is not on that bus)")
            where = f"joined through {args.zenoh_config}"
        else:
            args.agent = args.agent or "robot"
            if args.db:
                given_store(args.db, args.robot)
            agent = Robot.start(robot=args.robot, db=args.db, processes=args.processes, agent=args.agent)
            console = Console(agent.bus)
            where = (f"{args.robot}, {'one process per component' if args.processes else 'one process'}, "
                     f"store {agent.config['db']}")
        server = WebServer(console, host=args.host, port=args.port, speaker=speaker).start()
        out.print(f"minidiarc web console for agent {args.agent!r} ({where})", markup=False, soft_wrap=True)
        out.print(f"open {server.login_url}", markup=False, soft_wrap=True)
        if server.token:
            out.print(f"token: {server.token} (send it as the X-Minidiarc-Token header to use the API)",
                      markup=False, soft_wrap=True)
        out.print("Ctrl-C stops it", markup=False)
        wait_for_interrupt()
    finally:
        if server is not None:
            server.stop()
        if console is not None:
            console.close()
        if agent is not None:
            agent.stop()
        if team is not None:
            team.close()
    return 0
