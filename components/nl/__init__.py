"""The language component's library: understanding utterances into goal predicates and generating English.

No bus code here. Understanding: :class:`Understander` (``understand(text, speaker, context)``),
:class:`DialogueContext`, :func:`parse_lines` (for ``minidiarc parse``). Generation (robot's voice):
:func:`describe`, :func:`explain`, :func:`confirm`, :func:`changed`, :func:`acknowledge`,
:func:`list_actions`, :func:`answer_query`; (person's voice) :func:`say_modification`.
"""

from .generation import (acknowledge, answer_query, changed, confirm, describe, doing, explain, list_actions,
                         say_modification)
from .understanding import DialogueContext, Understander, default_understander, parse_lines
from .pipeline import Pipeline, Reading, default_pipeline, parse_dialogue

__all__ = ["Pipeline", "Reading", "default_pipeline", "parse_dialogue", "Understander", "DialogueContext", "default_understander", "parse_lines", "describe", "explain",
           "confirm", "changed", "acknowledge", "list_actions", "answer_query", "say_modification", "doing"]
