"""The console's JSON API over real HTTP, against a whole agent on a fresh store: every route, the paper's
first case through it, roles, bad inputs, the token and the Host check."""

from __future__ import annotations

import http.client
import json
import re
import threading
import urllib.parse

import pytest

from minidiarc.agent import vocabulary as V
from minidiarc.app.web.server import MAX_BODY, WebServer, is_loopback

from web_helpers import Client, close, serve, wait_until

CHANGE = "When you pass me the knife replace move the knife forward with move the knife toward me."
FORWARD = "moveObj(?act1,?obj,forward)"
TOWARD = "moveObj(?act1,?obj,toward(?act2))"


def steps(client, name="pass", version=None):
    q = f"?version={version}" if version else ""
    body = client.get(f"/api/scripts/{name}{q}").json
    return [s["text"] for s in body["steps"]]


def assert_refused(answer, status, words):
    assert answer.status == status, answer.body
    body = answer.json
    assert words in body["error"]
    assert "Traceback" not in answer.body.decode() and "Error:" not in body["error"]


@pytest.fixture(scope="module")
def unchanged(tmp_path_factory):
    """One agent for the tests that only look, or ask what is refused or not understood: none of them changes
    what it knows, so they need no agent of their own."""
    s = serve(tmp_path_factory.mktemp("unchanged"))
    try:
        yield s
    finally:
        close(s)


# --- the page ------------------------------------------------------------------------------------

def test_the_page_and_its_files_are_served_with_a_strict_policy(unchanged):
    page = unchanged.client.get("/")
    assert page.status == 200 and page.headers["Content-Type"].startswith("text/html")
    assert "script-src" not in page.headers["Content-Security-Policy"]   # default-src 'self': no inline code
    assert "default-src 'self'" in page.headers["Content-Security-Policy"]
    assert b'<script src="/static/console.js"' in page.body
    js = unchanged.client.get("/static/console.js")
    assert js.status == 200 and b"textContent" in js.body and b"innerHTML" not in js.body
    assert unchanged.client.get("/static/console.css").status == 200
    assert_refused(unchanged.client.get("/static/..%2Fserver.py"), 404, "no such file")
    assert_refused(unchanged.client.get("/static/secrets.txt"), 404, "no such file")


def test_info_names_the_agent(unchanged):
    info = unchanged.client.get("/api/info").json
    assert info == {"agent": "robot", "title": "minidiarc — robot", "speaker": "brad", "token_required": False}


# --- roles ----------------------------------------------------------------------------------------

def test_roles_come_from_the_goal_manager(unchanged):
    assert unchanged.client.get("/api/role?speaker=Brad").json == {"speaker": "brad", "role": "supervisor",
                                                                "may_change": True}
    assert unchanged.client.get("/api/role?speaker=andy").json["may_change"] is False
    assert_refused(unchanged.client.get("/api/role?speaker=" + urllib.parse.quote("<b>x</b>")), 400, "speaker")


# --- the paper's first case, and undo ----------------------------------------------------------------

def test_the_first_case_its_history_diff_and_undo(served):
    c = served.client
    first = c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."})
    assert first.status == 200 and first.json["ok"] and first.json["goal"] == "pass(self,brad,knife)"
    assert first.json["text"].lower().startswith("ok")
    goals = c.get("/api/goals").json["goals"]
    assert goals[-1]["utterance"] == "Pass me the knife." and goals[-1]["status"] == "succeeded"
    assert goals[-1]["english"] == first.json["text"]

    change = c.post("/api/say", {"speaker": "brad", "text": CHANGE})
    assert change.status == 200 and change.json["ok"] and change.json["changed"] == "pass"
    assert TOWARD in steps(c) and FORWARD in steps(c, version=1)

    history = c.get("/api/history/pass").json
    assert [v["number"] for v in history["versions"]] == [1, 2] and history["current"] == 2
    new = history["versions"][1]
    assert new["speaker"] == "brad" and new["utterance"] == CHANGE and new["event"] == "overwrite"
    loaded, changed = history["records"]
    assert loaded["event"] == "import" and loaded["diff"] == [] and loaded["version"] == 1
    assert changed["speaker"] == "brad" and changed["utterance"] == CHANGE and changed["version"] == 2
    assert changed["what"] == "changed into version 2, replacing the old one"
    assert [ln for ln in changed["diff"] if ln[:1] in "+-"] == [f"-  - {FORWARD}", f"+  - {TOWARD}"]

    refused = c.post("/api/undo", {"speaker": "andy", "name": "pass"})
    assert_refused(refused, 403, "only a supervisor")
    assert TOWARD in steps(c)                       # nothing changed

    undone = c.post("/api/undo", {"speaker": "brad", "name": "pass"})
    assert undone.status == 200 and undone.json["ok"], undone.body
    assert undone.json["text"].startswith("Ok.") and "pass" in undone.json["text"]
    assert FORWARD in steps(c) and TOWARD not in steps(c)

    back = c.post("/api/use-old", {"speaker": "brad", "name": "pass"})
    assert back.status == 200 and back.json["ok"], back.body
    assert TOWARD in steps(c)
    records = c.get("/api/history/pass").json["records"]
    assert [r["event"] for r in records] == ["import", "overwrite", "restore", "restore"]
    undo, old = records[2:]
    assert undo["what"] == "undid a change; version 1 is current again" and undo["speaker"] == "brad"
    assert undo["utterance"] == "undo the last change to pass (web console)"
    assert [ln for ln in undo["diff"] if ln[:1] in "+-"] == [f"-  - {TOWARD}", f"+  - {FORWARD}"]
    assert old["what"] == "went back to version 2" and old["version"] == 2
    assert_refused(c.post("/api/use-old", {"speaker": "andy", "name": "pass"}), 403, "andy is a user")


