"""Retain or overwrite: what happens to the original when a modified script is stored.

The paper's rule: when the new signature, pre-conditions or effects (success and failure
post-conditions) differ from the original's, the original is *retained* beside the new version, so
scripts written against it keep their meaning; otherwise the new version *overwrites* it. A pure
function, so the modifier, the consistency check and the tests all ask the same question.
"""

from __future__ import annotations

from enum import Enum

from .script import ActionScript, same_interface


class Decision(Enum):
    CREATE = "create"
    """No script of that name existed: the new one is added."""
    RETAIN = "retain"
    """Signature, pre-conditions or effects changed: the original stays, the new version becomes current."""
    OVERWRITE = "overwrite"
    """Only steps or operating conditions changed: the new version replaces the original."""
    UNCHANGED = "unchanged"
    """The modification changed nothing (for example, the condition was already there)."""


def decide(original: ActionScript | None, new: ActionScript) -> Decision:
    if original is None:
        return Decision.CREATE
    if new == original:
        return Decision.UNCHANGED
    return Decision.OVERWRITE if same_interface(original, new) else Decision.RETAIN
