"""The action database as a planning problem: scripts, types and beliefs as a unified-planning Problem.

Each script becomes an instantaneous action with the script's parameters, its pre-conditions as
preconditions and its success post-conditions as effects (``not(F)`` deletes F); the type hierarchy
becomes user types, the declared constants objects, the facts the initial state (closed world). What
PDDL's STRIPS fragment cannot say — operating conditions, failure post-conditions, a condition over a
term that is not a parameter or a declared constant — is kept in :attr:`Model.unsaid`, one line per
thing, for the domain's comment, never silently dropped.

The actor trap: left free, the first agent parameter of an action would let the planner make ``brad``
pick up the knife. The robot acts only as itself (or as the robots of its team), so every action whose
script has an agent parameter needs ``may-act`` of its first one, true of the actors alone.

The object trap: a types file's ``object`` written as a PDDL type is PDDL's own root ``object``, and
every root type would read back as its child; :func:`pddl_type_name` keeps the two apart.

unified-planning is imported when a model is first built, not with this module: importing it takes
about a second, and the REPL's first prompt must not wait for it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import Iterable

from ..errors import UnknownNameError
from ..script import ActionScript
from ..terms import Compound, Const, Var, is_negation, variables
from ..types import TypeSystem

ACTING = "acting-agent"
"""For a planner (not for export): the actors' own type, below their declared one; each action's actor
parameter has it, so no tuple with another actor is ever ground (equal to ``may-act``, and far smaller).
In the same mode a parameter that no pre- or post-condition names is left out of the action and called
with the first constant of its type: every value would give the same action, and grounding each is
what makes a large store slow."""

ACTS = "may-act"
"""The static predicate naming who may be the actor of a planned action (hyphenated: no script's or
types file's predicate is read as one, as the kernel's names keep ``-`` for locations)."""

@cache
def up():
    """unified_planning.shortcuts, imported on first use (and its credits banner silenced)."""
    import unified_planning.shortcuts as shortcuts
    shortcuts.get_environment().credits_stream = None
    return shortcuts


@dataclass
class Model:
    """A unified-planning Problem and the maps back to the kernel's values."""
    problem: object
    scripts: dict[str, ActionScript]             # UP action name -> script
    objects: dict[str, object]                   # constant name -> UP Object
    fluents: dict[str, object]                   # predicate -> UP Fluent
    unsaid: list[str] = field(default_factory=list)

    layouts: dict[str, dict[str, Const]] = field(default_factory=dict)

    def action(self, instance) -> Compound:
        """A plan's action instance as the ground goal that calls the script: ``pickUp(self,knife)``."""
        script = self.scripts[instance.action.name]
        given = iter(Const(p.object().name) for p in instance.actual_parameters)
        fixed = self.layouts.get(script.name, {})
        return Compound(script.name, tuple(fixed[p.name] if p.name in fixed else next(given) for p in script.params))


def pddl_type_name(name: str, types: TypeSystem) -> str:
    """A type's name in the problem: the types file's, except that ``object`` (PDDL's root type, which
    every type without a parent is written under) gets a ``_`` until it names no other type."""
    if name.lower() != "object":
        return name
    out = name + "_"
    while out in types.parents:
        out += "_"
    return out