def test_a_user_cannot_change_a_skill_by_saying_it_either(unchanged):
    c = unchanged.client
    answer = c.post("/api/say", {"speaker": "andy", "text": CHANGE})
    assert answer.status == 403
    assert answer.json["ok"] is False and answer.json["text"].startswith("Sorry")
    assert TOWARD not in steps(c)


def test_undo_with_nothing_to_undo_says_so(unchanged):
    answer = unchanged.client.post("/api/undo", {"speaker": "brad", "name": "pass"})
    assert answer.status == 200 and answer.json["ok"] is False
    assert answer.json["text"].startswith("Sorry")


def test_not_understood_is_an_answer_not_an_error(unchanged):
    answer = unchanged.client.post("/api/say", {"speaker": "brad", "text": "Florp the zibble."})
    assert answer.status == 200 and answer.json["ok"] is False and answer.json["goal"] is None
    assert answer.json["text"]


# --- looking ----------------------------------------------------------------------------------------

def test_scripts_and_one_script_laid_out_like_the_papers_tables(unchanged):
    c = unchanged.client
    names = {s["name"]: s for s in c.get("/api/scripts").json["scripts"]}
    assert {"pass", "handOver", "pickUp", "moveObj"} <= set(names)
    assert names["moveObj"]["primitive"] and not names["pass"]["primitive"]
    hand_over = c.get("/api/scripts/handOver").json
    labels = [r["label"] for r in hand_over["rows"]]
    assert labels == ["Name", "Parameters", "Pre-Conditions", "Steps", "Operating-Conditions",
                      "Post-Conditions", "Failure-Conditions"]
    rows = {r["label"]: r["lines"] for r in hand_over["rows"]}
    assert rows["Parameters"] == ["Agent: a1", "Agent: a2", "Object: o1"]
    assert rows["Pre-Conditions"] == rows["Operating-Conditions"] == ["holding(?a1,?o1)"]
    assert set(rows["Post-Conditions"]) == {"not(holding(?a1,?o1))", "holding(?a2,?o1)"}
    assert rows["Failure-Conditions"] == []
    assert [s["text"] for s in hand_over["steps"]] == rows["Steps"] == [
        "locate(?a1,?a2)", "moveObj(?a1,?o1,toward(?a2))", "graspObj(?a2,?o1)", "releaseObj(?a1,?o1)"]
    assert all(s["calls"] is None for s in hand_over["steps"])      # primitives only: nothing to expand
    assert [r["lines"] for r in c.get("/api/scripts/moveObj").json["rows"] if r["label"] == "Name"] == [
        ["moveObj  (primitive)"]]


def test_a_step_that_calls_a_script_can_be_expanded(tmp_path):
    tidy = {"name": "tidy", "params": [{"act1": "agent"}, {"obj": "object"}],
            "steps": ["pickUp(?act1,?obj)", "releaseObj(?act1,?obj)"]}
    s = serve(tmp_path, scripts=[tidy])
    try:
        body = s.client.get("/api/scripts/tidy").json
        assert [(st["text"], st["calls"]) for st in body["steps"]] == [
            ("pickUp(?act1,?obj)", "pickUp"), ("releaseObj(?act1,?obj)", None)]
    finally:
        close(s)


