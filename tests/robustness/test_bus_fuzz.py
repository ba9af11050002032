"""Bus fuzzing: whatever arrives on a component's rpc key, the component answers it and keeps serving.

Sent to every component (actiondb, modifier, goals, sequencer, body, nl) of a real agent on the loopback
bus, hypothesis-generated: bytes that are not a message (binary, JSON that is not an object, envelopes
with one field missing or of the wrong type), well-typed envelopes of every accepted kind with garbage
bodies, unknown kinds, payloads over the 1 MiB limit, predicates that do not parse, and every field of a
valid request given a value of the wrong JSON type. Each gets an answer at once -- an error reply naming
one of the project's error classes (never a Python KeyError/TypeError leaking out of a handler, never a
timeout) -- and afterwards the component answers ping and a real request, and the store is unchanged.

tests/components/test_robustness.py sends a fixed list of malformed messages; this file generates them.
"""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from minidiarc.agent import errors as E
from minidiarc.agent import vocabulary as V
from minidiarc.agent.component import rpc_key
from minidiarc.agent.errors import FormulaSyntaxError, RemoteError
from minidiarc.app.launcher import Robot
from minidiarc.agent.messages import KIND_RE, MAX_MESSAGE_BYTES
from minidiarc.agent.store import copy_store, shipped_db_path
from minidiarc.agent.terms import parse_term

from language_cases import examples

# on one worker: one agent for the module, its store checked against its start
pytestmark = pytest.mark.xdist_group("bus-fuzz")

FUZZ = dict(deadline=None, database=None,
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much])

PROJECT_ERRORS = frozenset(name for name, c in vars(E).items()
                           if isinstance(c, type) and issubclass(c, E.MinidiarcError))
"""An error reply must name one of these: anything else (KeyError, TypeError ...) escaped a handler."""

TIMEOUT = 10.0

EMPTY_SCRIPT = {"name": "nothing", "params": [], "steps": []}

# (component, kind, a valid body, sent as it is?) -- bodies of kinds that act are only ever sent mutated
VALID = [
    ("actiondb", "lookup", {"name": "pass"}, True),
    ("actiondb", "lookup", {"goal": "pass(self,brad,knife)", "as_of": 1, "partial": False}, True),
    ("actiondb", "by_effect", {"goal": "holding(self,knife)"}, True),
    ("actiondb", "versions", {"name": "pass", "all": True}, True),
    ("actiondb", "history", {"name": "pass"}, True),
    ("actiondb", "undo", {"name": "pass"}, False),
    ("actiondb", "use_version", {"name": "pass", "number": 1}, False),
    ("actiondb", "commit", {"script": {"name": "pass", "steps": []}, "base": 1, "meta": {}}, False),
    ("actiondb", "announce", {"primitives": [{"name": "findObj", "params": ["agent", "object"]}]}, False),
    ("modifier", "modify", {"predicate": "modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step())",
                            "dry_run": True, "meta": {}}, True),
    ("modifier", "learn", {"predicate": "learnAction(self,wave(self),steps(raise(self,arms)))", "meta": {}}, False),
    ("goals", "submit", {"goal": "describeAction(self,pass)", "speaker": "brad", "wait": True, "timeout": 5}, True),
    ("goals", "result", {"id": "g1", "timeout": 0}, False),
    ("goals", "believes", {"formulas": ["holding(self,knife)"]}, True),
    ("goals", "believe", {"formulas": ["on(cup,table)"]}, False),
    ("goals", "cancel", {"id": "nope"}, True),
    ("sequencer", "run", {"goal": "nothing(self)", "script": EMPTY_SCRIPT, "binding": {}, "as_of": None,
                          "id": "fuzz"}, True),
    ("sequencer", "cancel", {"id": "nope"}, True),
    ("body", "perform", {"step": "findObj(self,knife)", "watch": [], "id": "x"}, False),
    ("body", "holds", {"formula": "holding(self,knife)"}, True),
    ("body", "holds", {"formulas": ["holding(self,knife)", "on(cup,table)"]}, True),
    ("body", "snapshot", {"width": 16, "height": 12}, True),
    ("body", "configure", {"pace": None, "check_every": 1}, False),
    ("body", "inject", {"action": "drop", "object": "knife", "after_steps": 0}, False),
    ("body", "reset", {"scene": {}}, False),
    ("body", "secure", {}, False),
    ("nl", "parse", {"text": "pass me the knife", "speaker": "brad"}, True),
    ("nl", "hear", {"text": "describe how to pass me the knife", "speaker": "brad", "timeout": 10}, True),
    ("goals", "role", {"speaker": "andy"}, True),
]

