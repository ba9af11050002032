"""Bus messages: one versioned JSON envelope for every request, reply and event.

On the wire a message is a UTF-8 JSON object (at most :data:`MAX_MESSAGE_BYTES`)::

    {"v": 1, "kind": "lookup", "id": "3f2a...", "sender": "robot/goals", "body": {...}}

- ``v``      -- the envelope version, :data:`VERSION`; anything else is refused.
- ``kind``   -- what the message is: a request kind (``"lookup"``), :data:`REPLY` or :data:`ERROR` for
                answers, an event kind for published events. A name: letters, digits, ``_``, ``-``, ``.``.
- ``id``     -- a request's id; its reply (or error) carries the same id, so answers can be matched.
- ``sender`` -- who sent it (``"<agent>/<component>"`` by convention; informative only).
- ``body``   -- a JSON object. Goal predicates and other terms travel as strings in their canonical
                text form (``"holding(?a1,?o1)"``); :func:`encode` writes any term, and any tuple, set
                or frozenset of terms, that way, and the receiver parses them back with
                :meth:`Message.formula`, :meth:`Message.term` or :meth:`Message.formulas`.

An error reply has kind :data:`ERROR` and body ``{"error": "<ExceptionClassName>", "message": "..."}``.
Unknown top-level fields are ignored (a newer sender may add some without breaking this reader).

The design choice: the envelope is checked completely at the boundary (:func:`decode`), and body fields
are checked when a handler reads them, with errors (:class:`~minidiarc.agent.errors.MessageError`) that
name the field, what was expected and what was found -- a malformed message never reaches a handler
as a half-valid value.
"""

from __future__ import annotations

import itertools
import json
import os
import re
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

from .errors import FormulaSyntaxError, MessageError
from .terms import Compound, Term, is_term, parse_term

VERSION = 1
"""The envelope version this module writes and accepts."""

MAX_MESSAGE_BYTES = 1 << 20
"""The largest encoded message (1 MiB) that :func:`encode` writes and :func:`decode` accepts."""

MAX_ERROR_TEXT = 4000
"""The longest error text an error reply carries."""

REPLY = "reply"
"""The kind of a successful answer to a request."""

ERROR = "error"
"""The kind of an error answer; its body is ``{"error": class name, "message": text}``."""

KIND_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")

_MISSING = object()


def _reseed() -> None:
    global _ID_PREFIX, _ID_COUNT
    _ID_PREFIX, _ID_COUNT = os.urandom(8).hex(), itertools.count()


_reseed()
os.register_at_fork(after_in_child=_reseed)


def new_id() -> str:
    """A fresh message id, 32 hex digits: a random prefix of this process and a count (unique without
    drawing 16 random bytes and building a UUID for each of the dozen messages an utterance makes)."""
    return f"{_ID_PREFIX}{next(_ID_COUNT):016x}"