def test_script_versions_and_names_that_do_not_exist(unchanged):
    c = unchanged.client
    assert_refused(c.get("/api/scripts/pass?version=7"), 404, "no version 7")
    assert_refused(c.get("/api/scripts/pass?version=abc"), 400, "whole number")
    assert_refused(c.get("/api/scripts/pass?version=-1"), 400, "whole number")
    assert_refused(c.get("/api/scripts/nosuchthing"), 404, "no script called nosuchthing")
    tag = c.get("/api/scripts/" + urllib.parse.quote("<script>"))
    assert_refused(tag, 404, "no script called '<script>'")
    assert tag.headers["Content-Type"].startswith("application/json")
    assert_refused(c.get("/api/history/" + urllib.parse.quote("<img src=x>")), 404, "no script called")
    assert_refused(c.get("/api/history/nosuchthing"), 404, "no script called nosuchthing")


def test_beliefs_follow_what_the_robot_did(served):
    c = served.client
    assert c.post("/api/say", {"speaker": "brad", "text": "Pick up the knife."}).json["ok"]
    assert "holding(self,knife)" not in c.get("/api/beliefs").json["facts"]     # pickUp says no effect yet
    assert c.post("/api/say", {"speaker": "brad", "text": "After you pick up the object successfully you are "
                                                           "holding the object."}).json["ok"]
    assert c.post("/api/say", {"speaker": "brad", "text": "Pick up the knife."}).json["ok"]
    assert "holding(self,knife)" in c.get("/api/beliefs").json["facts"]


def test_the_picture_changes_after_an_action_and_labels_the_objects(served):
    c = served.client
    before = c.get("/api/picture.png")
    assert before.status == 200 and before.body.startswith(b"\x89PNG") and before.headers["Cache-Control"] == "no-store"
    info = c.get("/api/picture").json
    assert {"knife", "brad"} <= {label["name"] for label in info["labels"]}
    assert all(0 <= label["x"] < info["width"] and 0 <= label["y"] < info["height"] for label in info["labels"])
    assert c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json["ok"]
    wait_until(lambda: c.get("/api/picture").json["seq"] > info["seq"])
    after = c.get("/api/picture.png")
    assert after.body != before.body and int(after.headers["X-Picture-Seq"]) > info["seq"]


def test_events_stream_goals_steps_pictures_and_changes(served):
    host, port = served.server.host, served.server.port
    conn = http.client.HTTPConnection(host, port, timeout=30)
    conn.request("GET", "/api/events")
    stream = conn.getresponse()
    assert stream.status == 200 and stream.getheader("Content-Type") == "text/event-stream"
    seen: dict[str, list] = {}

    def read():
        kind = None
        for raw in stream:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                kind = line[7:]
            elif line.startswith("data: ") and kind:
                seen.setdefault(kind, []).append(json.loads(line[6:]))
                if kind == "changed":
                    return
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        wait_until(lambda: served.console._listeners)       # the stream is listening
        assert served.client.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json["ok"]
        assert served.client.post("/api/say", {"speaker": "brad", "text": CHANGE}).json["ok"]
        reader.join(30)
        assert not reader.is_alive()
    finally:
        conn.close()
    statuses = [e["goal"]["status"] for e in seen["goal"]]
    assert "running" in statuses and "succeeded" in statuses
    assert {"findObj(self,knife)", "releaseObj(self,knife)"} <= {e["step"] for e in seen["step"]}
    assert seen["picture"] and all(e["labels"] for e in seen["picture"])
    assert seen["changed"] == [{"type": "changed", "name": "pass", "version": 2, "decision": "overwrite",
                                "speaker": "brad"}]


def test_stop_cancels_the_running_action(served):
    c = served.client
    served.agent.call(V.BODY, "configure", {"pace": 0.05})     # slow motion: the action lasts long enough
    result = {}
    saying = threading.Thread(target=lambda: result.update(
        c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json))
    saying.start()
    running = wait_until(lambda: [g for g in c.get("/api/goals").json["goals"] if g["status"] == "running"])
    stopped = c.post("/api/stop", {})
    assert stopped.status == 200 and running[0]["id"] in stopped.json["cancelled"]
    saying.join(60)
    assert result["status"] == "cancelled" and result["ok"] is False
    goal = wait_until(lambda: [g for g in c.get("/api/goals").json["goals"] if g["status"] == "cancelled"])[0]
    assert goal["english"] == result["text"] and not re.search(r"[a-z]\(", goal["english"])


def test_reset_lays_the_scene_out_again(served):
    c = served.client
    start = served.agent.world_facts()
    assert c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json["ok"]
    assert served.agent.world("not(on(knife,table))") or served.agent.world_facts() != start
    seq = c.get("/api/picture").json["seq"]
    reset = c.post("/api/reset", {})
    assert reset.status == 200 and reset.json["text"] == "Ok. Everything is back where it was at the start."
    assert served.agent.world_facts() == start
    wait_until(lambda: c.get("/api/picture").json["seq"] > seq)     # the camera shows it at once
    assert c.get("/api/reset").status == 405
    page = c.get("/").body.decode()
    assert 'id="reset"' in page and "Put everything back" in page


