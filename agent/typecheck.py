"""Type-checking conditions, steps and whole scripts against a :class:`~minidiarc.agent.types.TypeSystem`.

Scripts and type systems are plain values that know nothing of each other; this module is where they
meet. Every check raises an error naming the condition or step, the argument, the type expected and the
type found, so a person (or a file's line) can be pointed at the exact place.
"""

from __future__ import annotations

from typing import Callable, Iterable, Mapping

from .errors import ArgumentTypeError, ArityError, ScriptError, UnknownNameError
from .script import CONDITION_KINDS, ActionScript
from .terms import Compound
from .types import TypeSystem
from .vocabulary import TOGETHER

Lookup = Callable[[str], "ActionScript | None"]
"""The script a step's functor calls, by name (None when there is none)."""


def check_formula(types: TypeSystem, formula: Compound, param_types: Mapping[str, str], where: str) -> None:
    """Check a condition against the predicate signatures, when the types file declares them."""
    if formula.functor == "not" and len(formula.args) == 1 and type(formula.args[0]) is Compound:
        return check_formula(types, formula.args[0], param_types, where)
    if types.predicates is None:
        for a in formula.args:  # arguments must be known even without predicate signatures
            types.type_of(a, param_types, where)
        return
    sig = types.predicates.get(formula.functor)
    if sig is None:
        raise UnknownNameError("predicate", formula.functor, tuple(types.predicates), where)
    if len(sig) != len(formula.args):
        raise ArityError("predicate", formula.functor, len(sig), len(formula.args), where)
    for i, (a, want) in enumerate(zip(formula.args, sig)):
        got = types.type_of(a, param_types, where)
        if not types.is_subtype(got, want):
            raise ArgumentTypeError(str(formula), i, str(a), want, got, where)


def check_step(step: Compound, script: ActionScript, types: TypeSystem, lookup: Lookup,
               known: Iterable[str] = ()) -> None:
    """A step must call a known action with the right number and types of arguments; ``together(S1,...,Sn)``
    (parts done at once) needs two parts or more, each such a step."""
    where = script.name
    if step.functor == TOGETHER:
        if len(step.args) < 2 or not all(type(a) is Compound and a.args and a.functor != TOGETHER
                                         for a in step.args):
            raise ScriptError(f"step {step} of {where}: together(...) needs two steps or more to do at once, "
                              f"none of them itself together(...)")
        actors = [a.args[0] for a in step.args]
        if len(set(actors)) < len(actors):
            raise ScriptError(f"step {step} of {where}: the steps of together(...) are done at once, so each "
                              f"must be by a different robot")
        for part in step.args:
            check_step(part, script, types, lookup, known)
        return
    callee = lookup(step.functor)
    if callee is None:
        raise UnknownNameError("action", step.functor, tuple(known), where=f"step {step} of {where}")
    if len(step.args) != len(callee.params):
        raise ArityError("action", step.functor, len(callee.params), len(step.args), f"step {step} of {where}")
    ptypes = script.param_types
    for i, (arg, p) in enumerate(zip(step.args, callee.params)):
        got = types.type_of(arg, ptypes, where=f"step {step} of {where}")
        if not types.is_subtype(got, p.type):
            raise ArgumentTypeError(str(step), i, str(arg), p.type, got, script=where)


def check_script(script: ActionScript, types: TypeSystem, lookup: Lookup, known: Iterable[str] = ()) -> None:
    """Type-check a whole script: parameter types, conditions and steps."""
    for p in script.params:
        types.require_type(p.type, where=f"parameter {p.name} of {script.name}")
    ptypes = script.param_types
    for kind in CONDITION_KINDS:
        for f in script.conditions(kind):
            check_formula(types, f, ptypes, where=f"{kind} condition {f} of {script.name}")
    known = tuple(known)
    for step in script.steps:
        check_step(step, script, types, lookup, known)
