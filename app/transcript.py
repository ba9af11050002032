"""Transcripts: scripted dialogues with the robot and what must hold after each turn (docs/scripts.md "Transcripts").

A transcript is read once, checked completely (keys, types, regular expressions, formulas, script
excerpts), and turned into immutable :class:`Transcript` / :class:`Turn` values; every error names the
file and the line. Running them is :mod:`minidiarc.app.player`'s job.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from minidiarc.agent import codec
from minidiarc.agent.errors import FormulaSyntaxError, ScriptFileError
from minidiarc.agent.script import ActionScript
from minidiarc.agent.terms import Compound, parse_formula, parse_term

if TYPE_CHECKING:
    from minidiarc.app.team import TeamConfig

TOP_KEYS = ("robot", "robots", "skills", "speaker", "scene", "scripts", "facts", "roles", "turns")
TURN_KEYS = ("say", "speaker", "goal", "reply", "script", "world", "belief", "reset")
SCRIPT_EXCERPT_KEYS = ("name", "params", "steps", "pre", "operating", "post", "failure")


@dataclass(frozen=True)
class Turn:
    line: int
    say: str
    speaker: str | None = None
    goal: Compound | None = None
    reply: re.Pattern | None = None
    script: dict | None = None            # expected parts of a stored current version, in file-format form
    world: tuple[Compound, ...] = ()
    belief: tuple[Compound, ...] = ()
    reset: bool = False                   # the scene is set up again, as at the start, before this turn


@dataclass(frozen=True)
class Transcript:
    path: str
    robot: str
    speaker: str
    turns: tuple[Turn, ...]
    scene: dict = field(default_factory=dict)
    scripts: tuple[ActionScript, ...] = ()
    facts: tuple[Compound, ...] = ()
    roles: dict = field(default_factory=dict)
    team: "TeamConfig | None" = None       # ``robots:`` (and ``skills:``) in place of ``robot:``

    @property
    def name(self) -> str:
        return Path(self.path).stem


def _line(node) -> int:
    return node.start_mark.line + 1


def _mapping(node, path, what) -> dict:
    if not isinstance(node, yaml.MappingNode):
        raise ScriptFileError(path, _line(node), f"{what}: expected a mapping")
    out = {}
    for k, v in node.value:
        if not isinstance(k, yaml.ScalarNode):
            raise ScriptFileError(path, _line(k), f"{what}: keys must be names")
        if k.value in out:
            raise ScriptFileError(path, _line(k), f"{what}: key {k.value!r} appears twice")
        out[k.value] = (k, v)
    return out


def _check_keys(entries: dict, allowed, path, what) -> None:
    for key, (knode, _) in entries.items():
        if key not in allowed:
            import difflib
            close = difflib.get_close_matches(key, allowed, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ScriptFileError(path, _line(knode), f"{what}: unknown key {key!r}{hint}; expected one of {', '.join(allowed)}")


def _text(node, path, what) -> str:
    if not isinstance(node, yaml.ScalarNode) or node.tag == "tag:yaml.org,2002:null":
        raise ScriptFileError(path, _line(node), f"{what}: expected text")
    return node.value


def _formulas(node, path, what) -> tuple[Compound, ...]:
    if not isinstance(node, yaml.SequenceNode):
        raise ScriptFileError(path, _line(node), f"{what}: expected a list of formulas")
    out = []
    for item in node.value:
        try:
            out.append(parse_formula(_text(item, path, what)))
        except FormulaSyntaxError as e:
            raise ScriptFileError(path, _line(item), f"{what}: {e}") from None
    return tuple(out)


def load_transcript(path: str | Path) -> Transcript:
    path = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise ScriptFileError(path, None, f"cannot read: {e.strerror}") from None
    root = codec.compose(text, path)
    if root is None:
        raise ScriptFileError(path, 1, "the transcript is empty; expected robot, speaker and turns")
    top = _mapping(root, path, "transcript")
    _check_keys(top, TOP_KEYS, path, "transcript")
    if "turns" not in top:
        raise ScriptFileError(path, _line(root), "transcript: missing key 'turns'")
    robot = _text(top["robot"][1], path, "robot") if "robot" in top else "pr2"
    team = _team(top, path)
    speaker = _text(top["speaker"][1], path, "speaker") if "speaker" in top else "brad"
    scene = codec.node_to_python(top["scene"][1]) if "scene" in top else {}
    if scene is None:
        scene = {}
    if not isinstance(scene, dict):
        raise ScriptFileError(path, _line(top["scene"][1]), "scene: expected a mapping")
    roles = codec.node_to_python(top["roles"][1]) if "roles" in top else {}
    if not isinstance(roles, dict):
        raise ScriptFileError(path, _line(top["roles"][1]), "roles: expected a mapping of speaker: role")
    scripts = []
    if "scripts" in top:
        node = top["scripts"][1]
        if not isinstance(node, yaml.SequenceNode):
            raise ScriptFileError(path, _line(node), "scripts: expected a list of scripts in the script file format")
        scripts = [codec.script_from_node(item, path)[0] for item in node.value]
    facts = _formulas(top["facts"][1], path, "facts") if "facts" in top else ()
    tnode = top["turns"][1]
    if not isinstance(tnode, yaml.SequenceNode) or not tnode.value:
        raise ScriptFileError(path, _line(tnode), "turns: expected a non-empty list of turns")
    turns = tuple(_turn(item, path) for item in tnode.value)
    return Transcript(path, robot, speaker, turns, scene, tuple(scripts), facts, roles, team)


def _team(top: dict, path: str):
    """``robots: {dempster: nao, shafer: nao}`` and ``skills: shared|own`` as a team, or None."""
    from minidiarc.app.team import team_config
    if "robots" not in top:
        if "skills" in top:
            raise ScriptFileError(path, _line(top["skills"][0]), "skills: only a team (robots:) has skills to share")
        return None
    knode, node = top["robots"]
    if "robot" in top:
        raise ScriptFileError(path, _line(knode), "robots: give either robot (one) or robots (a team), not both")
    data = {"robots": codec.node_to_python(node)}
    if "skills" in top:
        data["skills"] = codec.node_to_python(top["skills"][1])
    try:
        return team_config(data, path)
    except ScriptFileError as e:
        raise ScriptFileError(path, _line(node), e.problem) from None


def _turn(node, path) -> Turn:
    entries = _mapping(node, path, "turn")
    _check_keys(entries, TURN_KEYS, path, "turn")
    line = _line(node)
    if "say" not in entries:
        raise ScriptFileError(path, line, "turn: missing key 'say'")
    say = _text(entries["say"][1], path, "say")
    speaker = _text(entries["speaker"][1], path, "speaker") if "speaker" in entries else None
    goal = None
    if "goal" in entries:
        g = entries["goal"][1]
        try:
            goal = parse_term(_text(g, path, "goal"))
        except FormulaSyntaxError as e:
            raise ScriptFileError(path, _line(g), f"goal: {e}") from None
    reply = None
    if "reply" in entries:
        r = entries["reply"][1]
        try:
            reply = re.compile(_text(r, path, "reply"))
        except re.error as e:
            raise ScriptFileError(path, _line(r), f"reply: not a regular expression: {e}") from None
    script = None
    if "script" in entries:
        snode = entries["script"][1]
        sentries = _mapping(snode, path, "script")
        _check_keys(sentries, SCRIPT_EXCERPT_KEYS, path, "script")
        if "name" not in sentries:
            raise ScriptFileError(path, _line(snode), "script: missing key 'name'")
        script = codec.node_to_python(snode)
        for key in SCRIPT_EXCERPT_KEYS[2:]:
            if key in sentries:
                _formulas(sentries[key][1], path, f"script {key}")   # checked now, compared as text later
                script[key] = [str(parse_formula(t)) for t in script[key]]
    world = _formulas(entries["world"][1], path, "world") if "world" in entries else ()
    belief = _formulas(entries["belief"][1], path, "belief") if "belief" in entries else ()
    reset = False
    if "reset" in entries:
        reset = codec.node_to_python(entries["reset"][1])
        if not isinstance(reset, bool):
            raise ScriptFileError(path, _line(entries["reset"][1]), "reset: expected true or false")
    return Turn(line, say, speaker, goal, reply, script, world, belief, reset)


def transcript_paths(args) -> list[Path]:
    """Files named, and the ``*.yaml`` files of folders named, in order."""
    out = []
    for a in args:
        p = Path(a)
        if p.is_dir():
            out += sorted(p.glob("*.yaml"))
        elif p.exists():
            out.append(p)
        else:
            raise ScriptFileError(str(p), None, "no such transcript file or folder")
    return out
