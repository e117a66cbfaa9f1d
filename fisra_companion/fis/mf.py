"""Membership functions, pure functions of x and broadcastable parameters.

Every function takes ``x`` of shape (..., 1) or (...,) and parameters whose
last axis is the term axis, so a whole variable (all its terms, all lanes)
is one call. Parameters follow scikit-fuzzy's conventions:

- ``trapezoid`` [a, b, c, d], a <= b <= c <= d; ``triangle`` [a, b, c] is [a, b, b, c];
- ``gaussian`` [mean, sigma];
- ``bell`` (generalised bell) [a, b, c]: width a, slope b, centre c.

At a shoulder (a == b or c == d) the value is 1 on the flat side, as in
scikit-fuzzy and fuzzylite.
"""

from __future__ import annotations

import numpy as np

# Number of parameters each type takes, in file order.
N_PARAMS = {"trapezoid": 4, "triangle": 3, "gaussian": 2, "bell": 3}


def trapezoid(x, a, b, c, d):
    """Trapezoid membership in [0, 1]."""
    with np.errstate(divide="ignore", invalid="ignore"):
        rise = np.minimum(np.maximum((x - a) / (b - a), 0.0), 1.0)
        fall = np.minimum(np.maximum((d - x) / (d - c), 0.0), 1.0)
    # The unused branch may hold inf/nan where a == b or c == d; where() drops it.
    return np.where(x < b, rise, np.where(x <= c, 1.0, fall))


def gaussian(x, mean, sigma):
    return np.exp(-0.5 * ((x - mean) / sigma) ** 2)


def bell(x, a, b, c):
    return 1.0 / (1.0 + np.abs((x - c) / a) ** (2.0 * b))


def as_trapezoid_params(kind: str, params: list[float]) -> list[float]:
    """A triangle is a trapezoid with b == c; the others pass through."""
    if kind == "triangle":
        a, b, c = params
        return [a, b, b, c]
    return list(params)


def evaluate(kind: str, x, p):
    """Membership of ``x`` for a term of ``kind`` with parameter array ``p`` (..., k)."""
    if kind in ("trapezoid", "triangle"):
        return trapezoid(x, p[..., 0], p[..., 1], p[..., 2], p[..., 3])
    if kind == "gaussian":
        return gaussian(x, p[..., 0], p[..., 1])
    if kind == "bell":
        return bell(x, p[..., 0], p[..., 1], p[..., 2])
    raise ValueError(f"unknown membership function type {kind!r}")
