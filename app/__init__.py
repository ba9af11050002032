"""The assembly, the top floor: the robot launcher, dialogue, the command line, the REPL, transcripts and
their player, the team, the web console. Everything here may import anything; nothing in the kernel
(``minidiarc.agent``), a component or the simulator imports it.

The names a Python program needs (README, "Use it from Python"): start a robot and talk to it
(:class:`Dialogue`, :class:`TeamDialogue`, :class:`Reply`; :class:`Robot` is the bare handle), read and
change scripts without one (:func:`load_script`, :class:`ScriptStore`, :func:`parse_modification`,
:func:`apply_modification`), and the kernel's values they take and give (:func:`parse_term`,
:class:`ActionScript`).
"""

from minidiarc.agent.codec import load as load_script
from minidiarc.agent.modification import Modification, parse_modification
from minidiarc.agent.operators import ModResult, apply_modification
from minidiarc.agent.script import ActionScript
from minidiarc.agent.store import ScriptStore, copy_store, shipped_db_path
from minidiarc.agent.terms import parse_term
from minidiarc.app.dialogue import Dialogue
from minidiarc.app.launcher import Robot
from minidiarc.app.reply import Reply
from minidiarc.app.team import TeamConfig, load_team
from minidiarc.app.team_dialogue import TeamDialogue

__all__ = ["ActionScript", "Dialogue", "ModResult", "Modification", "Reply", "Robot", "ScriptStore", "TeamConfig",
           "TeamDialogue", "apply_modification", "copy_store", "load_script", "load_team", "parse_modification",
           "parse_term", "shipped_db_path"]
