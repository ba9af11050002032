"""The store directory a command is given (``--db DIR``): made a store one way, and said so.

Every command that takes ``--db`` -- ``repl``, ``web``, ``up``, ``component``, ``modify``, ``scripts`` --
calls :func:`given_store` (a team's commands :func:`given_team_stores`) before it opens the store, so a
missing or empty directory is created and seeded alike everywhere (:func:`minidiarc.agent.store.seed_store`)
and the person is told once, on stderr (stdout may be a command's data: ``scripts show --format yaml``).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable

from minidiarc.agent.store import seed_store

Say = Callable[[str], None]


def _stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def given_store(db: str | Path, robot: str | None = None, say: Say = _stderr) -> Path:
    """``db`` as a store, seeded with the shipped scripts (``robot``'s own too) if it was missing or
    empty; ``say`` tells so."""
    path = Path(db).expanduser()
    seeded = seed_store(path, robot)
    if seeded:
        whose = f"the {robot} robot's" if robot else "the"
        say(f"{db} had no scripts: it now holds {whose} {seeded} shipped scripts.")
    return path


def given_team_stores(team, db: str | Path | None, say: Say = _stderr) -> None:
    """A team's stores (``db``, else the team file's ``db:``, else the default place), seeded and said as
    :func:`given_store` does."""
    from minidiarc.app.team import store_dirs
    base = Path(db).expanduser() if db is not None else (Path(team.db) if team.db else None)
    for d in sorted(set(store_dirs(team, base).values())):
        given_store(d, None, say)
