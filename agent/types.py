"""The type hierarchy, typed constants, typed functions and predicate signatures.

A :class:`TypeSystem` is an immutable value read from a ``types.yaml`` (docs/scripts.md "The types file"): types
form a forest (``thing > agent, object``), constants have one type, functions such as ``toward(agent) ->
direction`` build compound arguments, and predicates optionally fix their argument types so that
conditions are checked too. It answers ``is_subtype`` and ``type_of``; checking conditions, steps and
whole scripts against it is :mod:`minidiarc.agent.typecheck`'s job.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from . import yamlsafe
from .errors import ArgumentTypeError, ArityError, ScriptFileError, TypeCheckError, UnknownNameError
from .terms import NAME_RE, Const, Term, Var


@dataclass(frozen=True)
class FunctionType:
    """A typed function symbol: ``toward: {args: [agent], type: direction}``."""
    args: tuple[str, ...]
    result: str


@dataclass(frozen=True)
class TypeSystem:
    parents: Mapping[str, str | None]
    constants: Mapping[str, str]
    functions: Mapping[str, FunctionType] = field(default_factory=dict)
    predicates: Mapping[str, tuple[str, ...]] | None = None

    def __post_init__(self):
        parents = MappingProxyType(dict(self.parents))
        for child, parent in parents.items():
            if parent is not None and parent not in parents:
                raise UnknownNameError("type", parent, tuple(parents), where=f"the parent of {child}")
        for child in parents:  # no cycles
            seen, t = set(), child
            while t is not None:
                if t in seen:
                    raise TypeCheckError(f"the type hierarchy has a cycle through {child}")
                seen.add(t)
                t = parents[t]
        for c, t in self.constants.items():
            if t not in parents:
                raise UnknownNameError("type", t, tuple(parents), where=f"the type of constant {c}")
        for f, ft in self.functions.items():
            for t in (*ft.args, ft.result):
                if t not in parents:
                    raise UnknownNameError("type", t, tuple(parents), where=f"function {f}")
        if self.predicates is not None:
            for p, ts in self.predicates.items():
                for t in ts:
                    if t not in parents:
                        raise UnknownNameError("type", t, tuple(parents), where=f"predicate {p}")
            object.__setattr__(self, "predicates", MappingProxyType(dict(self.predicates)))
        object.__setattr__(self, "parents", parents)
        object.__setattr__(self, "constants", MappingProxyType(dict(self.constants)))
        object.__setattr__(self, "functions", MappingProxyType(dict(self.functions)))
        object.__setattr__(self, "_ancestors", {t: self._chain(t) for t in parents})

    def _chain(self, t: str) -> frozenset[str]:
        out = set()
        while t is not None:
            out.add(t)
            t = self.parents[t]
        return frozenset(out)

    # --- questions ------------------------------------------------------------------------------

    def has_type(self, name: str) -> bool:
        return name in self.parents

    def require_type(self, name: str, where: str = "") -> str:
        if name not in self.parents:
            raise UnknownNameError("type", name, tuple(self.parents), where)
        return name

    def is_subtype(self, sub: str, sup: str) -> bool:
        """``sub`` is ``sup`` or one of its descendants."""
        anc = self._ancestors.get(sub)
        return anc is not None and sup in anc

    def type_of(self, term: Term, param_types: Mapping[str, str] | None = None, where: str = "") -> str:
        """The type of an argument: a parameter's declared type, a constant's, or a function's result."""
        kind = type(term)
        if kind is Var:
            if param_types is None or term.name not in param_types:
                known = tuple("?" + p for p in (param_types or {}))
                raise UnknownNameError("parameter", str(term), known, where)
            return param_types[term.name]
        if kind is Const:
            t = self.constants.get(term.name)
            if t is None:
                raise UnknownNameError("constant", term.name, tuple(self.constants), where)
            return t
        fn = self.functions.get(term.functor)
        if fn is None:
            raise UnknownNameError("function", term.functor, tuple(self.functions), where)
        if len(term.args) != len(fn.args):
            raise ArityError("function", term.functor, len(fn.args), len(term.args), where)
        for i, (a, want) in enumerate(zip(term.args, fn.args)):
            got = self.type_of(a, param_types, where)
            if not self.is_subtype(got, want):
                raise ArgumentTypeError(str(term), i, str(a), want, got, where)
        return fn.result

    def with_constants(self, extra: Mapping[str, str]) -> "TypeSystem":
        """A copy that also knows ``extra`` constants (people met at run time, a transcript's speakers)."""
        merged = dict(self.constants)
        merged.update(extra)
        return TypeSystem(self.parents, merged, self.functions, self.predicates)

    def constants_of(self, t: str) -> tuple[str, ...]:
        """Every constant whose type is ``t`` or a subtype of it, sorted (the planner's objects)."""
        return tuple(sorted(c for c, ct in self.constants.items() if self.is_subtype(ct, t)))

    # --- files ----------------------------------------------------------------------------------

    def to_dict(self) -> dict:
        out = {"types": dict(self.parents), "constants": dict(self.constants)}
        if self.functions:
            out["functions"] = {f: {"args": list(ft.args), "type": ft.result} for f, ft in self.functions.items()}
        if self.predicates is not None:
            out["predicates"] = {p: list(ts) for p, ts in self.predicates.items()}
        return out


_TYPE_KEYS = {"types", "constants", "functions", "predicates"}


def types_from_dict(data, path: str = "<types>") -> TypeSystem:
    """Build a TypeSystem from the parsed YAML of a types file, with file-named errors."""
    if not isinstance(data, dict):
        raise ScriptFileError(path, 1, f"expected a mapping with keys {sorted(_TYPE_KEYS)}, found {type(data).__name__}")
    unknown = set(data) - _TYPE_KEYS
    if unknown:
        raise ScriptFileError(path, None, f"unknown key(s) {sorted(unknown)}; expected some of {sorted(_TYPE_KEYS)}")
    if not isinstance(data.get("types"), dict):
        raise ScriptFileError(path, None, "'types' must be a mapping of child: parent (null for a root)")

    def names(section: str, mapping) -> dict:
        if mapping is None:
            return {}
        if not isinstance(mapping, dict):
            raise ScriptFileError(path, None, f"'{section}' must be a mapping")
        for k in mapping:
            if not isinstance(k, str) or not NAME_RE.match(k):
                raise ScriptFileError(path, None, f"'{section}': {k!r} is not a valid name")
        return mapping

    functions = {}
    for f, spec in names("functions", data.get("functions")).items():
        if not (isinstance(spec, dict) and isinstance(spec.get("args"), list) and isinstance(spec.get("type"), str)):
            raise ScriptFileError(path, None, f"function {f}: expected {{args: [types], type: type}}, found {spec!r}")
        functions[f] = FunctionType(tuple(spec["args"]), spec["type"])
    predicates = data.get("predicates")
    if predicates is not None:
        predicates = {p: tuple(ts) for p, ts in names("predicates", predicates).items()}
    try:
        return TypeSystem(names("types", data["types"]), names("constants", data.get("constants")),
                          functions, predicates)
    except TypeCheckError as e:
        raise ScriptFileError(path, None, str(e)) from None


def load_types(path: str | Path) -> TypeSystem:
    path = Path(path)
    return types_from_dict(yamlsafe.load(yamlsafe.read(path), str(path)), str(path))


def shipped_types_path() -> Path:
    from importlib import resources
    return Path(str(resources.files("minidiarc.scripts_db").joinpath("types.yaml")))
