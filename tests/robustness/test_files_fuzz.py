"""Files: script and transcript files are read safely, and a bad one says its name, line and problem.

Beyond tests/kernel/test_codec.py and tests/assembly/test_transcript_format.py: every YAML tag that
constructs an object, anywhere in a script or transcript (value, key, nested step, scene), is refused
naming the line and nothing runs; so is an alias bomb ("billion laughs": once exponential time); and
hypothesis-mutated copies of every shipped script and transcript either load or raise ScriptFileError
with the file and a line inside it -- never any other exception.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from minidiarc.agent import codec
from minidiarc.agent.errors import ScriptFileError
from minidiarc.agent.store import shipped_db_path
from minidiarc.app.transcript import load_transcript

from language_cases import examples

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = sorted(p for p in shipped_db_path().glob("*.yaml") if p.name != "types.yaml")
TRANSCRIPTS = sorted((ROOT / "transcripts").glob("*.yaml"))
FUZZ = dict(deadline=None, database=None,
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


# --- tags that construct objects ---------------------------------------------------------------------

def dangerous_tags(marker: Path) -> list[str]:
    return [f"!!python/object/apply:os.system ['touch {marker}']",
            f"!!python/object/apply:subprocess.check_call [['touch', '{marker}']]",
            "!!python/object:os.system {}", "!!python/name:os.system", "!!python/module:os",
            "!!python/object/new:os.system ['true']", "!!python/tuple [a, b]", "!!binary aGVsbG8=",
            "!!set {a, b}", "!!omap [{a: 1}]", "!custom thing", "!<tag:example.com,2000:x> y"]


SCRIPT_PLACES = [  # (script text with {TAG}, the line of the tag)
    ("name: {TAG}\n", 1),
    ("name: pass\ndescription: {TAG}\n", 2),
    ("name: pass\nparams:\n  - act1: {TAG}\n", 3),
    ("name: pass\nparams:\n  - {TAG}: agent\n", 3),
    ("name: pass\nsteps:\n  - findObj(?a,?o)\n  - {TAG}\n", 4),
    ("name: pass\npre: {TAG}\n", 2),
    ("{TAG}: pass\n", 1),
]

TRANSCRIPT_PLACES = [
    ("robot: {TAG}\nturns:\n  - say: hi\n", 1),
    ("scene:\n  undetectable: {TAG}\nturns:\n  - say: hi\n", 2),
    ("turns:\n  - say: hi\n    reply: {TAG}\n", 3),
    ("turns:\n  - say: hi\n    world:\n      - {TAG}\n", 4),
    ("scripts:\n  - name: x\n    steps:\n      - {TAG}\nturns:\n  - say: hi\n", 4),
    ("roles: {TAG}\nturns:\n  - say: hi\n", 1),
]


PLACES = ([("pass.yaml", codec.load, template, line) for template, line in SCRIPT_PLACES]
          + [("t.yaml", load_transcript, template, line) for template, line in TRANSCRIPT_PLACES])


@pytest.mark.parametrize("name,load,template,line", PLACES)
def test_a_tag_that_constructs_an_object_is_refused_anywhere_in_a_script_or_transcript(tmp_path, name, load,
                                                                                       template, line):
    marker = tmp_path / "pwned"
    for tag in dangerous_tags(marker):
        path = tmp_path / name
        path.write_text(template.replace("{TAG}", tag))
        with pytest.raises(ScriptFileError) as e:
            load(path)
        assert e.value.path == str(path) and e.value.line == line, (tag, str(e.value))
        assert "tag" in e.value.problem and str(e.value).startswith(f"{path}:{line}: "), str(e.value)
        assert not marker.exists(), f"{tag} ran"


def laughs(levels: int, indent: str = "") -> str:
    lines = [f"{indent}a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"{indent}a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


def test_an_alias_bomb_is_refused_at_once(tmp_path):
    """Ten levels of aliases stand for 10^10 values: checking the tags walked every one of them (eight
    levels took 13 s, each level ten times more). Aliases are refused, naming the first."""
    script, transcript = tmp_path / "pass.yaml", tmp_path / "t.yaml"
    script.write_text("name: pass\ndescription: x\n" + laughs(10))
    transcript.write_text("scene:\n" + laughs(10, "  ") + "turns:\n  - say: hi\n")
    for path, load, line in ((script, codec.load, 4), (transcript, load_transcript, 3)):
        with pytest.raises(ScriptFileError) as e:     # walking the aliases would take hours: refused first
            load(path)
        assert e.value.line == line and "alias *a0" in e.value.problem, str(e.value)


def test_a_single_alias_is_refused_too(tmp_path):
    path = tmp_path / "pass.yaml"
    path.write_text("name: pass\npre: &p\n  - holding(?a,?o)\npost: *p\n")
    with pytest.raises(ScriptFileError, match=r"pass\.yaml:4: YAML alias \*p is not allowed"):
        codec.load(path)


# --- hypothesis-mutated copies of the shipped files -----------------------------------------------------

PIECES = [":", ": ", "-", "- ", "[", "]", "{", "}", "&x", "*x", "!", "!!str", "|", ">", "%", "@", "`", "#",
          "\t", "  ", "\n", "'", '"', "?", ",", "(", ")", "?x", "null", "~", "true", "1e3", "---", "...",
          "ü", "\u202e", "\x00", "\ufeff", "\x85", "\u2028", "name:", "steps:", "pre:", "primitive: true"]


@st.composite
def mutated_yaml(draw, texts):
    text = draw(st.sampled_from(texts))
    for op in draw(st.lists(st.integers(0, 6), min_size=1, max_size=4)):
        lines = text.split("\n")
        i = draw(st.integers(0, max(len(lines) - 1, 0)))
        if op == 0:
            del lines[i]
        elif op == 1:
            lines.insert(i, lines[i])
        elif op == 2:
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == 3:
            lines[i] = draw(st.sampled_from(["", " ", "  ", "    ", "\t"])) + lines[i].lstrip()
        elif op == 4:
            k = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:k] + draw(st.one_of(st.sampled_from(PIECES), st.text(max_size=3))) + lines[i][k:]
        elif op == 5:
            k = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:k]
        else:
            text = text[:draw(st.integers(0, len(text)))]
            continue
        text = "\n".join(lines)
    return text


SCRIPT_TEXTS = [p.read_text() for p in SCRIPTS]
TRANSCRIPT_TEXTS = [p.read_text() for p in TRANSCRIPTS]


def check_file_error(e: ScriptFileError, path: Path, text: str) -> None:
    assert e.path == str(path), str(e)
    assert e.line is not None, f"no line: {e}"
    assert 1 <= e.line <= text.count("\n") + 2, (e.line, str(e))
    assert str(e).startswith(f"{path}:{e.line}: ") and e.problem, str(e)


@settings(max_examples=examples(600), **FUZZ)
@given(mutated_yaml(SCRIPT_TEXTS))
def test_a_mutated_script_file_loads_or_names_its_line(tmp_path, text):
    path = tmp_path / "f.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        script = codec.load(path)
    except ScriptFileError as e:
        if "must be named" in e.problem:           # a whole script, but not f: load it under its own name
            named = tmp_path / f"{e.problem.split()[-1]}"
            named.write_text(text, encoding="utf-8", errors="surrogatepass")
            try:
                script = codec.load(named)
            except ScriptFileError as e2:
                check_file_error(e2, named, text)
                return
        else:
            check_file_error(e, path, text)
            return
    assert codec.loads(codec.dumps(script)) == script


@settings(max_examples=examples(300), **FUZZ)
@given(mutated_yaml(TRANSCRIPT_TEXTS))
def test_a_mutated_transcript_loads_or_names_its_line(tmp_path, text):
    path = tmp_path / "t.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        t = load_transcript(path)
    except ScriptFileError as e:
        check_file_error(e, path, text)
        return
    assert t.turns and all(turn.say is not None for turn in t.turns)


def test_a_file_that_is_not_utf8_names_the_file(tmp_path):
    path = tmp_path / "pass.yaml"
    path.write_bytes(b"name: pass\nsteps:\n  - \xff\xfe\n")
    with pytest.raises(ScriptFileError, match="not UTF-8") as e:
        codec.load(path)
    assert e.value.path == str(path)
