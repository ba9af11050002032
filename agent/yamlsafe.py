"""Plain YAML, read safely and with line numbers: the reader under every file the kernel loads.

Files are composed into nodes with the safe loader and nothing else: no tag that builds an object and no
alias (``*name``), because a few lines of aliases of aliases ("billion laughs") stand for billions of
values, and none of our files needs one. Booleans are YAML 1.2's (only true/false), so a predicate or a
constant named ``on``, ``off``, ``yes`` or ``no`` stays a name. Every error is a
:class:`~minidiarc.agent.errors.ScriptFileError` naming the file and the line. Nodes keep their marks, so
the readers built on this module (the script codec, the types file, transcripts) can say which line of a
file a later error comes from.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from .errors import ScriptFileError


class SafeLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """The safe loader with YAML 1.2 booleans: only true/false."""


SafeLoader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in SafeLoader.yaml_implicit_resolvers.items()}
for _first in "tTfF":
    SafeLoader.yaml_implicit_resolvers.setdefault(_first, []).insert(
        0, ("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")))

PLAIN_TAGS = frozenset("tag:yaml.org,2002:" + t
                       for t in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp"))
NULL = "tag:yaml.org,2002:null"
BOOL = "tag:yaml.org,2002:bool"


def line(node) -> int:
    """The 1-based line a node starts on."""
    return node.start_mark.line + 1


def kind(node) -> str:
    """What a node is, in words for an error message."""
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    return f"{node.value!r}"


def is_null(node) -> bool:
    return isinstance(node, yaml.ScalarNode) and node.tag == NULL


def read(path: Path) -> str:
    """The text of a file, or an error naming it: unreadable, or not UTF-8."""
    try:
        return path.read_text(encoding="utf-8")
    except OSError as e:
        raise ScriptFileError(str(path), None, f"cannot read: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise ScriptFileError(str(path), None, f"not UTF-8 text ({e.reason})") from None


def text(node, path: str, what: str) -> str:
    """The text of a scalar node, or an error saying that ``what`` should have been text."""
    if not isinstance(node, yaml.ScalarNode) or node.tag == NULL:
        found = "nothing" if isinstance(node, yaml.ScalarNode) else kind(node)
        raise ScriptFileError(path, line(node), f"{what}: expected text, found {found}")
    return node.value


ODD_BREAKS = re.compile("[\x85\u2028\u2029]")
"""Characters YAML counts as line breaks but editors do not show as such: refused, so that every line
number an error names is the line a person finds in their editor."""


def _line_at(text: str, index) -> int | None:
    """The 1-based line (counted in newlines, as editors count) of a character index."""
    return text.count("\n", 0, index) + 1 if isinstance(index, int) else None


def compose(text: str, path: str):
    """The node tree of ``text`` (None for an empty document), refusing anything but plain YAML."""
    odd = ODD_BREAKS.search(text)
    if odd is not None:
        raise ScriptFileError(path, _line_at(text, odd.start()),
                              f"not valid here: the character {odd.group()!r} is a line break editors do not "
                              f"show; use a plain newline")
    try:
        for event in yaml.parse(text, Loader=SafeLoader):
            if isinstance(event, yaml.AliasEvent):
                raise ScriptFileError(path, event.start_mark.line + 1,
                                      f"YAML alias *{event.anchor} is not allowed here "
                                      f"(write the value out in full)")
        node = yaml.compose(text, Loader=SafeLoader)
    except yaml.reader.ReaderError as e:      # a character YAML does not allow: no mark, a position
        at = _line_at(text, e.position)
        char = e.character if isinstance(e.character, str) else chr(e.character)
        raise ScriptFileError(path, at, f"not valid YAML: the character {char!r} is not allowed "
                                        f"({e.reason})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ScriptFileError(path, _line_at(text, mark.index) if mark else None,
                              f"not valid YAML: {getattr(e, 'problem', None) or e}") from None
    if node is not None:
        _refuse_tags(node, path)
    return node


def _refuse_tags(node, path: str) -> None:
    stack = [node]
    while stack:
        n = stack.pop()
        if n.tag not in PLAIN_TAGS:
            raise ScriptFileError(path, line(n), f"YAML tag {n.tag} is not allowed here")
        if isinstance(n, yaml.MappingNode):
            for k, v in n.value:
                stack += [k, v]
        elif isinstance(n, yaml.SequenceNode):
            stack += n.value


def to_python(node):
    """Plain Python of a composed (and tag-checked) node: built from the nodes themselves, because a null
    or empty scalar re-emitted as text does not always parse back."""
    if node is None:
        return None
    loader = SafeLoader("")
    try:
        return loader.construct_document(node)
    finally:
        loader.dispose()


def load(text: str, path: str):
    """Plain Python of a whole document, with :func:`compose`'s refusals."""
    return to_python(compose(text, path))
