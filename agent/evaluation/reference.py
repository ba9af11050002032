"""An independent reference implementation of the paper's modification operators.

This module is the *oracle* of the random evaluation (paper, "Evaluation of the Framework
Implemented in a Cognitive Robotic Architecture"): the project's operators are checked
against it.  It is therefore written separately and plainly, straight from the paper's
equations (1)-(8) and the rules of docs/scripts.md "The operators", and shares no code with the
project: it works on plain dicts, lists and strings, with its own tiny term reader.

A script is a dict in the script file format (docs/scripts.md "The script file")::

    {"name": "action_0", "params": [{"actor": "agent"}, {"obj_0": "object"}],
     "pre": [...], "operating": [...], "post": [...], "failure": [...],
     "steps": ["moveObj(?actor,?obj_0,down)", ...]}

A modification is a canonical predicate string::

    modifyAction(TARGET, insert(X) | remove(X) | replace(NEW,OLD), LOCATION)

The rules, as docs/scripts.md "The operators" fixes them:

* TARGET's arguments bind the script's parameters by position (``pass(self,brad,knife)``
  binds ?act1=self, ?act2=brad, ?obj=knife; the script's own variables bind to themselves).
* A step or condition *matches* S, X or OLD when the two are equal once both are grounded
  with that binding (every ``?param`` replaced by its bound value).
* What is *stored* (X of an insert, NEW of a replace) is *lifted*: a constant bound to exactly
  one parameter becomes that parameter; a constant bound to none or to several stays.
* Steps: first match everywhere (the paper's implementation decision), the script's own steps.
* Condition sets are sets.
"""

from __future__ import annotations

import copy

__all__ = [
    "NoMatch",
    "BadModification",
    "apply",
    "parse_term",
    "format_term",
    "ground",
    "lift",
    "binding_of",
    "CONDITION_SETS",
]


class NoMatch(Exception):
    """Nothing in the script matches the modification's anchor, X or OLD.

    The paper: "if no matching action is found, then the modification operation returns
    without updating the action database".
    """


class BadModification(ValueError):
    """The modification is not one this reference understands, or its TARGET does not name
    the script (other name, or other number of arguments)."""


# LOCATION of a condition operation -> key of the condition set in the script dict
CONDITION_SETS = {
    "pre-condition()": "pre",  # Π
    "operating-condition()": "operating",  # Ω
    "post-condition(success)": "post",  # Σ
    "post-condition(failure)": "failure",  # Φ
}


# ---------------------------------------------------------------------------------------------
# Terms: a tiny reader and printer of canonical terms.
#
# A term is represented as either
#   * a str: a constant ("knife", "up") or a variable ("?obj"), or
#   * a tuple (name, args) with args a tuple of terms: a compound ("toward(?act2)",
#     "holding(?a,?o)", and zero-argument ones such as "step()").
# ---------------------------------------------------------------------------------------------


def parse_term(text: str):
    """Read one canonical term (whitespace is ignored)."""
    text = "".join(text.split())
    term, end = _read(text, 0)
    if end != len(text):
        raise BadModification(f"unexpected {text[end:]!r} after term in {text!r}")
    return term


def _read(text: str, pos: int):
    start = pos
    while pos < len(text) and text[pos] not in "(),":
        pos += 1
    name = text[start:pos]
    if not name:
        raise BadModification(f"expected a name at position {start} of {text!r}")
    if pos == len(text) or text[pos] != "(":
        return name, pos  # a constant or a variable
    pos += 1  # past "("
    args = []
    if pos < len(text) and text[pos] == ")":
        return (name, ()), pos + 1
    while True:
        arg, pos = _read(text, pos)
        args.append(arg)
        if pos >= len(text):
            raise BadModification(f"missing ')' in {text!r}")
        if text[pos] == ",":
            pos += 1
            continue
        if text[pos] == ")":
            return (name, tuple(args)), pos + 1
        raise BadModification(f"unexpected {text[pos]!r} at position {pos} of {text!r}")


def format_term(term) -> str:
    """Print a term in canonical form (no spaces)."""
    if isinstance(term, str):
        return term
    name, args = term
    return name + "(" + ",".join(format_term(a) for a in args) + ")"


def _is_variable(atom: str) -> bool:
    return atom.startswith("?")


