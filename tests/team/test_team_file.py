"""Team files and the transcript's robots: key: checked, with errors that say what and where."""

import pytest

from minidiarc.app.team import as_robot, load_team, names_in, team_config
from minidiarc.app.transcript import load_transcript
from minidiarc.agent.errors import ScriptFileError
from minidiarc.agent.terms import parse_term


def test_a_team_file(tmp_path):
    p = tmp_path / "team.yaml"
    p.write_text("robots:\n  dempster: nao\n  arm: {kind: pr2, place: [-0.65, 0.4, 0.0]}\nskills: own\n")
    t = load_team(p)
    assert dict(t.robots) == {"dempster": "nao", "arm": "pr2"} and t.skills == "own"
    assert t.places == {"arm": (-0.65, 0.4, 0.0)}


def test_a_team_file_is_read_as_every_file_is(tmp_path):
    """The kernel's one YAML reader: ``on`` and ``no`` stay names (YAML 1.2), a broken file names its line."""
    p = tmp_path / "team.yaml"
    p.write_text("robots:\n  on: nao\n  no: nao\n")
    assert dict(load_team(p).robots) == {"on": "nao", "no": "nao"}
    p.write_text("robots:\n  dempster: nao\n  shafer: [nao\n")
    with pytest.raises(ScriptFileError, match=r"team.yaml:\d+: not valid YAML"):
        load_team(p)
    with pytest.raises(ScriptFileError, match="cannot read"):
        load_team(tmp_path / "missing.yaml")


@pytest.mark.parametrize("data, words", [
    ({"robots": {}}, "robots: expected a mapping"),
    ({"robots": {"shafer": "r2d2"}}, "unknown kind 'r2d2'"),
    ({"robots": {"body": "nao"}}, "cannot name a robot"),
    ({"robots": {"shafer": {"kind": "nao", "place": [1, 2]}}}, "place must be [x, y, yaw]"),
    ({"robots": {"shafer": "nao"}, "skills": "mine"}, "skills: expected shared or own"),
    ({"robots": {"shafer": "nao"}, "robot": "nao"}, "unknown key 'robot'"),
])
def test_bad_teams_say_what_is_wrong(data, words):
    with pytest.raises(ScriptFileError) as e:
        team_config(data, "team.yaml")
    assert words in str(e.value) and str(e.value).startswith("team.yaml")


def test_a_transcript_names_its_team(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("robots: {dempster: nao, shafer: nao}\nskills: own\nturns:\n  - say: hello\n")
    t = load_transcript(p)
    assert dict(t.team.robots) == {"dempster": "nao", "shafer": "nao"} and t.team.skills == "own"


def test_formulas_naming_a_robot_are_put_to_it_as_self():
    f = parse_term("holding(shafer,ball)")
    assert str(as_robot(f, "shafer")) == "holding(self,ball)"
    assert str(as_robot(parse_term("see(dempster,shafer)"), "shafer")) == "see(dempster,self)"
    assert names_in(parse_term("see(dempster,shafer)"), ["shafer", "dempster"]) == ["dempster", "shafer"]