ALSO_OK = {("goals", "submit", "timeout"): (int, float), ("nl", "hear", "timeout"): (int, float),
           ("goals", "result", "timeout"): (int, float), ("actiondb", "lookup", "as_of"): (int, type(None)),
           ("sequencer", "run", "as_of"): (int, type(None)), ("actiondb", "commit", "base"): (int, type(None)),
           ("actiondb", "use_version", "number"): (int, type(None)), ("body", "configure", "pace"): (int, float, type(None)),
           ("goals", "cancel", "id"): (str, type(None)), ("sequencer", "cancel", "id"): (str, type(None))}
"""Fields that take more than one JSON type."""

WRONG = [None, 7, 2.5, True, "text", [], ["x", 1], {}, {"a": 1}]

SIDE_EFFECTS = {"actiondb": {"undo", "announce"}, "body": {"reset", "snapshot", "configure"}}
"""Kinds whose empty body is a legitimate order that changes the agent (undo the last change, perform
nothing, reset the scene, write a file, slow the body down): fuzzed only by the wrong-type test."""

PREDICATE_FIELDS = [
    ("actiondb", "lookup", "goal"), ("actiondb", "by_effect", "goal"), ("modifier", "modify", "predicate"),
    ("modifier", "learn", "predicate"), ("goals", "submit", "goal"), ("goals", "believes", "formulas"),
    ("goals", "believe", "formulas"), ("sequencer", "run", "goal"), ("body", "perform", "step"),
    ("body", "holds", "formula"), ("body", "holds", "formulas"), ("body", "perform", "watch"),
]


@pytest.fixture(scope="module")
def agent(tmp_path_factory):
    db = copy_store(shipped_db_path(), tmp_path_factory.mktemp("busfuzz") / "db")
    a = Robot.start(db=db)
    try:
        a.kinds = {name: a.call(name, "ping").body["kinds"] for name in V.COMPONENTS}
        a.history_at_start = len(a.call("actiondb", "history").body["records"])
        yield a
    finally:
        a.stop()


def answer(agent, component: str, payload: bytes):
    """("reply", Message) or ("error", RemoteError); a timeout or anything else fails the test."""
    try:
        return "reply", agent.bus.request_bytes(rpc_key(component), payload, timeout=TIMEOUT)
    except RemoteError as e:
        return "error", e


def envelope(kind: str, body, fields=None) -> bytes:
    obj = {"v": 1, "kind": kind, "id": "fuzz", "sender": "fuzzer", "body": body}
    obj.update(fields or {})
    return json.dumps(obj).encode()


def assert_serving(agent, component: str) -> None:
    assert agent.call(component, "ping", timeout=TIMEOUT).body["component"] == component


def assert_project_error(e: RemoteError, context) -> None:
    assert e.kind in PROJECT_ERRORS, f"{context}: a {e.kind} escaped the handler: {e.message}"
    assert e.message, context


components = st.sampled_from(V.COMPONENTS)
json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.integers(min_value=2 ** 63, max_value=2 ** 70)
    | st.floats() | st.text(max_size=20),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=12)


# --- bytes that are not a message ------------------------------------------------------------------

@st.composite
def not_a_message(draw):
    choice = draw(st.integers(0, 3))
    if choice == 0:
        data = draw(st.binary(max_size=200))
        return data if not data.lstrip().startswith(b"{") else b"\xff" + data
    if choice == 1:   # JSON, but not an object
        value = draw(json_values.filter(lambda v: not isinstance(v, dict)))
        return json.dumps(value).encode()
    if choice == 2:   # an envelope with one field missing
        obj = {"v": 1, "kind": "ping", "id": "x", "sender": "s", "body": {}}
        del obj[draw(st.sampled_from(sorted(obj)))]
        return json.dumps(obj).encode()
    # an envelope with one field of the wrong type or value
    name = draw(st.sampled_from(["v", "kind", "id", "sender", "body"]))
    good = {"v": int, "kind": str, "id": str, "sender": str, "body": dict}[name]
    if name == "v":
        value = draw(json_values.filter(lambda v: not (type(v) is int and v == 1)))
    elif name == "kind":
        value = draw(json_values.filter(lambda v: not (isinstance(v, str) and KIND_RE.match(v))))
    else:
        value = draw(json_values.filter(lambda v: not isinstance(v, good) or isinstance(v, bool) and good is int))
    return envelope("ping", {}, {name: value})


