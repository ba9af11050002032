"""Who may change the robot's skills: speakers' roles.

DIARC treats a modification as an *admin* goal: only a speaker with the ``supervisor`` role may modify
or teach a script, undo a change or go back to an old version; anyone else is refused politely and
nothing changes. Roles come from the robot configuration (``roles: {brad: supervisor}`` and
``default_role``), overridable per transcript or per agent. :meth:`Roles.open` — every speaker a
supervisor — is what a goal manager built without a configuration uses (component tests, scratch
agents). Values are immutable; speaker names compare case-insensitively, as the language component
lowercases them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

from minidiarc.agent.errors import MessageError
from minidiarc.agent.terms import NAME_RE

SUPERVISOR = "supervisor"
"""The role that may change skills."""

USER = "user"
"""The default role of a speaker the configuration does not name: may ask, not change."""


@dataclass(frozen=True)
class Roles:
    assigned: Mapping[str, str] = field(default_factory=dict)
    default: str = USER

    def __post_init__(self):
        clean = {}
        for speaker, role in dict(self.assigned).items():
            if not isinstance(speaker, str) or not isinstance(role, str) or not NAME_RE.match(role):
                raise MessageError(f"roles: expected speaker: role names, found {speaker!r}: {role!r}")
            clean[speaker.lower()] = role
        if not isinstance(self.default, str) or not NAME_RE.match(self.default):
            raise MessageError(f"default_role: expected a role name, found {self.default!r}")
        object.__setattr__(self, "assigned", MappingProxyType(clean))

    @classmethod
    def open(cls) -> "Roles":
        """No access control: every speaker is a supervisor."""
        return cls({}, SUPERVISOR)

    @classmethod
    def from_config(cls, data: Mapping[str, Any] | None) -> "Roles":
        """From ``{"assigned": {speaker: role}, "default": role}`` (the launcher's JSON form); None: open."""
        if data is None:
            return cls.open()
        if not isinstance(data, Mapping):
            raise MessageError(f"roles: expected a mapping, found {data!r}")
        return cls(dict(data.get("assigned") or {}), data.get("default") or USER)

    def to_config(self) -> dict:
        return {"assigned": dict(self.assigned), "default": self.default}

    def with_overrides(self, overrides: Mapping[str, str] | None) -> "Roles":
        return Roles({**self.assigned, **dict(overrides or {})}, self.default)

    def role(self, speaker: str) -> str:
        return self.assigned.get((speaker or "").lower(), self.default)

    def supervisors(self) -> list[str]:
        """The speakers named as supervisors, sorted."""
        return sorted(s for s, role in self.assigned.items() if role == SUPERVISOR)

    def may_change(self, speaker: str) -> bool:
        """Whether ``speaker`` may modify, teach, undo or use an old version."""
        return self.role(speaker) == SUPERVISOR
