"""The state of lessons and differences a goal manager keeps per speaker (components/goals/lessons.py):
nested lessons, what lapses and why, and that a lapse is told once."""

from minidiarc.agent.terms import parse_term
from minidiarc.components.goals.lessons import IDLE, Differences, Lesson, Sessions

P = parse_term


def test_lessons_nest_and_close_innermost_first():
    s = Sessions()
    assert s.open_lesson("brad", Lesson(P("serve(self,brad,knife)"), {})) == 1
    assert s.open_lesson("brad", Lesson(P("fetch(self,knife)"), {})) == 2
    assert s.lesson("brad").goal == P("fetch(self,knife)") and s.outer("brad").goal == P("serve(self,brad,knife)")
    assert s.state("brad") == {"learning": ["serve(self,brad,knife)", "fetch(self,knife)"]}
    assert s.close_lesson("brad").goal == P("fetch(self,knife)")
    assert s.close_lesson("brad").goal == P("serve(self,brad,knife)")
    assert s.lesson("brad") is None and s.close_lesson("brad") is None and s.state("brad") == {}


def test_a_drop_is_told_once_to_its_speaker_only():
    s = Sessions()
    s.open_lesson("brad", Lesson(P("nod(self)"), {}))
    s.open_differences("brad", Differences(P("offer(self,brad,mug)"), P("pass(self,brad,mug)"), {}))
    lapsed = s.drop("brad", "speaker:andy")
    assert [(l.kind, str(l.goal), l.why) for l in lapsed] == [
        ("lesson", "nod(self)", "speaker:andy"), ("differences", "offer(self,brad,mug)", "speaker:andy")]
    assert s.take_lapsed("andy") == []
    assert [l.to_dict()["kind"] for l in s.take_lapsed("brad")] == ["lesson", "differences"]
    assert s.take_lapsed("brad") == [] and s.speakers() == set()
    assert s.drop("brad", "cancelled") == []           # nothing open: nothing to tell


def test_a_lesson_left_alone_too_long_is_idle():
    s = Sessions()
    lesson = Lesson(P("nod(self)"), {})
    s.open_lesson("brad", lesson)
    assert not s.idle("brad", now=lesson.touched + IDLE - 1)
    assert s.idle("brad", now=lesson.touched + IDLE + 1)
    assert not s.idle("andy")


def test_dropping_only_the_differences_keeps_the_lesson():
    s = Sessions()
    s.open_lesson("brad", Lesson(P("nod(self)"), {}))
    s.open_differences("brad", Differences(P("offer(self,brad,mug)"), P("pass(self,brad,mug)"), {}))
    s.drop("brad", "interrupted", lessons=False)
    assert s.lesson("brad") is not None and s.current_differences("brad") is None


def test_the_open_lesson_on_an_action_is_found_by_its_name_innermost_first():
    s = Sessions()
    s.open_lesson("brad", Lesson(P("serve(self,brad,knife)"), {}))
    s.open_lesson("brad", Lesson(P("fetch(self,knife)"), {}))
    assert s.lesson_of("brad", "serve").goal == P("serve(self,brad,knife)")
    assert s.lesson_of("brad", "fetch") is s.lesson("brad")
    assert s.lesson_of("brad", "nod") is None and s.lesson_of("andy", "serve") is None
