"""PDDL out (and back in): the action database as ``domain.pddl`` and ``problem.pddl``.

unified-planning's ``PDDLWriter`` writes the model (it makes every name a valid, unique PDDL name: the
types file's ``object`` becomes ``object_`` beside PDDL's root type ``object``; an action without effects
gets the empty one, which strict readers and Fast Downward require); the domain opens with
a comment naming what the STRIPS fragment cannot say (operating conditions, failure post-conditions), so
nothing is dropped silently. ``PDDLReader`` reads a written pair back, for the round trip.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import StoreError
from .model import ACTS, Model, up


def _writer(problem):
    """unified-planning's ``PDDLWriter``, except that an action with no effect (``findObj``, ``locate``:
    a script whose effects are left to the world) is written with the empty one, ``:effect (and)``. PDDL's
    BNF makes ``:effect`` optional, but Fast Downward's translator and strict parsers (the ``pddl``
    library, pyperplan's) require it; every reader accepts the empty conjunction."""
    from unified_planning.io import PDDLWriter

    class Writer(PDDLWriter):
        def _write_untimed_effects(self, item, converter, out, costs):
            if len(item.effects) == 0 and item not in costs:
                out.write("\n  :effect (and)")
                return
            super()._write_untimed_effects(item, converter, out, costs)
    return Writer(problem)


def texts(model: Model) -> tuple[str, str]:
    """The domain and problem as PDDL text, the domain with its comment first."""
    up()
    writer = _writer(model.problem)
    head = [";; The action scripts of a minidiarc store as a STRIPS domain.",
            f";; ({ACTS} ?a) is true of whom the robot may act as: the robot itself and its team's robots."]
    if model.unsaid:
        head.append(";; Not said here (STRIPS has no words for them; the robot still keeps them):")
        head += [f";;   {line}" for line in model.unsaid]
    return "\n".join(head) + "\n" + writer.get_domain(), writer.get_problem()


def write(model: Model, directory: str | Path) -> tuple[Path, Path]:
    """``domain.pddl`` and ``problem.pddl`` in ``directory`` (made if missing), each written whole."""
    out = Path(directory)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise StoreError(f"cannot make the directory {out}: {e.strerror or e}") from e
    domain, problem = texts(model)
    paths = out / "domain.pddl", out / "problem.pddl"
    for path, text in zip(paths, (domain, problem)):
        tmp = path.with_name(path.name + ".tmp")
        try:
            tmp.write_text(text, encoding="utf-8")
            os.replace(tmp, path)
        except OSError as e:
            raise StoreError(f"cannot write {path}: {e.strerror or e}") from e
    return paths


def read(domain: str | Path, problem: str | Path):
    """A written pair read back by unified-planning's ``PDDLReader`` (a unified-planning Problem)."""
    up()
    from unified_planning.io import PDDLReader
    return PDDLReader().parse_problem(str(domain), str(problem))