@settings(max_examples=examples(400), **FUZZ)
@given(components, not_a_message())
def test_bytes_that_are_not_a_message_get_a_message_error(agent, component, payload):
    outcome, got = answer(agent, component, payload)
    assert outcome == "error", (component, payload, got)
    assert got.kind == "MessageError", (component, payload, got)
    assert_serving(agent, component)


# --- well-typed envelopes, garbage bodies ----------------------------------------------------------

FIELD_NAMES = sorted({k for _, _, body, _ in VALID for k in body} | {"name", "goal", "text", "formula", "script",
                                                                     "predicate", "formulas", "id"})


@st.composite
def garbage_request(draw):
    component = draw(components)
    kinds = [k for k in KINDS[component] if k not in SIDE_EFFECTS.get(component, ())]
    kind = draw(st.sampled_from(kinds))
    keys = st.one_of(st.sampled_from(FIELD_NAMES), st.text(max_size=8))
    body = draw(st.dictionaries(keys, json_values, max_size=5))
    return component, kind, body


KINDS = {  # the kinds each component accepts (checked against ping below)
    "actiondb": ["announce", "by_effect", "catalog", "commit", "forget", "history", "list", "lookup", "meet",
                 "ping", "primitives", "undo", "use_version", "versions"],
    "modifier": ["learn", "like", "modify", "ping"],
    "goals": ["believe", "believes", "beliefs", "cancel", "ping", "result", "role", "submit"],
    "sequencer": ["cancel", "ping", "run"],
    "body": ["cancel", "configure", "facts", "holds", "info", "inject", "perform", "ping", "reset", "secure",
             "snapshot"],
    "nl": ["hear", "parse", "ping"],
}


def test_the_fuzzed_kinds_are_the_kinds_the_components_accept(agent):
    assert {n: sorted(k) for n, k in agent.kinds.items()} == {n: sorted(k) for n, k in KINDS.items()}


@settings(max_examples=examples(500), **FUZZ)
@given(garbage_request())
def test_garbage_bodies_of_every_accepted_kind_are_answered(agent, request):
    component, kind, body = request
    payload = json.dumps({"v": 1, "kind": kind, "id": "fuzz", "sender": "fuzzer", "body": body},
                         allow_nan=True).encode()
    outcome, got = answer(agent, component, payload)
    if outcome == "error":
        assert_project_error(got, (component, kind, body))
    assert_serving(agent, component)


@settings(max_examples=examples(150), **FUZZ)
@given(components, st.from_regex(KIND_RE, fullmatch=True).filter(lambda k: len(k) < 60))
def test_unknown_kinds_are_refused_with_the_kinds_accepted(agent, component, kind):
    if kind in KINDS[component]:
        return
    outcome, got = answer(agent, component, envelope(kind, {}))
    assert outcome == "error" and got.kind == "MessageError", got
    assert "does not accept" in got.message and "ping" in got.message, got.message
    assert_serving(agent, component)


# --- oversized payloads ------------------------------------------------------------------------------

@pytest.mark.parametrize("component", V.COMPONENTS)
def test_payloads_over_one_mebibyte_are_refused_and_just_under_is_served(agent, component):
    def ping_of(size: int) -> bytes:
        head = envelope("ping", {"pad": ""})
        return envelope("ping", {"pad": "x" * (size - len(head))})
    under, over = ping_of(MAX_MESSAGE_BYTES), ping_of(MAX_MESSAGE_BYTES + 1)
    assert len(under) == MAX_MESSAGE_BYTES and len(over) == MAX_MESSAGE_BYTES + 1
    outcome, got = answer(agent, component, under)
    assert outcome == "reply" and got.body["component"] == component, got
    for payload in (over, ping_of(4 * MAX_MESSAGE_BYTES)):
        outcome, got = answer(agent, component, payload)
        assert outcome == "error" and got.kind == "MessageError", got
        assert "exceeds the limit" in got.message, got.message
    assert_serving(agent, component)