@dataclass(frozen=True)
class Message:
    """One bus message. Built checked; the body is a read-only view of a JSON object."""

    kind: str
    body: Mapping[str, Any] = field(default_factory=dict)
    id: str = field(default_factory=new_id)
    sender: str = ""

    def __post_init__(self):
        if not isinstance(self.kind, str) or not KIND_RE.match(self.kind):
            raise MessageError(f"message kind must be a name (letters, digits, '_', '-', '.'), "
                               f"found {self.kind!r}")
        if not isinstance(self.id, str):
            raise MessageError(f"message id must be a string, found {type(self.id).__name__}")
        if not isinstance(self.sender, str):
            raise MessageError(f"message sender must be a string, found {type(self.sender).__name__}")
        if not isinstance(self.body, Mapping):
            raise MessageError(f"message body must be an object, found {type(self.body).__name__}")
        for k in self.body:
            if type(k) is not str and not isinstance(k, str):
                raise MessageError(f"message body keys must be strings, found {k!r}")
        if not isinstance(self.body, MappingProxyType):
            raw = dict(self.body)
            object.__setattr__(self, "body", MappingProxyType(raw))
            object.__setattr__(self, "_raw", raw)      # what encode serialises (no copy of the view)

    @classmethod
    def _decoded(cls, kind: str, body: dict, id: str, sender: str) -> "Message":
        """A message from :func:`decode`, which has checked every field's type and owns ``body`` (a
        fresh JSON object, whose keys are strings): only the kind's form is left to check."""
        if not KIND_RE.match(kind):
            raise MessageError(f"message kind must be a name (letters, digits, '_', '-', '.'), found {kind!r}")
        self = object.__new__(cls)
        put = object.__setattr__
        put(self, "kind", kind)
        put(self, "body", MappingProxyType(body))
        put(self, "id", id)
        put(self, "sender", sender)
        put(self, "_raw", body)
        return self

    # --- answers --------------------------------------------------------------------------------

    def reply(self, body: Mapping[str, Any] | None = None, sender: str = "") -> "Message":
        """The successful answer to this request: kind :data:`REPLY`, the same id."""
        return Message(REPLY, body or {}, self.id, sender)

    def error_reply(self, exc: BaseException, sender: str = "") -> "Message":
        """The error answer to this request, naming the exception's class and its message."""
        return error_message(exc, self.id, sender)

    # --- reading body fields, checked -----------------------------------------------------------

    def field(self, name: str, types: type | tuple[type, ...], default: Any = _MISSING) -> Any:
        """The body field ``name``, which must be of ``types``; without ``default`` it is required."""
        if name not in self.body:
            if default is not _MISSING:
                return default
            raise MessageError(f"{self.kind} message: missing field {name!r}")
        value = self.body[name]
        # bool is an int in Python, but not a number in a message
        if isinstance(value, bool) and bool not in _as_tuple(types):
            value_ok = False
        else:
            value_ok = isinstance(value, types)
        if not value_ok:
            raise MessageError(f"{self.kind} message: field {name!r} must be {_type_words(types)}, "
                               f"found {_json_type(value)} {_short(value)}")
        return value

    def text(self, name: str, default: Any = _MISSING) -> str:
        return self.field(name, str, default)

    def term(self, name: str) -> Term:
        """A term carried in canonical text form in field ``name``."""
        return self.parse_text(name, self.text(name), formula=False)

    def formula(self, name: str) -> Compound:
        """A formula (a predicate or ``not(...)``) carried in canonical text form in field ``name``."""
        return self.parse_text(name, self.text(name), formula=True)

    def formulas(self, name: str, default: Any = _MISSING) -> tuple[Compound, ...]:
        """A list of formulas in canonical text form in field ``name``, in order."""
        if name not in self.body and default is not _MISSING:
            return default
        items = self.field(name, list)
        out = []
        for i, item in enumerate(items):
            where = f"{name}[{i}]"
            if not isinstance(item, str):
                raise MessageError(f"{self.kind} message: field {where!r} must be a formula as text, "
                                   f"found {_json_type(item)} {_short(item)}")
            out.append(self.parse_text(where, item, formula=True))
        return tuple(out)

    def parse_text(self, where: str, text: str, formula: bool) -> Term:
        """A term (a formula, with ``formula``) that this message carries as text at ``where`` (a field, an
        item of one, a key of a mapping): an error names the message's kind and the place."""
        try:
            term = parse_term(text)
        except FormulaSyntaxError as e:
            why = e if len(text) <= 200 else (f"cannot parse {_short(text)} ({len(text)} characters) at column "
                                              f"{e.column}: expected {e.expected}, found {e.found}")
            raise MessageError(f"{self.kind} message: field {where!r} is not a canonical "
                               f"{'formula' if formula else 'term'}: {why}") from e
        if formula and type(term) is not Compound:
            raise MessageError(f"{self.kind} message: field {where!r} must be a predicate such as "
                               f"holding(?a,?o), found {text!r}")
        return term


def error_message(exc: BaseException, id: str = "", sender: str = "") -> Message:
    """An error message for ``exc``: ``{"error": class name, "message": str(exc)}`` (the text cut to
    :data:`MAX_ERROR_TEXT` characters, so that an error reply always fits in a message)."""
    text = str(exc)
    if len(text) > MAX_ERROR_TEXT:
        text = text[: MAX_ERROR_TEXT - 15] + "... (truncated)"
    return Message(ERROR, {"error": type(exc).__name__, "message": text}, id, sender)