class _Builder:
    """One build of a :class:`Model`: types and fluents made once, each script an action."""

    def __init__(self, types: TypeSystem, name: str, signatures: dict[str, tuple[str, ...]],
                 actors: tuple[str, ...] = (), acting: str | None = None):
        self.t = types
        self.actors = actors
        self.acting = acting          # the actors' one declared type, when they get a type of their own
        self.signatures = signatures
        self.u = up()
        self.problem = self.u.Problem(name)
        self.types: dict[str, object] = {}
        self.fluents: dict[str, object] = {}
        self.objects: dict[str, object] = {}
        self.unsaid: list[str] = []
        self.acts = None
        self.layouts: dict[str, dict[str, Const]] = {}

    def type(self, name: str):
        if name == ACTING:
            if name not in self.types:
                self.types[name] = self.u.UserType(ACTING, self.type(self.acting))
            return self.types[name]
        if name not in self.types:
            parent = self.t.parents.get(name)
            father = self.type(parent) if parent is not None else None
            self.types[name] = self.u.UserType(pddl_type_name(name, self.t), father)
        return self.types[name]

    def fluent(self, functor: str, arity: int):
        """The fluent of a predicate (typed by :func:`signatures`); None when the predicate cannot be typed
        or this use has another number of arguments."""
        sig = self.signatures.get(functor)
        if sig is None or len(sig) != arity:
            return None
        if functor not in self.fluents:
            params = {f"x{i}": self.type(t) for i, t in enumerate(sig)}
            f = self.u.Fluent(functor, self.u.BoolType(), **params)
            self.problem.add_fluent(f, default_initial_value=False)
            self.fluents[functor] = f
        return self.fluents[functor]

    def obj(self, name: str):
        if name not in self.objects:
            acts = self.acting is not None and name in self.actors
            o = self.u.Object(name, self.type(ACTING if acts else self.t.constants[name]))
            self.problem.add_object(o)
            self.objects[name] = o
        return self.objects[name]

    def arg_type(self, term, ptypes: dict[str, str]) -> str | None:
        """The type of a condition's argument, or None when STRIPS cannot say it."""
        if type(term) is Var:
            return ptypes.get(term.name)
        if type(term) is Const:
            return self.t.constants.get(term.name)
        return None

    def atom(self, formula: Compound, ptypes: dict[str, str], params: dict):
        """A literal as (expression, positive), or None (with the reason kept) when STRIPS cannot say it."""
        neg = is_negation(formula)
        atom = formula.args[0] if neg else formula
        if type(atom) is not Compound:
            return None
        ts = tuple(self.arg_type(a, ptypes) for a in atom.args)
        if None in ts:
            return None
        fluent = self.fluent(atom.functor, len(ts))
        if fluent is None:
            return None
        args = [params[a.name] if type(a) is Var else self.obj(a.name) for a in atom.args]
        return fluent(*args), not neg

    def action(self, script: ActionScript):
        actor = next((p for p in script.params if self.t.is_subtype(p.type, "agent")), None) \
            if self.t.has_type("agent") else None
        typed = self.acting is not None and actor is not None
        if typed and not self.t.is_subtype(self.acting, actor.type):
            return None                      # none of the actors could be its actor
        layout = {}                          # a parameter no condition names -> the one value it is planned with
        if self.acting is not None:
            named = {v for f in (*script.pre, *script.post) for v in variables(f)}
            for p in script.params:
                if p.var not in named and p is not actor:
                    values = self.t.constants_of(p.type)
                    if not values:
                        return None          # no value to call it with
                    layout[p.name] = Const(values[0])
        self.layouts[script.name] = layout
        params = {p.name: self.type(ACTING if typed and p is actor else p.type) for p in script.params
                  if p.name not in layout}
        a = self.u.InstantaneousAction(script.name, **params)
        ps = {p.name: a.parameter(p.name) for p in script.params if p.name not in layout}
        ptypes = script.param_types
        if actor is not None and not typed:
            a.add_precondition(self.acts_fluent()(ps[actor.name]))
        for kind, conds in (("pre-condition", script.pre), ("success post-condition", script.post)):
            for f in conds:
                said = self.atom(f, ptypes, ps)
                if said is None:
                    self.unsaid.append(f"{script.name}: the {kind} {f} (an argument that is not a parameter "
                                       f"or a declared constant, or a predicate with no one type per argument)")
                elif kind == "pre-condition":
                    a.add_precondition(said[0] if said[1] else self.u.Not(said[0]))
                else:
                    a.add_effect(said[0], said[1])
        for f in script.operating:
            self.unsaid.append(f"{script.name}: the operating condition {f} (must hold while it runs)")
        for f in script.failure:
            self.unsaid.append(f"{script.name}: the failure post-condition {f} (holds if it fails)")
        self.problem.add_action(a)
        return a

    def acts_fluent(self):
        if self.acts is None:
            self.acts = self.u.Fluent(ACTS, self.u.BoolType(), x0=self.type("agent"))
            self.problem.add_fluent(self.acts, default_initial_value=False)
        return self.acts