# --- predicates that do not parse --------------------------------------------------------------------

def _unparseable(text: str) -> bool:
    try:
        parse_term(text)
    except FormulaSyntaxError:
        return True
    return False


@st.composite
def broken_predicate(draw):
    good = draw(st.sampled_from(["pass(self,brad,knife)", "holding(self,knife)", "not(on(cup,table))",
                                 "modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step())",
                                 "moveObj(?a,?o,toward(?b))"]))
    op = draw(st.integers(0, 3))
    if op == 0:
        text = good[:draw(st.integers(0, len(good) - 1))]
    elif op == 1:
        i = draw(st.integers(0, len(good)))
        text = good[:i] + draw(st.sampled_from("(),? !'\"\\\n{}[]:;")) + good[i:]
    elif op == 2:
        text = good.replace(draw(st.sampled_from(["(", ")", ","])), draw(st.sampled_from(["", "((", ",,", " "])), 1)
    else:
        text = draw(st.text(max_size=30))
    return text


@settings(max_examples=examples(300), **FUZZ)
@given(st.sampled_from(PREDICATE_FIELDS), broken_predicate().filter(_unparseable))
def test_predicates_that_do_not_parse_are_refused_naming_the_field(agent, where, text):
    component, kind, field = where
    body = dict(next(b for c, k, b, _ in VALID if (c, k) == (component, kind) and field in b))
    body[field] = [text] if field in ("formulas", "watch") else text
    with pytest.raises(RemoteError) as e:
        agent.call(component, kind, body, timeout=TIMEOUT)
    assert e.value.kind == "MessageError", e.value
    assert repr(field) in e.value.message or f"'{field}[0]'" in e.value.message or field in e.value.message, e.value
    assert_serving(agent, component)


def test_an_utterance_that_does_not_parse_is_refused_by_the_language_component(agent):
    with pytest.raises(RemoteError) as e:
        agent.call("nl", "parse", {"text": "pass(self,brad", "speaker": "brad"})
    assert e.value.kind == "NotUnderstoodError" and e.value.message.startswith("Sorry, I")


# --- every field of a valid request, of the wrong type -------------------------------------------------

def _json_type(v):
    return bool if isinstance(v, bool) else type(v)


WRONG_TYPE_CASES = []
for _component, _kind, _body, _ in VALID:
    for _field, _value in _body.items():
        ok = ALSO_OK.get((_component, _kind, _field), (_json_type(_value),))
        for _wrong in WRONG:
            if _json_type(_wrong) in ok or (_json_type(_wrong) is int and float in ok):
                continue
            if isinstance(_value, list) and isinstance(_wrong, list):
                continue
            if isinstance(_value, dict) and isinstance(_wrong, dict):
                continue
            WRONG_TYPE_CASES.append((_component, _kind, _body, _field, _wrong))


