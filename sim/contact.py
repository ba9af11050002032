"""Contacts read from the physics: the one test of "resting on" that primitives and ground truth share.

A primitive checks that what it put down came to rest where it was put, and ground truth answers
``on(X,Y)``; both must mean the same thing by it, so the test lives here, below both.
"""

from __future__ import annotations

UPWARD = 0.7
"""The least upward component of a contact normal that counts as one body lying on another."""

TOUCHING = 0.005
"""The largest contact distance (metres) that still counts as touching."""


def resting_on(client, upper: int, lower: int) -> bool:
    """``upper`` touches ``lower`` from above: a contact whose normal on ``lower`` points up."""
    for cp in client.getContactPoints(bodyA=upper, bodyB=lower):
        if cp[7][2] > UPWARD and cp[8] < TOUCHING:
            return True
    return False
