"""Planning over the action database with unified-planning (the AIPlan4EU library).

:mod:`.model` turns scripts, types and facts into a unified-planning Problem; :mod:`.solve` asks an
engine (pyperplan by default) for a plan of ground script calls; :mod:`.pddl` writes the model as PDDL and
reads it back; :mod:`.validate` replays a step sequence with unified-planning's sequential plan validator
for the consistency check. None of them imports unified-planning before it is needed.
"""

from .model import ACTS, Model, build, check_formulas, known_predicates
from .solve import DEFAULT_ENGINE, DEFAULT_TIMEOUT, Plan, plan, relevant, solve

__all__ = ["ACTS", "DEFAULT_ENGINE", "DEFAULT_TIMEOUT", "Model", "Plan", "build", "check_formulas",
           "known_predicates", "plan", "relevant", "solve"]
