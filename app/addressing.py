"""Who an utterance to a team is for: a robot's name at its start or end, a greeting, or nobody.

Pure text work, no bus: :func:`address` splits an utterance into the robot it names (if any), the rest
to be understood, and whether it was a greeting. A name at the end may instead be an argument ("dance
with shafer"); the caller decides that with its language component (:attr:`Addressed.trailing`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable

GREETINGS = ("hello", "hi", "hey", "good morning", "good afternoon", "good evening")
EVERYONE = ("you", "everyone", "everybody", "all", "robot", "robots", "team", "there")
"""Words after a greeting that name no one in particular: the greeting goes to the robot spoken to."""

_WORD = r"[A-Za-z][A-Za-z0-9_]*"
_LEAD = re.compile(rf"\s*(?P<name>{_WORD})\s*(?P<comma>[,:])?\s*(?P<rest>.*?)\s*\Z", re.S)
_TAIL = re.compile(rf"\s*(?P<rest>.*?)\s*(?P<comma>,)?\s*(?P<name>{_WORD})\s*(?P<end>[.!?]*)\s*\Z", re.S)
_GREETING = "|".join(g.replace(" ", r"\s+") for g in GREETINGS)
_GREET = re.compile(rf"\s*(?P<greet>{_GREETING})\b[\s,!.]*"
                    rf"(?:there\b[\s,!.]*)?(?P<name>{_WORD})?[\s,!.]*\Z", re.I | re.S)


@dataclass(frozen=True)
class Addressed:
    robot: str | None          # the robot named (lower case), or None
    text: str                  # what is left to understand ("" for a greeting alone)
    greeting: bool = False
    unknown: str | None = None  # a name said as an address that is no robot of the team
    trailing: bool = False     # the name came last without a comma: it may be an argument instead
    whole: str = ""            # the utterance as said


def address(text: str, robots: Iterable[str]) -> Addressed:
    """Split ``text``: "shafer, do a squat", "do a squat shafer", "hello shafer", "do a squat"."""
    names = {r.lower() for r in robots}
    g = _GREET.match(text)
    if g:
        name = (g.group("name") or "").lower() or None
        if name in EVERYONE:
            name = None
        if name is None or name in names:
            return Addressed(name, "", greeting=True, whole=text)
        return Addressed(None, "", greeting=True, unknown=name, whole=text)
    m = _LEAD.match(text)
    if m and m.group("name").lower() in names and m.group("rest"):
        return Addressed(m.group("name").lower(), m.group("rest"), whole=text)
    t = _TAIL.match(text)
    if t and t.group("name").lower() in names and t.group("rest"):
        rest = t.group("rest") + t.group("end")
        return Addressed(t.group("name").lower(), rest, trailing=not t.group("comma"), whole=text)
    if m and m.group("comma") and m.group("rest"):   # "kasper, do a squat": a name, but of no robot here
        return Addressed(None, m.group("rest"), unknown=m.group("name").lower(), whole=text)
    if t and t.group("comma") and t.group("rest"):   # "do a squat, kasper"
        return Addressed(None, t.group("rest") + t.group("end"), unknown=t.group("name").lower(), whole=text)
    return Addressed(None, text, whole=text)


def proper(name: str) -> str:
    """A robot's or person's name as a sentence says it."""
    return name[:1].upper() + name[1:]
