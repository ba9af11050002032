"""The paper's four case studies at the goal level, on the simulated robots, in one process -- and the
first and fourth also with every component in its own process, with identical results."""

from __future__ import annotations

from minidiarc.app.launcher import Robot
from minidiarc.agent.store import copy_store, shipped_db_path

import paper_dialogues as cases


def fresh_db(tmp_path, tag):
    return copy_store(shipped_db_path(), tmp_path / tag)


def play(tmp_path, case, robot="pr2", scene=None, processes=False):
    with Robot.start(robot=robot, db=fresh_db(tmp_path, f"{case.__name__}-{processes}"), scene=scene,
                     processes=processes) as agent:
        return case(agent)


def test_case1_pass_then_modify_then_pass_in_one_process_and_in_many(tmp_path):
    assert play(tmp_path, cases.case1_pass, processes=True) == play(tmp_path, cases.case1_pass)


def test_case2_squat_on_the_nao(tmp_path):
    play(tmp_path, cases.case2_squat, robot="nao")


def test_case3_show_is_like_pass(tmp_path):
    play(tmp_path, cases.case3_show, scene={"undetectable": ["knife"]})


def test_case4_pick_up_then_hand_over_in_one_process_and_in_many(tmp_path):
    assert play(tmp_path, cases.case4_pickup_handover, processes=True) == play(tmp_path, cases.case4_pickup_handover)