def build(types: TypeSystem, scripts: Iterable[ActionScript], facts: Iterable[Compound] = (),
          goal: Iterable[Compound] = (), actors: Iterable[str] = ("self",), name: str = "minidiarc",
          actors_typed: bool = False, check: bool = True, typed_by: Iterable[ActionScript] | None = None) -> Model:
    """The planning problem of ``scripts`` (current versions) from ``facts`` to ``goal``.

    Every declared constant is an object; predicates are typed by ``typed_by`` (default: ``scripts``); facts that are not ground positive atoms of the domain are
    left out (the world is closed); a goal over an unknown predicate or constant raises
    :class:`UnknownNameError` naming it (see :func:`check_formulas`).
    """
    goal, scripts = tuple(goal), tuple(scripts)
    if check:
        check_formulas(types, goal, scripts, "the goal")
    actors = tuple(a for a in actors if a in types.constants)
    kinds = {types.constants[a] for a in actors}
    acting = kinds.pop() if actors_typed and len(kinds) == 1 else None
    b = _Builder(types, name, signatures(types, scripts if typed_by is None else typed_by), actors, acting)
    for c in types.constants:
        b.obj(c)
    by_name = {}
    for s in scripts:
        a = b.action(s)
        if a is not None:
            by_name[a.name] = s
    if types.has_type("agent") and acting is None:
        acts = b.acts_fluent()
        for who in actors:
            if who in b.objects:
                b.problem.set_initial_value(acts(b.objects[who]), True)
    for g in goal:
        said = b.atom(g, {}, {})
        if said is None:
            raise UnknownNameError("predicate", (g.args[0] if is_negation(g) else g).functor,
                                   tuple(b.signatures), "the goal")
        b.problem.add_goal(said[0] if said[1] else b.u.Not(said[0]))
    for f in facts:
        if type(f) is Compound and not is_negation(f) and f.functor in b.signatures \
                and all(type(a) is Const and a.name in b.objects for a in f.args):
            said = b.atom(f, {}, {})
            if said is not None:
                b.problem.set_initial_value(said[0], True)
    return Model(b.problem, by_name, b.objects, b.fluents, b.unsaid, b.layouts)


def signatures(types: TypeSystem, scripts: Iterable[ActionScript]) -> dict[str, tuple[str, ...]]:
    """Predicate -> argument types: the types file's, else per argument the narrowest type above every
    use in the scripts' conditions (a predicate whose uses share no type is left out: STRIPS cannot type it)."""
    declared = dict(types.predicates or {})
    uses: dict[str, list] = {}
    for s in scripts:
        ptypes = s.param_types
        for conds in (s.pre, s.operating, s.post, s.failure):
            for f in conds:
                atom = f.args[0] if is_negation(f) else f
                if type(atom) is not Compound or atom.functor in declared:
                    continue
                ts = [ptypes.get(a.name) if type(a) is Var else
                      types.constants.get(a.name) if type(a) is Const else None for a in atom.args]
                prev = uses.setdefault(atom.functor, ts)
                if prev is not ts:
                    if prev is None or len(prev) != len(ts):
                        uses[atom.functor] = None
                    else:
                        uses[atom.functor] = [_common(types, x, y) for x, y in zip(prev, ts)]
    out = dict(declared)
    for p, ts in uses.items():
        if ts is not None and None not in ts:
            out[p] = tuple(ts)
    return out


def _common(types: TypeSystem, a: str | None, b: str | None) -> str | None:
    """The narrowest type that ``a`` and ``b`` both are, or None."""
    if a is None or b is None:
        return None
    t = a
    while t is not None and not types.is_subtype(b, t):
        t = types.parents[t]
    return t


def known_predicates(types: TypeSystem, scripts: Iterable[ActionScript]) -> dict[str, int]:
    """Predicate -> arity: the types file's, and any a script's conditions use."""
    out = {p: len(ts) for p, ts in (types.predicates or {}).items()}
    for s in scripts:
        for conds in (s.pre, s.operating, s.post, s.failure):
            for f in conds:
                atom = f.args[0] if is_negation(f) else f
                if type(atom) is Compound:
                    out.setdefault(atom.functor, len(atom.args))
    return out


def check_formulas(types: TypeSystem, formulas: Iterable[Compound], scripts: Iterable[ActionScript],
                   where: str) -> None:
    """Every formula is a (negated) predicate the domain knows over declared constants, or the error
    names the unknown predicate or constant."""
    known = known_predicates(types, scripts)
    for f in formulas:
        atom = f.args[0] if is_negation(f) else f
        if type(atom) is not Compound:
            raise UnknownNameError("predicate", str(atom), tuple(known), where)
        if atom.functor not in known:
            raise UnknownNameError("predicate", atom.functor, tuple(known), where)
        if known[atom.functor] != len(atom.args):
            from ..errors import ArityError
            raise ArityError("predicate", atom.functor, known[atom.functor], len(atom.args), where)
        for a in atom.args:
            if type(a) is not Const:
                raise UnknownNameError("constant", str(a), tuple(types.constants), where)
            if a.name not in types.constants:
                raise UnknownNameError("constant", a.name, tuple(types.constants), where)
