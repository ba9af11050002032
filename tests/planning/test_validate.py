"""The step-sequence validation of the consistency check: unified-planning's validator finds every break,
and the screen that skips it when nothing can break agrees with it."""

from __future__ import annotations

import random

from minidiarc.agent.planning.validate import Need, violations
from minidiarc.agent.terms import Compound, Const, negate

ATOMS = [Compound(p, (Const(a),)) for p in ("raised", "standing", "crouching") for a in ("me", "you")]


def literal(rng):
    f = rng.choice(ATOMS)
    return negate(f) if rng.random() < 0.5 else f


def test_the_screen_agrees_with_the_validator_on_random_sequences():
    rng = random.Random(3)
    broke = 0
    for _ in range(120):
        n = rng.randint(0, 4)
        start = {literal(rng) for _ in range(rng.randint(0, 2))}
        start = {f for f in start if negate(f) not in start}
        effects = [tuple({literal(rng) for _ in range(rng.randint(0, 2))}) for _ in range(n)]
        effects = [tuple(f for f in e if negate(f) not in e) for e in effects]
        needs = [Need(rng.choice(("pre", "operating")), rng.randrange(n) if n and rng.random() < 0.7 else None,
                      literal(rng)) for _ in range(rng.randint(1, 3))]
        needs = list(dict.fromkeys(needs))
        plain = violations(start, effects, needs, screen=False)
        assert violations(start, effects, needs) == plain
        broke += bool(plain)
    assert 10 < broke < 110          # both kinds of case were met


def test_a_break_names_the_step_that_made_it():
    up, down = Compound("raised", (Const("me"),)), negate(Compound("raised", (Const("me"),)))
    (v,) = violations([up], [(), (down,), ()], [Need("pre", 2, up), Need("post", None, down)])
    assert v.need == Need("pre", 2, up) and v.broken_by == 1