# ---------------------------------------------------------------------------------------------
# Binding, grounding, lifting
# ---------------------------------------------------------------------------------------------


def _param_names(script: dict) -> list[str]:
    """The script's parameter names, in order (each params entry is a one-key dict)."""
    names = []
    for entry in script.get("params", []):
        ((name, _type),) = entry.items()
        names.append(name)
    return names


def binding_of(script: dict, target) -> dict[str, str]:
    """Bind the script's parameters to TARGET's arguments, by position.

    Returns {"?param": value-as-canonical-text}.  A TARGET written with the script's own
    variables binds each parameter to itself.
    """
    if isinstance(target, str):
        target = parse_term(target)
    if isinstance(target, str):
        name, args = target, ()
    else:
        name, args = target
    if name != script["name"]:
        raise BadModification(f"target {format_term(target)} does not name script {script['name']}")
    params = _param_names(script)
    if len(args) != len(params):
        raise BadModification(
            f"target {format_term(target)} has {len(args)} arguments, "
            f"script {script['name']} has {len(params)} parameters"
        )
    return {"?" + p: format_term(a) for p, a in zip(params, args)}


def ground(text: str, binding: dict[str, str]) -> str:
    """Replace every bound ``?param`` in the formula by its value (at any depth)."""

    def walk(term):
        if isinstance(term, str):
            if _is_variable(term) and term in binding:
                return parse_term(binding[term])
            return term
        name, args = term
        return (name, tuple(walk(a) for a in args))

    return format_term(walk(parse_term(text)))


def lift(text: str, binding: dict[str, str]) -> str:
    """Replace every constant bound to exactly one parameter by that parameter.

    A constant bound to two or more parameters is ambiguous and stays; so does one bound to
    none.  Only argument positions are lifted, never a predicate or function name.
    """
    params_of: dict[str, list[str]] = {}
    for param, value in binding.items():
        params_of.setdefault(value, []).append(param)

    def walk(term):
        if isinstance(term, str):
            if not _is_variable(term) and len(params_of.get(term, [])) == 1:
                return params_of[term][0]
            return term
        name, args = term
        return (name, tuple(walk(a) for a in args))

    term = parse_term(text)
    if isinstance(term, str):  # a bare proposition: its name is not an argument
        return term
    name, args = term
    return format_term((name, tuple(walk(a) for a in args)))


def _matches(element: str, pattern: str, binding: dict[str, str]) -> bool:
    """An element of the script matches a formula of the modification when the two are equal
    after both are grounded with the binding."""
    return ground(element, binding) == ground(pattern, binding)


# ---------------------------------------------------------------------------------------------
# The modification predicate
# ---------------------------------------------------------------------------------------------


def _parse_modification(modification: str):
    """Split ``modifyAction(TARGET,OP(...),LOCATION)`` into its parts.

    Returns (target_term, op_name, op_args_as_text, location_text).
    """
    term = parse_term(modification)
    if isinstance(term, str) or term[0] != "modifyAction" or len(term[1]) != 3:
        raise BadModification(f"not a modifyAction(TARGET,OP,LOCATION): {modification}")
    target, op, location = term[1]
    if isinstance(op, str) or op[0] not in ("insert", "remove", "replace"):
        raise BadModification(f"unknown operation in {modification}")
    op_name, op_args = op
    expected_arity = 2 if op_name == "replace" else 1
    if len(op_args) != expected_arity:
        raise BadModification(f"{op_name} takes {expected_arity} argument(s) in {modification}")
    return target, op_name, [format_term(a) for a in op_args], format_term(location)


def _step_location(location: str):
    """``step()`` -> (None, None); ``step(before(S))`` -> ("before", S); after likewise."""
    term = parse_term(location)
    if isinstance(term, str) or term[0] != "step" or len(term[1]) > 1:
        raise BadModification(f"unknown location {location}")
    if not term[1]:
        return None, None
    where = term[1][0]
    if isinstance(where, str) or where[0] not in ("before", "after") or len(where[1]) != 1:
        raise BadModification(f"unknown location {location}")
    return where[0], format_term(where[1][0])


# ---------------------------------------------------------------------------------------------
# The operators
# ---------------------------------------------------------------------------------------------


