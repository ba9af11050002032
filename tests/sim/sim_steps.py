"""Helpers for the simulation tests: perform steps written as text, query formulas written as text."""

from minidiarc.agent.terms import parse_formula


def run(world, *steps):
    """Perform steps given as text; return their outcomes, failing the test on the first failure."""
    outcomes = []
    for text in steps:
        outcome = world.perform(parse_formula(text))
        assert outcome.ok, f"{text}: {outcome}"
        outcomes.append(outcome)
    return outcomes


def holds(world, text):
    return world.holds(parse_formula(text))
