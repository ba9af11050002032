"""Through the real components on the bus: every error path a person can reach — changes that cannot be
made, lessons out of place, refusals, unknown actions and failed orders — is answered in plain English
(the check of tests/robustness/test_plain_english.py), and the store is unchanged by each refusal."""

import re

from minidiarc.components.goals.roles import Roles

from helpers import current, hear, robot

ERROR_PATHS = [
    ("brad", "When you do a squat, remove crouch after you stand up."),
    ("brad", "When you do a squat, lower your arms after you jump."),
    ("brad", "When you pass me the knife, replace move it left with move it right."),
    ("brad", "When you pass me the knife, remove find the knife after you release it."),
    ("brad", "Before you pick up the knife you must be on the table."),
    ("brad", "Remove release the knife."),
    ("brad", "Add pre condition you see the knife."),
    ("brad", "That is how you nod."),
    ("brad", "Forget how to crouch."),
    ("brad", "Forget how to juggle."),
    ("brad", "Undo the last change to juggle."),
    ("brad", "Use the old way of squat."),
    ("brad", "Do you know how to juggle?"),
    ("brad", "Show me the knife."),
    ("brad", "Describe how to show me the knife."),
    ("brad", "Hold the cup."),
    ("brad", "Hand me the knife."),
    ("brad", "yes"),
    ("brad", "Why?"),
    ("brad", "Offer me the mug is like juggle me the mug."),
    ("brad", "Offer me the mug is like pass me the mug."),
    ("brad", "Remove jump."),
    ("brad", "Replace move the mug down with move the mug left."),
    ("brad", "That is all."),
    ("andy", "I will teach you how to nod."),
    ("andy", "When you do a squat, remove crouch."),
    ("andy", "Forget how to squat."),
    ("brad", "florp the knife"),
    ("brad", "When you pass me the knife"),
]


def assert_plain(reply: str, said: str) -> None:
    words = re.sub(r"(?:(?<=\s)|^)(['\"])(.*?)\1(?=[\s,.;:!?)]|$)",
                   lambda m: "" if m.group(2).strip().lower() in said.lower() else m.group(0), reply)
    assert "(" not in words and "_" not in words, reply
    assert not re.search(r"\?[A-Za-z]", words) and not re.search(r"\b[a-z]+[A-Z]\w*", words), reply


def test_every_error_path_through_the_components_is_answered_in_plain_english(bus, db_dir):
    with robot(bus, db_dir, roles=Roles({"brad": "supervisor"}, "user")):
        squat_before = current(bus, "squat")
        answers = []
        for speaker, said in ERROR_PATHS:
            reply = hear(bus, said, speaker)
            assert_plain(reply["text"], said)
            answers.append((said, reply["ok"], reply["text"]))
        refused = [a for a in answers if not a[1]]
        assert len(refused) >= 20, answers
        assert current(bus, "squat") == squat_before
        assert current(bus, "offer") is not None        # the one change the dialogue completed
        texts = dict((s, t) for s, _, t in answers)
        assert texts["When you do a squat, remove crouch after you stand up."] == \
            "When I do a squat I never crouch down after I stand up, so there was nothing to remove. " \
            "Did you mean before I stand up?"
        assert texts["Forget how to crouch."].startswith("Sorry, I cannot forget how to crouch")
