"""Aircraft-steps per second of the vectorised dynamics (eq. 7-15 + follower),
against a plain per-aircraft Python loop of the same equations, same run; and
the same step in wind (each aircraft's own, tracking its course over the
ground), against the calm step of the same run.

    python benchmarks/bench_dynamics.py
"""

from __future__ import annotations

import math
import time

import numpy as np

from fisra_companion.core import dynamics, follower
from fisra_companion.core.dynamics import Gains, Limits, State
from fisra_companion.core.units import G

DT = 0.05


def loop_step(s: list[float], tgt, k_vad, lim: Limits, g: Gains) -> list[float]:
    """The same equations, one aircraft, scalar Python (the baseline)."""
    pn, pe, pd, v, psi, gam, phi, phid = s
    psi_c = math.atan2(tgt[1] - pe, tgt[0] - pn)
    h_c = -tgt[2]
    d = math.sqrt((tgt[0] - pn) ** 2 + (tgt[1] - pe) ** 2 + (tgt[2] - pd) ** 2)
    va_c = min(max(k_vad * d, lim.v_min_mps), lim.v_max_mps)
    climb_lim = min(lim.climb_max_mps, v)
    climb = min(max(g.k_h * (h_c + pd), -climb_lim), climb_lim)
    gam_c = min(max(math.asin(climb / v), -lim.gamma_max_rad), lim.gamma_max_rad)
    err = math.pi - (math.pi - (psi_c - psi)) % (2 * math.pi)
    phi_c = min(max(math.atan(g.k_psi * err * v / G), -lim.bank_max_rad), lim.bank_max_rad)
    phid = phid + DT * (g.kp_phi * (phi_c - phi) - g.kd_phi * phid)
    phi = phi + DT * phid
    if abs(phi) > lim.bank_max_rad:
        phi, phid = math.copysign(lim.bank_max_rad, phi), 0.0
    v = min(max(v + DT * g.k_va * (va_c - v), lim.v_min_mps), lim.v_max_mps)
    gl = min(lim.gamma_max_rad, math.asin(min(lim.climb_max_mps, v) / v))
    gam = min(max(gam + DT * g.k_gamma * (gam_c - gam), -gl), gl)
    psi = math.pi - (math.pi - (psi + DT * G * math.tan(phi) / v)) % (2 * math.pi)
    hor = v * math.cos(gam)
    return [
        pn + DT * hor * math.cos(psi),
        pe + DT * hor * math.sin(psi),
        pd - DT * v * math.sin(gam),
        v,
        psi,
        gam,
        phi,
        phid,
    ]


def setup(n: int):
    rng = np.random.default_rng(0)
    s = State.from_arrays(
        p_n=rng.uniform(-3e3, 3e3, n), p_e=rng.uniform(-3e3, 3e3, n), p_d=-300.0,
        v_a=25.0, psi=rng.uniform(-3, 3, n), gamma=0.0, phi=0.0, phi_dot=0.0,
    )  # fmt: skip
    tgt = np.stack([rng.uniform(-4e3, 4e3, n), rng.uniform(-4e3, 4e3, n), np.full(n, -350.0)], -1)
    return s, tgt, np.full(n, 25 / 4000)


def bench_vector(n: int, steps: int, windy: bool = False) -> float:
    s, tgt, k = setup(n)
    lim, g = Limits(), Gains()
    wind = np.random.default_rng(1).uniform(-12.0, 12.0, (n, 2)) if windy else None
    t0 = time.perf_counter()
    for _ in range(steps):
        s = dynamics.step(s, follower.desired(s, tgt, k, lim), lim, g, DT, wind)
    return n * steps / (time.perf_counter() - t0)


def bench_loop(n: int, steps: int) -> float:
    s, tgt, k = setup(n)
    lim, g = Limits(), Gains()
    ac = [
        [getattr(s, f)[i] for f in ("p_n", "p_e", "p_d", "v_a", "psi", "gamma", "phi", "phi_dot")]
        for i in range(n)
    ]
    t0 = time.perf_counter()
    for _ in range(steps):
        ac = [loop_step(a, tgt[i], k[i], lim, g) for i, a in enumerate(ac)]
    return n * steps / (time.perf_counter() - t0)


def main() -> None:
    print(f"{'N':>7} {'vector steps/s':>16} {'loop steps/s':>14} {'ratio':>8} "
          f"{'in wind steps/s':>16} {'wind/calm':>10}")  # fmt: skip
    for n, steps in [(1, 4000), (100, 2000), (10_000, 200)]:
        vec = bench_vector(n, steps)
        loop = bench_loop(n, max(10, steps // max(1, n // 100)))
        windy = bench_vector(n, steps, windy=True)
        print(f"{n:>7} {vec:>16,.0f} {loop:>14,.0f} {vec / loop:>7.1f}x {windy:>16,.0f} "
              f"{windy / vec:>9.2f}x")  # fmt: skip


if __name__ == "__main__":
    main()
