import pytest

from minidiarc.agent.errors import ScriptFileError
from minidiarc.app.transcript import load_transcript, transcript_paths


def test_the_four_cases_load():
    ts = [load_transcript(p) for p in transcript_paths(["transcripts"])]
    names = [t.name for t in ts]
    assert names[:4] == ["01-pass-the-knife", "02-squat", "03-show", "04-pickup-handover"]
    assert {t.robot for t in ts[:4]} == {"pr2", "nao"}
    assert str(ts[0].turns[1].goal) == ("modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),"
                                        "moveObj(self,knife,forward)),step())")
    assert ts[2].scene == {"undetectable": ["knife"]} and ts[2].scripts[0].name == "pass"


@pytest.mark.parametrize("text, line, message", [
    ("turns:\n  - say: hi\n    replly: ok\n", 3, "unknown key 'replly' (did you mean 'reply'?)"),
    ("turns:\n  - say: hi\n    goal: pass(self,\n", 3, "goal: cannot parse"),
    ("turns:\n  - say: hi\n    reply: '(unclosed'\n", 3, "not a regular expression"),
    ("turns:\n  - say: hi\n    world: [holding(self]\n", 3, ""),
    ("turns:\n  - speaker: brad\n", 2, "missing key 'say'"),
    ("robot: pr2\n", 1, "missing key 'turns'"),
    ("turns: []\n", 1, "non-empty list"),
    ("turns:\n  - say: hi\n    script: {steps: []}\n", 3, "script: missing key 'name'"),
    ("scripts:\n  - name: x\n    stepz: []\nturns:\n  - say: hi\n", 3, "unknown key 'stepz'"),
    ("robot: nao\nrobots: {a: nao}\nturns:\n  - say: hi\n", 2, "either robot (one) or robots"),
    ("robots: {a: dalek}\nturns:\n  - say: hi\n", 1, "unknown kind 'dalek'"),
    ("robot: nao\nskills: own\nturns:\n  - say: hi\n", 2, "only a team"),
])
def test_bad_transcripts_name_file_and_line(tmp_path, text, line, message):
    p = tmp_path / "t.yaml"
    p.write_text(text)
    with pytest.raises(ScriptFileError) as e:
        load_transcript(p)
    assert e.value.path == str(p) and e.value.line == line, str(e.value)
    assert message in str(e.value)


def test_missing_path_is_an_error():
    with pytest.raises(ScriptFileError, match="no such transcript"):
        transcript_paths(["transcripts/nope.yaml"])