@pytest.mark.parametrize("component,kind,body", [(c, k, b) for c, k, b, sent in VALID if sent],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_the_valid_requests_are_valid(agent, component, kind, body):
    """The wrong-type test below mutates these; sent as they are, they succeed (so each error there is
    the wrong type's doing)."""
    agent.call(component, kind, body, timeout=TIMEOUT)


def test_every_field_of_the_wrong_type_gets_an_error_reply(agent):
    accepted = []
    for component, kind, body, field, wrong in WRONG_TYPE_CASES:
        bad = {**body, field: wrong}
        try:
            agent.call(component, kind, bad, timeout=TIMEOUT)
        except RemoteError as e:
            assert_project_error(e, (component, kind, field, wrong))
        else:
            accepted.append((component, kind, field, wrong))
    assert len(WRONG_TYPE_CASES) > 250
    assert not accepted, f"{len(accepted)} wrong-typed fields were accepted: {accepted}"
    for name in V.COMPONENTS:
        assert_serving(agent, name)


# --- and afterwards -------------------------------------------------------------------------------------

def test_after_all_that_every_component_serves_real_requests_and_the_store_is_unchanged(agent):
    for name in V.COMPONENTS:
        assert_serving(agent, name)
    assert agent.call("actiondb", "lookup", {"name": "pass"}).body["found"]
    assert agent.call("modifier", "modify", VALID[9][2]).body["dry_run"] is True
    assert agent.call("sequencer", "run", VALID[16][2]).body["status"] == "succeeded"
    assert agent.call("nl", "parse", {"text": "pass me the knife"}).body["goal"] == "pass(self,brad,knife)"
    assert agent.world("on(knife,table)") or agent.world("not(on(knife,table))")
    assert len(agent.call("actiondb", "history").body["records"]) == agent.history_at_start
    r = agent.submit("pickUp(self,knife)")
    assert r.ok, r
    assert agent.world("holding(self,knife)")


# --- found by fuzzing: non-finite numbers, huge timeouts, deep nesting -------------------------------

NUMERIC_FIELDS = [("goals", "submit", "timeout"), ("goals", "result", "timeout"), ("nl", "hear", "timeout"),
                  ("body", "configure", "pace"), ("actiondb", "lookup", "as_of"), ("body", "inject", "after_steps")]


@pytest.mark.parametrize("constant", ["NaN", "Infinity", "-Infinity"])
@pytest.mark.parametrize("where", NUMERIC_FIELDS, ids="-".join)
def test_nan_and_infinity_are_not_json_and_are_refused_before_any_handler_runs(agent, where, constant):
    """Python's JSON reader takes NaN and Infinity; they reached handlers: a NaN pace was stored in the
    body (and only its reply failed to encode), an infinite timeout reached zenoh."""
    component, kind, field = where
    pace_before = agent.call("body", "configure", {}).body["pace"]
    body = dict(next(b for c, k, b, _ in VALID if (c, k) == (component, kind) and field in b))
    body[field] = 0
    payload = envelope(kind, body).replace(f'"{field}": 0'.encode(), f'"{field}": {constant}'.encode())
    assert constant.encode() in payload
    outcome, got = answer(agent, component, payload)
    assert outcome == "error" and got.kind == "MessageError" and constant in got.message, got
    assert agent.call("body", "configure", {}).body["pace"] == pace_before


def test_a_huge_timeout_waits_as_long_as_it_takes_and_no_longer(agent):
    """A timeout of 1e308 s once made zenoh raise ValueError("negative timeout") inside the language
    component; the bus now caps a request's wait at a week."""
    r = agent.call("nl", "hear", {"text": "describe how to pass me the knife", "timeout": 1e308}).body
    assert r["ok"] and r["text"].startswith("To pass you the knife"), r
    assert agent.call("goals", "submit", {"goal": "describeAction(self,pass)", "timeout": 1e308}).body["status"] \
        == "succeeded"


@pytest.mark.parametrize("where", PREDICATE_FIELDS, ids="-".join)
def test_a_predicate_nested_thousands_deep_is_refused_not_a_recursion_error(agent, where):
    """A goal nested 5,000 deep parsed (the scanner is iterative) and then overflowed the recursion of
    printing it inside the goal manager (RecursionError escaped as the error reply)."""
    component, kind, field = where
    deep = "describeAction(self," + "f(" * 5000 + "a" + ")" * 5001
    body = dict(next(b for c, k, b, _ in VALID if (c, k) == (component, kind) and field in b))
    body[field] = [deep] if field in ("formulas", "watch") else deep
    with pytest.raises(RemoteError) as e:
        agent.call(component, kind, body, timeout=TIMEOUT)
    assert e.value.kind == "MessageError" and "nested at most" in e.value.message, e.value
    assert_serving(agent, component)


def test_the_nesting_limit_leaves_every_real_term_alone():
    from minidiarc.agent.terms import MAX_DEPTH
    ok = "f(" * MAX_DEPTH + "a" + ")" * MAX_DEPTH
    assert str(parse_term(ok)) == ok
    with pytest.raises(FormulaSyntaxError, match="nested at most"):
        parse_term("f(" + ok + ")")
    with pytest.raises(FormulaSyntaxError, match="nested at most"):
        parse_term("f( " * (MAX_DEPTH + 1) + "a" + " )" * (MAX_DEPTH + 1))   # the lark path, with spaces
