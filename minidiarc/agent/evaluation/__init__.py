"""The paper's random evaluation: a seeded generator of scripts and modifications, and an
independent reference implementation of the modification operators to check against."""

from minidiarc.agent.evaluation.reference import BadModification, NoMatch, apply

__all__ = ["BadModification", "NoMatch", "apply"]