# --- wire form --------------------------------------------------------------------------------------

def encode(msg: Message) -> bytes:
    """The wire form of ``msg``; terms (and tuples/sets of them) become canonical text."""
    if not isinstance(msg, Message):
        raise MessageError(f"can only encode a Message, not {type(msg).__name__}")
    body = msg.__dict__.get("_raw", msg.body)
    envelope = {"v": VERSION, "kind": msg.kind, "id": msg.id, "sender": msg.sender, "body": body}
    try:
        data = json.dumps(envelope, default=_to_json, separators=(",", ":"), ensure_ascii=False,
                          allow_nan=False).encode("utf-8")
    except (TypeError, ValueError) as e:
        raise MessageError(f"{msg.kind} message: body is not JSON-serialisable: {e}") from None
    if len(data) > MAX_MESSAGE_BYTES:
        raise MessageError(f"{msg.kind} message: {len(data)} bytes exceeds the limit of "
                           f"{MAX_MESSAGE_BYTES} bytes")
    return data


def decode(data: bytes | bytearray | memoryview) -> Message:
    """Parse and check the wire form; :class:`MessageError` says what is wrong."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise MessageError(f"a message must be bytes, found {type(data).__name__}")
    if len(data) > MAX_MESSAGE_BYTES:
        raise MessageError(f"message of {len(data)} bytes exceeds the limit of {MAX_MESSAGE_BYTES} bytes")
    if len(data) == 0:
        raise MessageError("empty message: expected a JSON object")
    try:
        text = bytes(data).decode("utf-8")
    except UnicodeDecodeError as e:
        raise MessageError(f"message is not UTF-8 text: {e}") from None
    try:
        obj = json.loads(text, parse_constant=_no_constant)
    except json.JSONDecodeError as e:
        raise MessageError(f"message is not JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    if not isinstance(obj, dict):
        raise MessageError(f"message must be a JSON object, found {_json_type(obj)}")
    if "v" not in obj:
        raise MessageError(f"message has no version field 'v' (expected {VERSION})")
    v = obj["v"]
    if type(v) is not int or v != VERSION:
        raise MessageError(f"unsupported message version {v!r}: expected {VERSION}")
    for name, typ in (("kind", str), ("id", str), ("sender", str), ("body", dict)):
        if name not in obj:
            raise MessageError(f"message has no field {name!r}")
        if not isinstance(obj[name], typ):
            raise MessageError(f"message field {name!r} must be {_type_words(typ)}, "
                               f"found {_json_type(obj[name])} {_short(obj[name])}")
    return Message._decoded(obj["kind"], obj["body"], obj["id"], obj["sender"])


def _no_constant(name: str):
    """NaN, Infinity and -Infinity are not JSON (RFC 8259), though Python's reader takes them; a handler
    given one would compute with it (a NaN pace, an infinite timeout), so the message is refused."""
    raise MessageError(f"message is not JSON: {name} is not a JSON number")


def _to_json(value):
    if is_term(value):
        return str(value)
    if isinstance(value, (set, frozenset)):
        return sorted(_to_json(v) if not isinstance(v, (str, int, float)) else v for v in value)
    if isinstance(value, MappingProxyType):
        return dict(value)
    raise TypeError(f"{type(value).__name__} {value!r} is not JSON-serialisable")


# --- wording ----------------------------------------------------------------------------------------

_JSON_NAMES = {str: "a string", int: "an integer", float: "a number", bool: "a boolean",
               list: "a list", dict: "an object", type(None): "null"}


def _as_tuple(types) -> tuple:
    return types if isinstance(types, tuple) else (types,)


def _type_words(types) -> str:
    return " or ".join(_JSON_NAMES.get(t, t.__name__) for t in _as_tuple(types))


def _json_type(value) -> str:
    for t in (bool, str, int, float, list, dict, type(None)):
        if isinstance(value, t):
            return _JSON_NAMES[t]
    return type(value).__name__


def _short(value, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
