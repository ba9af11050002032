"""The goal manager: goals, their statuses, the belief state and justifications (see :mod:`.manager`)."""

from .beliefs import Beliefs
from .manager import GoalManager

__all__ = ["Beliefs", "GoalManager"]
