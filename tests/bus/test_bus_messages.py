"""The message envelope: round trip, and every way decoding can refuse."""

from __future__ import annotations

import json

import pytest

from minidiarc.agent.errors import MessageError
from minidiarc.agent.messages import (
    ERROR, MAX_MESSAGE_BYTES, REPLY, VERSION, Message, decode, encode, error_message)
from minidiarc.agent.terms import parse_term


def wire(**fields):
    env = {"v": VERSION, "kind": "goal", "id": "1", "sender": "s", "body": {}}
    env.update(fields)
    return json.dumps({k: v for k, v in env.items() if v is not ...}).encode()


def test_round_trip_carries_terms_as_canonical_text():
    goal = parse_term("pass(self,brad,knife)")
    msg = Message("goal", {"goal": goal, "facts": {parse_term("on(b,a)"), parse_term("holding(self,knife)")},
                           "n": 3}, sender="robot/nl")
    raw = json.loads(encode(msg))
    assert raw == {"v": 1, "kind": "goal", "id": msg.id, "sender": "robot/nl",
                   "body": {"goal": "pass(self,brad,knife)", "facts": ["holding(self,knife)", "on(b,a)"], "n": 3}}
    back = decode(encode(msg))
    assert back.formula("goal") == goal and back.id == msg.id and back.sender == "robot/nl"
    assert back.formulas("facts") == (parse_term("holding(self,knife)"), parse_term("on(b,a)"))


def test_replies_keep_the_request_id():
    req = Message("lookup", {})
    assert req.reply({"x": 1}).kind == REPLY and req.reply().id == req.id
    err = req.error_reply(ValueError("bad"))
    assert err.kind == ERROR and err.id == req.id and dict(err.body) == {"error": "ValueError", "message": "bad"}


def test_body_is_read_only():
    msg = Message("goal", {"a": 1})
    with pytest.raises(TypeError):
        msg.body["a"] = 2
    back = decode(encode(msg))               # decode builds its message without the constructor
    assert back == msg and hash(back.kind) == hash(msg.kind)
    with pytest.raises(TypeError):
        back.body["a"] = 2
    source = {"a": [1]}
    built = Message("goal", source)
    source["a"] = "changed later"             # the message keeps what it was given
    assert json.loads(encode(built))["body"] == {"a": [1]}


@pytest.mark.parametrize("data, match", [
    (b"", "empty message"),
    (b"{not json", "not JSON"),
    (b"\xff\xfe", "not UTF-8"),
    (b"[1, 2]", "must be a JSON object, found a list"),
    (b'"text"', "must be a JSON object, found a string"),
    (wire(v=...), "no version field"),
    (wire(v=2), "unsupported message version 2"),
    (wire(v="1"), "unsupported message version '1'"),
    (wire(v=True), "unsupported message version True"),
    (wire(kind=...), "no field 'kind'"),
    (wire(kind=7), "field 'kind' must be a string, found an integer"),
    (wire(kind=""), "message kind must be a name"),
    (wire(id=None), "field 'id' must be a string, found null"),
    (wire(body=[]), "field 'body' must be an object, found a list"),
    (wire(sender=...), "no field 'sender'"),
])
def test_decode_says_what_is_wrong(data, match):
    with pytest.raises(MessageError, match=match):
        decode(data)


def test_oversized_messages_are_refused_both_ways():
    big = Message("blob", {"x": "a" * MAX_MESSAGE_BYTES})
    with pytest.raises(MessageError, match="exceeds the limit of 1048576 bytes"):
        encode(big)
    with pytest.raises(MessageError, match="exceeds the limit"):
        decode(b" " * (MAX_MESSAGE_BYTES + 1))
    just_fits = wire(body={"x": ""})
    assert decode(just_fits.replace(b'"x":""', b'"x":"' + b"a" * (MAX_MESSAGE_BYTES - len(just_fits)) + b'"'))


def test_unserialisable_bodies_are_refused():
    with pytest.raises(MessageError, match="not JSON-serialisable"):
        encode(Message("goal", {"x": object()}))
    with pytest.raises(MessageError, match="not JSON-serialisable"):
        encode(Message("goal", {"x": float("nan")}))


@pytest.mark.parametrize("body, reader, match", [
    ({}, lambda m: m.formula("goal"), "goal message: missing field 'goal'"),
    ({"goal": 3}, lambda m: m.formula("goal"), "field 'goal' must be a string, found an integer"),
    ({"goal": "pass(self"}, lambda m: m.formula("goal"), "field 'goal' is not a canonical formula"),
    ({"goal": "knife"}, lambda m: m.formula("goal"), "field 'goal' must be a predicate"),
    ({"facts": ["on(a,b)", "on(a"]}, lambda m: m.formulas("facts"), r"field 'facts\[1\]' is not a canonical"),
    ({"facts": ["on(a,b)", 1]}, lambda m: m.formulas("facts"), r"field 'facts\[1\]' must be a formula as text"),
    ({"n": True}, lambda m: m.field("n", int), "field 'n' must be an integer, found a boolean"),
])
def test_body_fields_are_checked_and_named(body, reader, match):
    with pytest.raises(MessageError, match=match):
        reader(decode(encode(Message("goal", body))))


def test_optional_fields_and_terms():
    msg = decode(encode(Message("goal", {"dir": "toward(?act2)"})))
    assert msg.text("missing", "dflt") == "dflt" and msg.formulas("none", ()) == ()
    assert str(msg.term("dir")) == "toward(?act2)"


def test_messages_cannot_be_built_invalid():
    for bad in ("", "has space", None):
        with pytest.raises(MessageError, match="kind must be a name"):
            Message(bad)
    with pytest.raises(MessageError, match="body must be an object"):
        Message("goal", ["x"])
    with pytest.raises(MessageError, match="keys must be strings"):
        Message("goal", {1: "x"})


def test_error_text_is_bounded():
    body = error_message(RuntimeError("x" * 100_000)).body
    assert len(body["message"]) <= 4000 and body["message"].endswith("(truncated)")


def test_message_ids_are_32_hex_digits_unique_in_threads_and_across_processes():
    import subprocess
    import sys
    import threading
    from minidiarc.agent.messages import new_id
    ids: list[str] = []
    threads = [threading.Thread(target=lambda: ids.extend(new_id() for _ in range(2000))) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(ids)) == len(ids) == 8000
    assert all(len(i) == 32 and int(i, 16) >= 0 for i in ids)
    other = subprocess.run([sys.executable, "-c", "from minidiarc.agent.messages import new_id; print(new_id())"],
                           capture_output=True, text=True, check=True).stdout.strip()
    assert len(other) == 32 and other[:16] != ids[0][:16]      # another process: another prefix
