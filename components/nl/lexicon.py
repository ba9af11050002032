"""The lexicon: the words of actions, constants and predicates, read once from ``grammars/lexicon.yaml``.

One lexicon serves understanding and generation. An action has parameters by *role* (the first, the
actor, is the clause's subject) and verb-phrase *frames* such as ``pass {recipient} {object}``; the first
frame is the one the robot says, all are understood, and a frame that fixes a role (``look up
{bodypart=head}``: raise with the head, said without it) is said for the steps it fits. A predicate says how a state is put in words after
its subject (``holding {1}`` after a form of "to be", ``see {1}`` as a verb). Verb forms are made by rule
with the lexicon's exceptions. The lexicon is immutable; phrases learned in a dialogue live in an
overlay (:class:`Learned`) kept by the dialogue context, never in this object.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Iterable

import yaml

from minidiarc.agent.terms import Compound, parse_term

from .wordforms import inflect

ROLE_TYPES_DEFAULT = {"actor": "agent"}
CATEGORY_OF_TYPE = {"agent": "AGENT", "object": "OBJ", "direction": "DIR", "bodypart": "BODY"}


@dataclass(frozen=True)
class Slot:
    """Where a frame says a role's noun phrase; a slot with a ``value`` fixes the role to that constant and
    is not said ("look up {bodypart=head}" is raising the head)."""
    role: str
    type: str
    value: str | None = None

    def __str__(self):
        return "{" + self.role + ("" if self.value is None else "=" + self.value) + "}"


@dataclass(frozen=True)
class Frame:
    """One way of saying an action: words and slots, the first word being the verb."""
    action: str
    items: tuple            # str (a literal word) or Slot; articles left out (they are not matched)
    index: int              # 0 = the frame the robot says
    spoken: tuple = ()      # the items with their articles, as said ("do a squat")

    @property
    def verb(self) -> str:
        return self.items[0]

    @property
    def literals(self) -> tuple[str, ...]:
        return tuple(i for i in self.items if isinstance(i, str))

    @property
    def said_items(self) -> tuple:
        """The items that are words or noun phrases: the frame without the roles it fixes."""
        return tuple(i for i in self.items if not isinstance(i, Slot) or i.value is None)

    @property
    def fixed(self) -> dict[str, str]:
        """role -> the constant this frame fixes it to."""
        return {i.role: i.value for i in self.items if isinstance(i, Slot) and i.value is not None}

    def text(self) -> str:
        return " ".join(str(i) for i in self.items)


@dataclass(frozen=True)
class Action:
    name: str
    roles: tuple[str, ...]          # parameter roles in order; roles[0] is the actor
    types: tuple[str, ...]
    frames: tuple[Frame, ...]
    bare: str                       # the action named without arguments

    @property
    def implied_actor(self) -> bool:
        return bool(self.roles) and self.roles[0] == "actor"


@dataclass(frozen=True)
class Template:
    """How a state is said after its subject: ``be`` forms follow a form of "to be", ``verb`` forms inflect."""
    predicate: str
    kind: str                       # "be" or "verb"
    items: tuple                    # words and int argument indices; for "verb", items[0] is the verb
    index: int


@dataclass(frozen=True)
class Predicate:
    name: str
    types: tuple[str, ...]
    templates: tuple[Template, ...]



class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """The safe loader (libyaml's, where PyYAML has it) without YAML 1.1's word booleans: ``on``, ``yes``
    and ``no`` stay words."""


_Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}


class Lexicon:
    """The lexicon's contents with the indexes understanding and generation need."""

    def __init__(self, data: dict):
        self.data = data
        roles = dict(ROLE_TYPES_DEFAULT)
        roles.update(data.get("roles") or {})
        self.role_types = roles
        self.verb_forms_extra = {k: dict(v) for k, v in (data.get("verbs") or {}).items()}

        self.constants: dict[str, tuple[str, tuple[str, ...]]] = {}     # name -> (type, word phrases)
        self.groups: dict[str, frozenset[str]] = {}                      # group -> the constants it names
        for name, spec in (data.get("constants") or {}).items():
            self.constants[name] = (spec["type"], tuple(spec.get("words") or (name,)))
            if spec.get("members"):
                self.groups[name] = frozenset(spec["members"])

        self.actions: dict[str, Action] = {}
        for name, spec in (data.get("actions") or {}).items():
            params = tuple(spec["params"])
            types = dict(zip(params, spec.get("types") or [roles[r] for r in params]))
            frames = []
            for i, text in enumerate(spec["frames"]):
                spoken = []
                for w in text.split():
                    m = re.fullmatch(r"\{(\w+)(?:=(\w+))?\}", w)
                    if m:
                        role, value = m.groups()
                        if role not in params:
                            raise ValueError(f"lexicon: frame {text!r} of {name} names role {role}, not a parameter")
                        if value is not None and self.type_of(value) != types[role]:
                            raise ValueError(f"lexicon: frame {text!r} of {name} fixes {role} to {value}, "
                                             f"which is not a known {types[role]}")
                        spoken.append(Slot(role, types[role], value))
                    else:
                        spoken.append(w)
                items = tuple(w for w in spoken if w not in ("a", "an", "the"))
                frames.append(Frame(name, items, i, tuple(spoken)))
            first = frames[0]
            bare = spec.get("bare") or " ".join(i for i in first.items if isinstance(i, str))
            self.actions[name] = Action(name, params, tuple(types[r] for r in params), tuple(frames), bare)

        self.functions = {name: tuple(spec.get("words") or (name,)) for name, spec in (data.get("functions") or {}).items()}

        self.predicates: dict[str, Predicate] = {}
        for name, spec in (data.get("predicates") or {}).items():
            templates = []
            for kind in ("be", "verb"):
                for text in spec.get(kind) or ():
                    items = []
                    for w in text.split():
                        m = re.fullmatch(r"\{(\d+)\}", w)
                        items.append(int(m.group(1)) if m else w)
                    templates.append(Template(name, kind, tuple(items), len(templates)))
            self.predicates[name] = Predicate(name, tuple(spec["args"]), tuple(templates))

        self.phrases: dict[str, Compound] = {}
        for text, canonical in (data.get("phrases") or {}).items():
            self.phrases[normalise_phrase(str(text))] = parse_term(str(canonical))

        # verb forms of action verbs: form -> (lemma, "base" | "s" | "ing")
        self.verbs: set[str] = {f.verb for a in self.actions.values() for f in a.frames}
        # verbs whose first noun phrase is always a body part ("lower it": it is the arm raised before)
        first_types: dict[str, set[str]] = {}
        for a in self.actions.values():
            for f in a.frames:
                if len(f.items) > 1 and isinstance(f.items[1], Slot) and f.items[1].value is None:
                    first_types.setdefault(f.verb, set()).add(f.items[1].type)
        self.part_verbs = frozenset(v for v, types in first_types.items() if types == {"bodypart"})
        self.verb_forms: dict[str, tuple[str, str]] = {}
        for v in sorted(self.verbs):
            for form, kind in ((v, "base"), (self.s_form(v), "s"), (self.ing_form(v), "ing")):
                self.verb_forms.setdefault(form, (v, kind))
        # every literal word of frames and templates (so it is known, not "new")
        words = set()
        for a in self.actions.values():
            for f in a.frames:
                words.update(f.literals)
        for p in self.predicates.values():
            for t in p.templates:
                for i in t.items:
                    if isinstance(i, str):
                        words.add(i)
                        if t.kind == "verb" and i == t.items[0]:
                            words.update((self.s_form(i), self.ing_form(i)))
        self.words = frozenset(words)
        # constant phrases (word tuples) -> constant
        self.constant_phrases: dict[tuple[str, ...], str] = {}
        for name, (_, phrases) in self.constants.items():
            for ph in phrases:
                self.constant_phrases[tuple(ph.split())] = name

    def extended(self, actions: dict[str, dict] | None = None, constants: dict[str, str] | None = None) -> "Lexicon":
        """A new lexicon that also knows ``actions`` (name -> an action entry, as in the file: ``params``,
        ``types``, ``frames``; each replaces the entry of that name) and ``constants`` (name -> type, said
        by its name: the people and robots of a configuration or scene)."""
        if not actions:
            return self.with_constants(constants or {})
        data = dict(self.data)
        data["actions"] = {**(self.data.get("actions") or {}), **(actions or {})}
        known = dict(self.data.get("constants") or {})
        for name, typ in (constants or {}).items():
            known.setdefault(name, {"type": typ, "words": [" ".join(name_words(name))]})
        data["constants"] = known
        return Lexicon(data)

    def with_constants(self, constants: dict[str, str]) -> "Lexicon":
        """:meth:`extended` with ``constants`` alone (each name not known yet), without reading the rest
        again: a new speaker is met at every first utterance, and nothing else a lexicon derives depends
        on its constants. The lexicon itself when every name is known."""
        new = {name: typ for name, typ in constants.items() if name not in self.constants}
        if not new:
            return self
        out = copy.copy(self)
        known = dict(self.data.get("constants") or {})
        out.constants, out.constant_phrases = dict(self.constants), dict(self.constant_phrases)
        for name, typ in new.items():
            words = " ".join(name_words(name))
            known[name] = {"type": typ, "words": [words]}
            out.constants[name] = (typ, (words,))
            out.constant_phrases[tuple(words.split())] = name
        out.data = {**self.data, "constants": known}
        return out

    # --- morphology ---------------------------------------------------------------------------------

    def s_form(self, verb: str) -> str:
        """"passes": the lexicon's own form where it gives one, else lemminflect's (:mod:`.wordforms`)."""
        extra = self.verb_forms_extra.get(verb, {})
        return extra["s"] if "s" in extra else inflect(verb, "s")

    def ing_form(self, verb: str) -> str:
        """"passing", "nodding": as :meth:`s_form`."""
        extra = self.verb_forms_extra.get(verb, {})
        return extra["ing"] if "ing" in extra else inflect(verb, "ing")

    # --- questions ----------------------------------------------------------------------------------

    def type_of(self, constant: str) -> str | None:
        hit = self.constants.get(constant)
        return hit[0] if hit else None

    def constant_words(self, constant: str) -> str:
        hit = self.constants.get(constant)
        return hit[1][0] if hit else constant.replace("_", " ")


def normalise_phrase(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9_]+", text.lower()))


@lru_cache(maxsize=1)
def shipped_lexicon() -> Lexicon:
    """The lexicon shipped in ``grammars/lexicon.yaml`` (read once)."""
    text = resources.files("minidiarc.grammars").joinpath("lexicon.yaml").read_text(encoding="utf-8")
    return Lexicon(yaml.load(text, Loader=_Loader))


_SOMEONE = {"agent": "someone", "object": "something"}


def bare_of(items) -> str:
    """An action named without its arguments, from a frame's items: its words, with "someone" or
    "something" for the noun phrases among them and the one its last word asks for, when that is not the
    verb ("dance with someone", "put something into something"; "serve" alone)."""
    last = max((k for k, i in enumerate(items) if isinstance(i, str)), default=0)
    return " ".join(i if isinstance(i, str) else _SOMEONE.get(i.type, "something")
                    for k, i in enumerate(items) if isinstance(i, str) or (last > 0 and 0 < k <= last + 1))


def phrasing_entry(name: str, params: list[tuple[str, str]], say) -> dict | None:
    """A script's ``say`` frames (``offer {act2} {obj}``, slots naming its parameters) as a lexicon entry: the
    first parameter is the implied actor when it is an agent no frame names. None without frames."""
    if not say:
        return None
    names = [p for p, _ in params]
    roles = list(names)
    frames = [str(f) for f in say]
    if params and params[0][1] == "agent" and not any("{" + names[0] + "}" in f.split() for f in frames):
        roles[0] = "actor"
    types = dict(params)
    items = [Slot(w[1:-1], types.get(w[1:-1], "thing")) if w.startswith("{") and w.endswith("}") else w
             for w in frames[0].split() if w not in ("a", "an", "the")]
    return {"params": roles, "types": [t for _, t in params], "frames": frames, "bare": bare_of(items)}


def action_entry(action: "Action") -> dict:
    """An :class:`Action` (one learned in a dialogue) as a lexicon entry."""
    return {"params": list(action.roles), "types": list(action.types),
            "frames": [" ".join(str(i) for i in (f.spoken or f.items)) for f in action.frames], "bare": action.bare}


# --- phrases learned in a dialogue ----------------------------------------------------------------

def name_words(name: str) -> list[str]:
    """``jumpingJack`` -> [jumping, jack]; ``action_0`` -> [action, 0]: how an unknown name is said."""
    out = []
    for part in name.split("_"):
        out.extend(w.lower() for w in re.findall(r"[A-Z]?[a-z]+|[A-Z]+(?![a-z])|\d+", part) or [part])
    return [w for w in out if w]


def words_name(words: Iterable[str]) -> str:
    """The inverse of :func:`name_words`: [jumping, jack] -> jumpingJack, [action, 0] -> action_0."""
    out = ""
    for w in words:
        if not out:
            out = w
        elif w.isdigit():
            out += "_" + w
        else:
            out += w[:1].upper() + w[1:]
    return out


@dataclass
class Learned:
    """Frames learned in a dialogue ("to do a jumping jack, ..."): an overlay on the lexicon."""
    actions: dict[str, Action] = field(default_factory=dict)

    def add(self, action: Action) -> None:
        self.actions[action.name] = action

    def copy(self) -> "Learned":
        return Learned(dict(self.actions))

    def verbs(self) -> set[str]:
        return {f.verb for a in self.actions.values() for f in a.frames}

    def words(self) -> set[str]:
        return {w for a in self.actions.values() for f in a.frames for w in f.literals}