def apply(script: dict, modification: str) -> dict:
    """Apply one modification predicate to a script; return the modified copy.

    The input dict is never changed (the paper: "a copy of the retrieved action
    representation is created").  Raises NoMatch when nothing matches, BadModification
    when the predicate is malformed or its TARGET does not name this script.
    """
    target, op, args, location = _parse_modification(modification)
    binding = binding_of(script, target)
    result = copy.deepcopy(script)
    if location in CONDITION_SETS:
        key = CONDITION_SETS[location]
        result[key] = _modify_conditions(list(result.get(key, [])), op, args, binding)
    else:
        where, anchor = _step_location(location)
        result["steps"] = _modify_steps(list(result.get("steps", [])), op, args, where, anchor, binding)
    return result


# --- steps: equations (1), (2), (4), (5), (7) -------------------------------------------------


def _first_match(steps: list[str], pattern: str, binding) -> int:
    for i, step in enumerate(steps):
        if _matches(step, pattern, binding):
            return i
    raise NoMatch(f"no step matches {pattern}")


def _nearest_match(steps: list[str], pattern: str, where, anchor, binding) -> int:
    """Index of the step to remove or replace.

    step(): the first step matching the pattern.  step(before(S)) / step(after(S)): the
    nearest step matching the pattern before / after the anchor (the first step matching S),
    scanning backward / forward from it -- the adjacent β of equations (4) and (5).
    """
    if where is None:
        return _first_match(steps, pattern, binding)
    k = _first_match(steps, anchor, binding)
    if where == "before":
        candidates = range(k - 1, -1, -1)
    else:
        candidates = range(k + 1, len(steps))
    for i in candidates:
        if _matches(steps[i], pattern, binding):
            return i
    raise NoMatch(f"no step matching {pattern} {where} {anchor}")


def _modify_steps(steps: list[str], op: str, args: list[str], where, anchor, binding) -> list[str]:
    if op == "insert":
        # (1) O_ins(α,γ,k,↑) := α[α_k / γ;α_k]    (2) O_ins(α,γ,k,↓) := α[α_k / α_k;γ]
        # with step(): appended at the end.
        gamma = lift(args[0], binding)
        if where is None:
            return steps + [gamma]
        k = _first_match(steps, anchor, binding)
        position = k if where == "before" else k + 1
        return steps[:position] + [gamma] + steps[position:]
    if op == "remove":
        # (4) O_del(α,β,k,↑) := α[β;α_k / α_k]    (5) O_del(α,β,k,↓) := α[α_k;β / α_k]
        i = _nearest_match(steps, args[0], where, anchor, binding)
        return steps[:i] + steps[i + 1 :]
    # replace(NEW,OLD): (7) O_rep(α,γ,k) := α[α_k / γ], α_k the step matching OLD
    new, old = args
    i = _nearest_match(steps, old, where, anchor, binding)
    return steps[:i] + [lift(new, binding)] + steps[i + 1 :]


# --- conditions: equations (3), (6), (8) ------------------------------------------------------


def _modify_conditions(conditions: list[str], op: str, args: list[str], binding) -> list[str]:
    """Condition sets are sets (kept as lists without duplicates; compare them as sets)."""
    if op == "insert":
        # (3) O_ins(α,γ,k,C) := α[C / C ∪ {γ}]; γ already there -> unchanged
        return _add(conditions, lift(args[0], binding))
    if op == "remove":
        # (6) O_del(α,β,k,C) := α[C / C − {β}]
        return _remove(conditions, args[0], binding)
    # (8) O_rep: C − {OLD} ∪ {NEW}
    new, old = args
    return _add(_remove(conditions, old, binding), lift(new, binding))


def _add(conditions: list[str], formula: str) -> list[str]:
    if formula in conditions:
        return conditions
    return conditions + [formula]


def _remove(conditions: list[str], pattern: str, binding) -> list[str]:
    """Delete the element matching the pattern.  (Should several elements match once
    grounded -- e.g. holding(?a,ball) and holding(andy,ball) under ?a=andy -- every one of
    them is removed: C − {β} with equality taken after grounding.  The generator never
    produces such cases.)"""
    kept = [c for c in conditions if not _matches(c, pattern, binding)]
    if len(kept) == len(conditions):
        raise NoMatch(f"no condition matches {pattern}")
    return kept
