"""The script file format (docs/scripts.md "The script file") to and from :class:`ActionScript`.

Reading never executes code: :mod:`~minidiarc.agent.yamlsafe` composes the YAML into nodes, and the nodes
are read here one by one, so every error names the file, the line, what was found and what was expected. The
same checks serve the plain-dict form used on the bus and in the store's journal (:func:`from_dict`).
Writing is done by hand, so files look the same whoever wrote them and ``load(dump(s)) == s``.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from . import yamlsafe
from .errors import FormulaSyntaxError, ScriptError, ScriptFileError
from .script import CONDITION_KINDS, ActionScript, CondSet, Param
from .terms import Compound, parse_formula, parse_term
from .yamlsafe import kind as _kind, line as _line, text as _scalar

compose = yamlsafe.compose
node_to_python = yamlsafe.to_python
"""The node reader under :func:`script_from_node`, for the formats that embed scripts (transcripts)."""

KEYS = ("name", "description", "say", "primitive", "params") + CONDITION_KINDS + ("steps",)
_KEY_SET = frozenset(KEYS)


@dataclass
class SourceMap:
    """Line numbers (1-based) of the parts of one script file, for errors found after reading."""
    path: str
    lines: dict[tuple, int] = field(default_factory=dict)

    def line(self, *key) -> int | None:
        return self.lines.get(tuple(key), self.lines.get(("name",)))


# --- reading ----------------------------------------------------------------------------------------

def script_from_node(node, path: str) -> tuple[ActionScript, SourceMap]:
    if node is None:
        raise ScriptFileError(path, 1, "the file is empty; expected a script with at least 'name'")
    if not isinstance(node, yaml.MappingNode):
        raise ScriptFileError(path, _line(node), f"expected a mapping with keys such as name, params, steps; found {_kind(node)}")
    smap = SourceMap(path)
    fields: dict[str, Any] = {}
    seen = {}
    for knode, vnode in node.value:
        key = _scalar(knode, path, "a key")
        if key not in _KEY_SET:
            close = difflib.get_close_matches(key, KEYS, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ScriptFileError(path, _line(knode), f"unknown key {key!r}{hint}; expected one of {', '.join(KEYS)}")
        if key in seen:
            raise ScriptFileError(path, _line(knode), f"key {key!r} appears twice (first on line {seen[key]})")
        seen[key] = _line(knode)
        smap.lines[(key,)] = _line(knode)
        fields[key] = (vnode, _line(vnode))
    if "name" not in fields:
        raise ScriptFileError(path, _line(node), "missing key 'name'")

    name_node = fields["name"][0]
    name = _scalar(name_node, path, "name")
    primitive = False
    if "primitive" in fields:
        pnode = fields["primitive"][0]
        if not (isinstance(pnode, yaml.ScalarNode) and pnode.tag == "tag:yaml.org,2002:bool"):
            raise ScriptFileError(path, _line(pnode), f"primitive: expected true or false, found {_kind(pnode)}")
        primitive = pnode.value.lower() == "true"
    description = None
    if "description" in fields:
        dnode = fields["description"][0]
        if not (isinstance(dnode, yaml.ScalarNode) and dnode.tag == "tag:yaml.org,2002:null"):
            description = _scalar(dnode, path, "description")

    say = []
    if "say" in fields:
        for i, item in enumerate(_seq(fields["say"][0], path, "say")):
            smap.lines[("say", i)] = _line(item)
            say.append(_scalar(item, path, "say"))

    params = []
    if "params" in fields:
        pnode = fields["params"][0]
        for i, item in enumerate(_seq(pnode, path, "params")):
            smap.lines[("params", i)] = _line(item)
            if not (isinstance(item, yaml.MappingNode) and len(item.value) == 1):
                raise ScriptFileError(path, _line(item), f"params: expected an item 'name: type', found {_kind(item)}")
            k, v = item.value[0]
            pname, ptype = _scalar(k, path, "a parameter name"), _scalar(v, path, f"the type of parameter {k.value}")
            try:
                params.append(Param(pname.lstrip("?"), ptype))
            except ScriptError as e:
                raise ScriptFileError(path, _line(item), str(e)) from None

    conds = {}
    for kind in CONDITION_KINDS:
        items = []
        if kind in fields:
            for i, item in enumerate(_seq(fields[kind][0], path, kind)):
                smap.lines[(kind, i)] = _line(item)
                items.append(_formula(item, path, kind))
        conds[kind] = CondSet(items)

    steps = []
    if "steps" in fields:
        if primitive:
            raise ScriptFileError(path, fields["steps"][1], "a primitive has no steps (remove 'steps' or 'primitive: true')")
        for i, item in enumerate(_seq(fields["steps"][0], path, "steps")):
            smap.lines[("steps", i)] = _line(item)
            steps.append(_formula(item, path, "steps"))
    try:
        script = ActionScript(name=name, params=tuple(params), steps=tuple(steps), primitive=primitive,
                              description=description, say=tuple(say), **conds)
    except ScriptError as e:
        raise ScriptFileError(path, _line(name_node), str(e)) from None
    return script, smap


def _seq(node, path, key):
    if isinstance(node, yaml.ScalarNode) and node.tag == "tag:yaml.org,2002:null":
        return []
    if not isinstance(node, yaml.SequenceNode):
        raise ScriptFileError(path, _line(node), f"{key}: expected a list, found {_kind(node)}")
    return node.value


def _formula(node, path, key):
    text = _scalar(node, path, f"an item of {key}")
    try:
        return parse_formula(text)
    except FormulaSyntaxError as e:
        raise ScriptFileError(path, _line(node), f"{key}: {e}") from None


def loads(text: str, path: str = "<text>") -> ActionScript:
    return script_from_node(compose(text, path), path)[0]


def load_with_map(path: str | Path) -> tuple[ActionScript, SourceMap]:
    path = Path(path)
    script, smap = script_from_node(yamlsafe.compose(yamlsafe.read(path), str(path)), str(path))
    if script.name != path.stem:
        raise ScriptFileError(str(path), smap.line("name"),
                              f"the file of script {script.name!r} must be named {script.name}.yaml")
    return script, smap


def load(path: str | Path) -> ActionScript:
    return load_with_map(path)[0]


# --- the plain-dict form (bus, journal) -------------------------------------------------------------

def to_dict(script: ActionScript) -> dict:
    out: dict[str, Any] = {"name": script.name}
    if script.description:
        out["description"] = script.description
    if script.say:
        out["say"] = list(script.say)
    if script.primitive:
        out["primitive"] = True
    out["params"] = [{p.name: p.type} for p in script.params]
    for kind in CONDITION_KINDS:
        out[kind] = [str(f) for f in script.conditions(kind)]
    if not script.primitive:
        out["steps"] = [str(s) for s in script.steps]
    return out


def from_dict(data, where: str = "<script>") -> ActionScript:
    """The inverse of :func:`to_dict`, with the same checks as reading a file (no line numbers)."""
    if not isinstance(data, dict):
        raise ScriptFileError(where, None, f"expected a script mapping, found {type(data).__name__}")
    if not _KEY_SET.issuperset(data):
        unknown = set(data) - _KEY_SET
        raise ScriptFileError(where, None, f"unknown key(s) {sorted(unknown)}; expected some of {', '.join(KEYS)}")
    get = data.get
    try:
        name = data["name"]
        return ActionScript.from_parts(name, tuple(map(_param, get("params") or ())),
                                       CondSet.of_formulas(_formulas(get("pre"), "pre")),
                                       CondSet.of_formulas(_formulas(get("operating"), "operating")),
                                       CondSet.of_formulas(_formulas(get("post"), "post")),
                                       CondSet.of_formulas(_formulas(get("failure"), "failure")),
                                       _formulas(get("steps"), "steps"), bool(get("primitive", False)),
                                       get("description"), tuple(get("say") or ()))
    except KeyError:
        raise ScriptFileError(where, None, "missing key 'name'") from None
    except (ScriptError, FormulaSyntaxError) as e:
        raise ScriptFileError(where, None, str(e)) from None


def _param(item) -> Param:
    if type(item) is dict and len(item) == 1:
        (pname, ptype), = item.items()
        if type(pname) is str and type(ptype) is str:
            return _checked_param(pname.lstrip("?"), ptype)
    if not (isinstance(item, dict) and len(item) == 1):
        raise ScriptError(f"params: expected an item 'name: type', found {item!r}")
    (pname, ptype), = item.items()
    return Param(str(pname).lstrip("?"), ptype)       # raises the error that names what is wrong


@lru_cache(maxsize=1 << 16)
def _checked_param(name: str, type_: str) -> Param:
    """One shared, checked Param per (name, type): stores repeat the same few thousand (Params are
    immutable, and a failed check is not cached)."""
    return Param(name, type_)


def _formulas(texts, key) -> tuple:
    """The formulas of a list of texts (None: none)."""
    if not texts and (texts is None or texts == []):
        return ()
    if not isinstance(texts, list):
        raise ScriptError(f"{key}: expected a list, found {type(texts).__name__}")
    out = []
    for text in texts:
        if type(text) is not str:
            if not isinstance(text, str):
                raise ScriptError(f"{key}: expected a formula as text, found {text!r}")
            text = str(text)
        f = parse_term(text)
        out.append(f if type(f) is Compound else parse_formula(text))   # raises: a formula is expected
    return tuple(out)


# --- writing ----------------------------------------------------------------------------------------

def dumps(script: ActionScript) -> str:
    """The script in the file format: block lists, one formula per line, empty sets as ``[]``."""
    lines = [f"name: {script.name}"]
    if script.description:
        lines.append("description: " + yaml.safe_dump(script.description, default_style=None,
                                                       width=1 << 16).strip().removesuffix("...").strip())
    if script.say:
        lines.append("say:")
        lines += [f"  - {frame}" for frame in script.say]
    if script.primitive:
        lines.append("primitive: true")
    if script.params:
        lines.append("params:")
        lines += [f"  - {p.name}: {p.type}" for p in script.params]
    else:
        lines.append("params: []")
    keys = CONDITION_KINDS if script.primitive else CONDITION_KINDS + ("steps",)
    for key in keys:
        items = script.steps if key == "steps" else script.conditions(key).items
        if items:
            lines.append(f"{key}:")
            lines += [f"  - {f}" for f in items]
        else:
            lines.append(f"{key}: []")
    return "\n".join(lines) + "\n"


def dumps_all(scripts) -> str:
    """Several scripts as YAML documents separated by ``---`` (``scripts show --all-versions``)."""
    return "---\n".join(dumps(s) for s in scripts)
