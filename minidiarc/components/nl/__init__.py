"""The language component's library: understanding utterances into goal predicates and generating English.

No bus code here: :class:`Understander` and :class:`DialogueContext` (understanding), the functions of
:mod:`.generation`, and :func:`parse_lines` for ``minidiarc parse``.
"""