# --- bad input ------------------------------------------------------------------------------------

def test_bad_requests_get_a_reason_and_the_console_keeps_serving(served):
    c = served.client
    assert_refused(c.post("/api/say", raw=b"{bad", headers={"Content-Type": "application/json"}), 400, "not JSON")
    assert_refused(c.post("/api/say", raw=b"[1, 2]", headers={"Content-Type": "application/json"}), 400,
                   "JSON object")
    assert_refused(c.post("/api/say", raw=b"\xff\xfe", headers={"Content-Type": "application/json"}), 400, "UTF-8")
    assert_refused(c.post("/api/say", raw=b'{"text": "hi"}', headers={"Content-Type": "text/plain"}), 415,
                   "application/json")
    big = json.dumps({"speaker": "brad", "text": "x" * (MAX_BODY + 10)}).encode()
    assert_refused(c.post("/api/say", raw=big, headers={"Content-Type": "application/json"}), 413, "at most")
    assert_refused(c.post("/api/say", {"speaker": "brad"}), 400, "'text'")
    assert_refused(c.post("/api/say", {"speaker": "brad", "text": 5}), 400, "'text'")
    assert_refused(c.post("/api/say", {"speaker": "brad", "text": "y" * 2001}), 400, "at most 2000")
    assert_refused(c.post("/api/say", {"speaker": "<script>", "text": "hi"}), 400, "speaker")
    assert_refused(c.post("/api/undo", {"speaker": "brad"}), 400, "'name'")
    assert_refused(c.post("/api/undo", {"speaker": "brad", "name": "no such/name"}), 404, "no script")
    assert_refused(c.get("/api/nothing/here"), 404, "no such page or API route: GET /api/nothing/here")
    assert_refused(c.get("/api/say"), 405, "does not accept GET")
    assert_refused(c.request("DELETE", "/api/scripts/pass"), 405, "does not accept DELETE")
    assert c.get("/api/info").status == 200
    assert c.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json["ok"]


def test_a_component_that_is_gone_is_a_503_with_a_sentence(served):
    served.agent.components[V.GOALS].stop()
    answer = served.client.get("/api/beliefs")
    assert_refused(answer, 503, "the robot did not answer")
    assert served.client.get("/api/scripts").status == 200


def test_the_host_header_must_name_this_console(unchanged):
    assert_refused(unchanged.client.get("/api/info", headers={"Host": "evil.example:80"}), 421, "its own address")
    assert unchanged.client.get("/api/info", headers={"Host": f"localhost:{unchanged.server.port}"}).status == 200


# --- the token ------------------------------------------------------------------------------------

def test_another_host_than_loopback_makes_a_token():
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.0.2.7")

    class FakeBus:
        agent = "robot"

    class Idle:
        bus = FakeBus()
    assert WebServer(Idle(), host="127.0.0.1").token is None
    made = WebServer(Idle(), host="192.0.2.7").token
    assert made and len(made) >= 24 and made != WebServer(Idle(), host="192.0.2.7").token


@pytest.fixture
def guarded(tmp_path):
    s = serve(tmp_path, token="s3cret-token")
    try:
        yield s
    finally:
        close(s)


def test_the_token_is_needed_for_every_route(guarded):
    bare = guarded.client
    for path in ("/api/info", "/api/scripts", "/api/picture.png", "/api/events", "/static/console.js"):
        assert_refused(bare.get(path), 401, "needs its token")
    assert_refused(bare.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}), 401, "token")
    page = bare.get("/")
    assert page.status == 401 and b"needs its token" in page.body
    assert_refused(bare.get("/api/info", headers={"X-Minidiarc-Token": "wrong"}), 401, "token")
    assert bare.get("/api/info", headers={"X-Minidiarc-Token": "s3cret-token"}).json["token_required"] is True
    assert bare.get("/api/info", headers={"Authorization": "Bearer s3cret-token"}).status == 200
    login = bare.get("/?token=s3cret-token")
    assert login.status == 302 and login.headers["Location"] == "/"
    cookie = login.headers["Set-Cookie"]
    assert "minidiarc_token=s3cret-token" in cookie and "HttpOnly" in cookie and "SameSite=Strict" in cookie
    with_cookie = Client(guarded.server.url, {"Cookie": "minidiarc_token=s3cret-token"})
    assert with_cookie.get("/").status == 200
    assert with_cookie.post("/api/say", {"speaker": "brad", "text": "Pass me the knife."}).json["ok"]
    assert bare.get("/?token=wrong").status == 401
