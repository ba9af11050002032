"""Justifications from failures: what the goal manager answers when a goal cannot be achieved.

The predicates themselves are spelled in :mod:`minidiarc.agent.vocabulary`; this module maps the ways a
request to another component can fail onto them: a component that is gone is ``notResponding(NAME)``,
an unknown script is ``not(knowHow(self,NAME))``, any other refusal ``rejected(ErrorClass)``.
"""

from __future__ import annotations

from minidiarc.agent import vocabulary as V
from minidiarc.agent.errors import BusTimeoutError, MinidiarcError, RemoteError
from minidiarc.agent.terms import Compound

UNKNOWN_NAME_ERRORS = ("UnknownActionError", "NotFoundError")


def from_error(goal: Compound, error: MinidiarcError, component: str, name: str | None = None) -> Compound:
    """``cannot(GOAL,because(REASON))`` for a failed request to ``component``."""
    if isinstance(error, BusTimeoutError):
        return V.cannot(goal, V.not_responding(component))
    if isinstance(error, RemoteError):
        if error.kind in UNKNOWN_NAME_ERRORS and name:
            return V.cannot(goal, V.not_know_how(name))
        return V.cannot(goal, V.rejected(error.kind))
    return V.cannot(goal, V.rejected(type(error).__name__))


def error_reply(error: MinidiarcError) -> dict:
    """The reply payload of a refusal: the error's class and message."""
    if isinstance(error, RemoteError):
        return {"error": error.kind, "message": error.message}
    return {"error": type(error).__name__, "message": str(error)}
