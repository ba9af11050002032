"""The outcome of performing a primitive.

A primitive that cannot be done is not an exception: it is an :class:`Outcome` with ``ok=False`` and a
*reason*, a ground formula (``not(see(self,knife))``) the goal manager can turn into a justification
(``cannot(findObj(self,knife),because(not(see(self,knife))))``) and the generator into English.
"""

from __future__ import annotations

from dataclasses import dataclass

from minidiarc.agent.terms import Compound, is_ground


@dataclass(frozen=True)
class Outcome:
    """What happened when a body performed one step: success, or failure with the formula that explains it."""

    ok: bool
    reason: Compound | None = None
    message: str = ""

    def __post_init__(self):
        if self.ok and self.reason is not None:
            raise ValueError(f"a successful outcome has no failure reason, got {self.reason}")
        if not self.ok:
            if type(self.reason) is not Compound or not is_ground(self.reason):
                raise ValueError(f"a failed outcome needs a ground formula as reason, got {self.reason!r}")

    @classmethod
    def success(cls, message: str = "") -> "Outcome":
        return cls(True, None, message)

    @classmethod
    def failure(cls, reason: Compound, message: str) -> "Outcome":
        return cls(False, reason, message)

    def __str__(self) -> str:
        return f"ok: {self.message}" if self.ok else f"failed because {self.reason}: {self.message}"
