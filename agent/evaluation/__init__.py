"""The paper's random evaluation: a seeded generator of scripts and modifications
(:mod:`.generator`), and an independent reference implementation of the modification
operators (:mod:`.reference`) that the project's operators are checked against."""

from minidiarc.agent.evaluation.generator import Case, generate, iter_cases, pool_signatures
from minidiarc.agent.evaluation.reference import BadModification, NoMatch, apply

__all__ = ["BadModification", "Case", "NoMatch", "apply", "generate", "iter_cases", "pool_signatures"]
