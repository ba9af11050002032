"""The robot's answer to one utterance, as the person's side of a dialogue sees it.

One class for one robot's :class:`~minidiarc.app.dialogue.Dialogue`, a team's and the transcript player;
it lives apart from them so the player can name it without importing the launcher.
"""

from __future__ import annotations

from dataclasses import dataclass

from minidiarc.agent.terms import Compound


@dataclass(frozen=True)
class Reply:
    """``text``: what the robot said; ``goal``: the goal predicate the utterance was read as (None when it
    was not understood); ``ok`` and ``status``: how the goal ended (``succeeded``, ``failed``, ...);
    ``justification``: why, when it failed."""
    text: str
    goal: Compound | None
    ok: bool
    status: str
    justification: Compound | None = None
    robot: str | None = None          # in a team: the robot that answered
    session: dict | None = None       # what is open for the speaker after this turn (a lesson: "learning")
