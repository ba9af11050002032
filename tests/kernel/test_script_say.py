"""The optional ``say:`` key of the script file format: phrasing frames that travel with the script."""

import pytest

from minidiarc.agent import codec
from minidiarc.agent.errors import MinidiarcError

OFFER = """name: offer
say: ["offer {act2} {obj}", "offer {obj} to {act2}"]
params: [{act1: agent}, {act2: agent}, {obj: object}]
steps: ["findObj(?act1,?obj)", "graspObj(?act1,?obj)"]
"""


def test_say_is_read_written_and_read_back_the_same():
    script = codec.loads(OFFER)
    assert script.say == ("offer {act2} {obj}", "offer {obj} to {act2}")
    assert codec.loads(codec.dumps(script)) == script
    assert codec.from_dict(codec.to_dict(script)) == script
    assert "say" not in codec.to_dict(codec.loads(OFFER.replace(OFFER.splitlines()[1] + "\n", "")))


@pytest.mark.parametrize("say,complaint", [
    ('["offer {thing}"]', r"names \{thing\}, which is not a parameter"),
    ('["{act2} offer"]', "must start with a word"),
    ('"offer {act2}"', "expected"),
    ('["Offer_it {obj}"]', "neither a lower-case word"),
])
def test_a_bad_phrasing_is_refused_with_what_and_where(say, complaint):
    text = OFFER.replace('["offer {act2} {obj}", "offer {obj} to {act2}"]', say)
    with pytest.raises(MinidiarcError, match=complaint) as info:
        codec.loads(text)
    assert "offer" in str(info.value)
