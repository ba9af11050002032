"""Lessons and differences: what a dialogue is in the middle of teaching the robot.

DIARC's main way of teaching is over several turns: "I will teach you how to nod" opens a :class:`Lesson`,
every instruction that follows is performed as a demonstration and, when it succeeds, recorded as a step;
a lesson opened inside another is taught first and then becomes one step of the outer one; "that is how
you nod" teaches the steps (checked like any change). "X is like Y" said without a difference opens a
:class:`Differences`: each difference said is checked against the new script at once and kept; "that is
all" makes the new script with all of them, in one change.

Nothing is stored before the lesson (or the differences) is complete, so a lesson that is dropped —
"never mind", Ctrl-C, another speaker's order, a long silence — leaves nothing half-stored; what was dropped
is said with the next reply to its speaker (:class:`Lapse`).
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from minidiarc.agent.terms import Compound

IDLE = 900.0
"""Seconds a lesson or a list of differences waits for its next turn before it lapses."""


@dataclass
class Lesson:
    goal: Compound                       # the action taught, as first said: nod(self), serve(self,brad,plate)
    meta: dict
    steps: list[Compound] = field(default_factory=list)
    touched: float = field(default_factory=time.monotonic)


@dataclass
class Differences:
    new: Compound                        # offer(self,brad,mug)
    base: Compound                       # pass(self,brad,mug)
    meta: dict
    changes: list[Compound] = field(default_factory=list)    # modifyAction(new,OP,LOC), in the order said
    touched: float = field(default_factory=time.monotonic)


@dataclass(frozen=True)
class Lapse:
    """A lesson or list of differences dropped without its speaker asking: said with their next reply."""
    kind: str                            # "lesson" or "differences"
    goal: Compound
    why: str                             # "cancelled", "idle", "interrupted", or "speaker:NAME"

    def to_dict(self) -> dict:
        return {"kind": self.kind, "goal": str(self.goal), "why": self.why}


class Sessions:
    """The open lessons (a stack per speaker) and differences (one per speaker), thread-safe."""

    def __init__(self):
        self._lock = threading.Lock()
        self.lessons: dict[str, list[Lesson]] = {}
        self._unperformed: set[str] = set()     # speakers whose lessons' steps are recorded, not performed
        self.differences: dict[str, Differences] = {}
        self._lapsed: dict[str, list[Lapse]] = {}

    def lesson(self, speaker: str) -> Lesson | None:
        with self._lock:
            stack = self.lessons.get(speaker)
            return stack[-1] if stack else None

    def set_performing(self, speaker: str, perform: bool) -> None:
        """Whether ``speaker``'s lessons perform each step as it is taught (the default) or only record it."""
        with self._lock:
            (self._unperformed.discard if perform else self._unperformed.add)(speaker)

    def performing(self, speaker: str) -> bool:
        with self._lock:
            return speaker not in self._unperformed

    def lesson_of(self, speaker: str, name: str) -> Lesson | None:
        """The open lesson of ``speaker`` on the action ``name``, if any (the innermost)."""
        with self._lock:
            return next((x for x in reversed(self.lessons.get(speaker) or ()) if x.goal.functor == name), None)

    def outer(self, speaker: str) -> Lesson | None:
        with self._lock:
            stack = self.lessons.get(speaker) or []
            return stack[-2] if len(stack) > 1 else None

    def open_lesson(self, speaker: str, lesson: Lesson) -> int:
        with self._lock:
            stack = self.lessons.setdefault(speaker, [])
            stack.append(lesson)
            return len(stack)

    def close_lesson(self, speaker: str) -> Lesson | None:
        with self._lock:
            stack = self.lessons.get(speaker) or []
            lesson = stack.pop() if stack else None
            if not stack:
                self.lessons.pop(speaker, None)
            return lesson

    def open_differences(self, speaker: str, diffs: Differences) -> None:
        with self._lock:
            self.differences[speaker] = diffs

    def current_differences(self, speaker: str) -> Differences | None:
        with self._lock:
            return self.differences.get(speaker)

    def close_differences(self, speaker: str) -> Differences | None:
        with self._lock:
            return self.differences.pop(speaker, None)

    def drop(self, speaker: str, why: str, lessons: bool = True, differences: bool = True) -> list[Lapse]:
        """Drop ``speaker``'s open lessons and differences without being asked, to be said later."""
        with self._lock:
            out = []
            if lessons:
                out += [Lapse("lesson", l.goal, why) for l in reversed(self.lessons.pop(speaker, []))]
            if differences and speaker in self.differences:
                out.append(Lapse("differences", self.differences.pop(speaker).new, why))
            if out:
                self._lapsed.setdefault(speaker, []).extend(out)
            return out

    def speakers(self) -> set[str]:
        with self._lock:
            return set(self.lessons) | set(self.differences)

    def idle(self, speaker: str, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        with self._lock:
            times = [l.touched for l in self.lessons.get(speaker, [])]
            if speaker in self.differences:
                times.append(self.differences[speaker].touched)
            return bool(times) and now - max(times) > IDLE

    def take_lapsed(self, speaker: str) -> list[Lapse]:
        with self._lock:
            return self._lapsed.pop(speaker, [])

    def state(self, speaker: str) -> dict:
        """What the language component needs to read the speaker's next utterance."""
        with self._lock:
            out = {}
            if self.lessons.get(speaker):
                out["learning"] = [str(l.goal) for l in self.lessons[speaker]]
            if speaker in self.differences:
                d = self.differences[speaker]
                out["differences"] = [str(d.new), str(d.base)]
            return out
