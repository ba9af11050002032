"""The paper's four case studies at the goal level, on the simulated robots, in one process -- and the
first and fourth again with every component in its own process, with identical results."""

from __future__ import annotations

import pytest

from minidiarc.agent.app.launcher import Agent
from minidiarc.agent.store import copy_store, shipped_db_path

import paper_dialogues as cases


def fresh_db(tmp_path, tag):
    return copy_store(shipped_db_path(), tmp_path / tag)


def play(tmp_path, case, robot="pr2", scene=None, processes=False):
    with Agent.start(robot=robot, db=fresh_db(tmp_path, f"{case.__name__}-{processes}"), scene=scene,
                     processes=processes) as agent:
        return case(agent)


def test_case1_pass_then_modify_then_pass(tmp_path):
    play(tmp_path, cases.case1_pass)


def test_case2_squat_on_the_nao(tmp_path):
    play(tmp_path, cases.case2_squat, robot="nao")


def test_case3_show_is_like_pass(tmp_path):
    play(tmp_path, cases.case3_show, scene={"undetectable": ["knife"]})


def test_case4_pick_up_then_hand_over(tmp_path):
    play(tmp_path, cases.case4_pickup_handover)


@pytest.mark.parametrize("case", [cases.case1_pass, cases.case4_pickup_handover], ids=["case1", "case4"])
def test_one_process_and_many_processes_give_identical_results(tmp_path, case):
    here = play(tmp_path, case, processes=False)
    apart = play(tmp_path, case, processes=True)
    assert apart == here
