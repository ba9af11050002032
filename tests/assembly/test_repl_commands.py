"""The REPL's slash commands a newcomer reaches for, on a real robot (one process, a fresh store): the
scene laid out again (``/reset``, ``/reset NAME``), a script named in any case (``/show pickup``), a
picture one can read (``/picture``: large, with the console's labels drawn in), and, on kinova, both of
the user study's tasks from one session as the study showed them."""

from __future__ import annotations

import io
import struct

import pytest
from rich.console import Console

from minidiarc.agent.terms import parse_formula as F
from minidiarc.app.dialogue import RESET, Dialogue
from minidiarc.app.picture import SIZE
from minidiarc.app.repl import THEME, Repl


class Session:
    """A Repl on a dialogue, its screen a string."""

    def __init__(self, dialogue):
        self.dialogue = dialogue
        self.screen = io.StringIO()
        self.repl = Repl(dialogue, console=Console(file=self.screen, theme=THEME, width=200, highlight=False,
                                                   color_system=None))

    def line(self, text: str) -> str:
        start = self.screen.tell()
        self.repl.handle(text)
        return self.screen.getvalue()[start:]


@pytest.fixture(scope="module")
def pr2():
    with Dialogue.open(robot="pr2", fresh=True) as d:
        yield d


def test_reset_lays_the_scene_out_again_and_keeps_what_was_learned(pr2):
    s = Session(pr2)
    start = pr2.facts()
    assert "toward you instead of forward" in s.line(
        "When you pass me the knife replace move the knife forward with move the knife toward me.")
    assert "robot: Ok." in s.line("Pass me the knife.")
    assert pr2.holds(F("within_reach(knife,brad)")) and pr2.facts() != start
    assert RESET in s.line("/reset")
    assert pr2.facts() == start and not pr2.holds(F("within_reach(knife,brad)"))
    assert "moveObj(?act1,?obj,toward(?act2))" in [str(x) for x in pr2.script("pass").steps]
    assert "/reset" in s.line("/help")


def test_a_scene_name_the_robot_does_not_have_lists_the_ones_it_has(pr2):
    s = Session(pr2)
    out = s.line("/reset the moon")
    assert "I know no scene called the moon; the scenes I know: default." in out


@pytest.mark.parametrize("typed", ["pickup", "PICKUP", "pick up", "pickUp"])
def test_show_finds_a_script_in_any_case(pr2, typed):
    out = Session(pr2).line(f"/show {typed}")
    assert "findObj(?act1,?obj)" in out and "graspObj(?act1,?obj)" in out and "I know no script" not in out


def test_show_and_history_offer_the_names_that_come_close(pr2):
    s = Session(pr2)
    assert "I know no script called pikup. Did you mean pickUp?" in s.line("/show pikup")
    assert "Did you mean handOver?" in s.line("/history handover_")
    assert "I know no script called zzz. /scripts lists the ones I know." in s.line("/show zzz")
    assert "version 1" in s.line("/history PASS")


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_picture_is_large_and_has_the_labels_drawn_in(pr2, tmp_path):
    from PIL import Image
    s = Session(pr2)
    out = s.line(f"/picture {tmp_path / 'scene.png'}")
    png = (tmp_path / "scene.png").read_bytes()
    assert _png_size(png) == SIZE and f"{SIZE[0]}×{SIZE[1]}" in out and "things labelled" in out
    raw, labels = pr2.picture(*SIZE)
    assert {"knife", "brad"} <= {label["name"] for label in labels}
    drawn = Image.open(io.BytesIO(png)).convert("RGB")
    bare = Image.open(io.BytesIO(raw)).convert("RGB")
    # each label's dot is drawn where the body says the thing shows, and its name's box above it
    for label in labels:
        assert drawn.getpixel((label["x"], label["y"])) != bare.getpixel((label["x"], label["y"])), label
    boxes = sum(1 for x in range(0, SIZE[0], 2) for y in range(0, SIZE[1], 2)
                if drawn.getpixel((x, y)) == (255, 255, 240))
    assert boxes > 100 * len(labels)                  # the light boxes the names are written on
    assert "Cannot write" in s.line(f"/picture {tmp_path / 'no' / 'such' / 'dir.png'}")


def test_on_kinova_both_study_tasks_run_from_one_session_as_the_study_showed_them():
    with Dialogue.open(robot="kinova", fresh=True) as kinova:
        s = Session(kinova)
        assert "robot: Ok." in s.line("Set the table.")
        assert kinova.holds(F("on(fork2,fork)"))                  # the study's first flaw
        out = s.line("/reset clear the plate")
        assert RESET in out
        assert kinova.holds(F("on(fork,plate)")) and kinova.holds(F("on(bread,plate)"))
        assert "robot: Ok." in s.line("Clear the plate.")
        assert kinova.holds(F("in(knife,trash_bin)")) and kinova.holds(F("in(bread,trash_bin)"))   # its second
        assert RESET in s.line("/reset set-the-table")
        assert kinova.holds(F("on(fork2,table)")) and "bread" not in " ".join(map(str, kinova.facts()))
