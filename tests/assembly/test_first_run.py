"""A new user's first run: ``minidiarc repl --db DIR`` with a missing or empty directory creates and seeds
it, saying so once; pybullet's banner never shows."""

import os
import sys

import pytest

from test_repl import Terminal


@pytest.mark.parametrize("make", ["missing", "empty"])
def test_a_missing_or_empty_store_is_seeded_once_with_the_shipped_scripts(tmp_path, make):
    db = tmp_path / "fresh" / "db"
    if make == "empty":
        db.mkdir(parents=True)
    env = dict(os.environ, XDG_STATE_HOME=str(tmp_path / "state"), COLUMNS="200", TERM="dumb")
    for run in (1, 2):
        t = Terminal([sys.executable, "-m", "minidiarc.app.cli", "repl", "--db", str(db)], env)
        try:
            screen = t.read_until(r"brad> ")
            assert ("now holds the pr2 robot's" in screen) == (run == 1), screen
            assert "pybullet build time" not in screen and "argv[0]=" not in screen
            t.type("Describe how to pass me the knife.\n")
            assert "To pass you the knife, I find it" in t.read_until(r"brad> ")
        finally:
            t.close()
    assert (db / "pass.yaml").is_file()
