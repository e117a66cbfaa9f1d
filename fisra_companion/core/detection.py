"""TCAS-style conflict detection (paper eq. 28-29; TCAS II v7.1 logic).

Two modes, both per ownship-intruder pair and elementwise over any shape:

- ``paper`` (default): range tau d_h / V_x and vertical tau |d_v| / V_zc
  against tau, and separations against DMOD and ZTHR at low closure rates;
- ``tcas2``: TCAS II's modified tau (r^2 - DMOD^2) / (r r_dot), time to
  co-altitude against TCOA, ZTHR, and for RAs the horizontal miss distance
  filter. Tables per sensitivity level from DAIDALUS's TCAS3D configuration.

An alert level is 0 none, 1 TA, 2 RA.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core.geometry import Relative, relative
from fisra_companion.core.units import FT, NMI

NONE, TA, RA = 0, 1, 2
LEVEL_NAMES = ("none", "TA", "RA")


@dataclass(frozen=True)
class Volume:
    """One alert level's thresholds (SI)."""

    tau_s: float
    dmod_m: float
    zthr_m: float
    tcoa_s: float | None = None  # tcas2: time to co-altitude; None = tau_s
    hmd_m: float | None = None  # tcas2 RA: horizontal miss distance filter


@dataclass(frozen=True)
class Detector:
    """Thresholds for TA and RA and the logic that applies them."""

    name: str
    mode: str  # paper | tcas2
    ta: Volume
    ra: Volume
    lookahead_s: float = 60.0

    def violates(self, rel: Relative, volume: Volume) -> np.ndarray:
        """True where the pair is inside ``volume``'s alerting thresholds now."""
        abs_dv = np.abs(rel.d_v_m)
        if self.mode == "paper":
            horizontal = (rel.d_h_m < volume.dmod_m) | (rel.tau_range_s < volume.tau_s)
            vertical = (abs_dv < volume.zthr_m) | (rel.tau_vertical_s < volume.tau_s)
            return horizontal & vertical
        # TCAS II: modified tau keeps a slow, close intruder alerting.
        r, r_dot = rel.d_h_m, -rel.v_x_mps
        closing = r_dot < 0
        with np.errstate(divide="ignore", invalid="ignore"):
            tau_mod = np.where(closing, (volume.dmod_m**2 - r**2) / (r * r_dot), np.inf)
        horizontal = (r <= volume.dmod_m) | (closing & (tau_mod <= volume.tau_s))
        tcoa = volume.tcoa_s if volume.tcoa_s is not None else volume.tau_s
        vertical = (abs_dv <= volume.zthr_m) | (rel.tau_vertical_s <= tcoa)
        inside = horizontal & vertical
        if volume.hmd_m is not None:
            inside &= rel.hmd_m < volume.hmd_m
        return inside

    def level(self, rel: Relative) -> np.ndarray:
        """0 none, 1 TA, 2 RA, per pair."""
        return np.where(
            self.violates(rel, self.ra), RA, np.where(self.violates(rel, self.ta), TA, NONE)
        )

    def time_to_violation(
        self, own_pos, own_vel, int_pos, int_vel, volume: Volume, step_s: float = 0.05
    ) -> np.ndarray:
        """Seconds until the straight-line projection first violates ``volume``
        (0 if it does now, NaN if not within the lookahead); bisection-refined to 1 ms."""
        times = np.arange(0.0, self.lookahead_s + step_s / 2, step_s)
        shape = np.broadcast_shapes(own_pos.shape[:-1], int_pos.shape[:-1])

        def inside(t):  # t (..., K)
            tt = t[..., None]
            return self.violates(
                relative(own_pos[..., None, :] + own_vel[..., None, :] * tt, own_vel[..., None, :],
                         int_pos[..., None, :] + int_vel[..., None, :] * tt, int_vel[..., None, :]),
                volume,
            )  # fmt: skip

        grid = inside(np.broadcast_to(times, (*shape, times.size)))
        hit = grid.any(-1)
        first = np.argmax(grid, axis=-1)
        hi = times[first]
        lo = np.maximum(hi - step_s, 0.0)
        for _ in range(6):  # 0.05 s / 2^6 < 1 ms
            mid = (lo + hi) / 2
            now = inside(mid[..., None])[..., 0]
            hi, lo = np.where(now, mid, hi), np.where(now, lo, mid)
        return np.where(hit, np.where(first == 0, 0.0, hi), np.nan)


def _paper() -> Detector:
    ra = Volume(tau_s=20.0, dmod_m=0.32 * NMI, zthr_m=570 * FT)
    # TA: the unscaled TCAS II SL4 TA values (the paper's RA values are these x 2/3).
    ta = Volume(tau_s=30.0, dmod_m=0.48 * NMI, zthr_m=850 * FT)
    return Detector("paper", "paper", ta, ra)


# TCAS II tables per sensitivity level, from DAIDALUS TCAS3D.conf (det_1 TA, det_2 RA).
_TA = {2: (20, 0.30, 850), 3: (25, 0.33, 850), 4: (30, 0.48, 850), 5: (40, 0.75, 850),
       6: (45, 1.00, 850), 7: (48, 1.30, 850), 8: (48, 1.30, 1200)}  # fmt: skip
_RA = {3: (15, 0.20, 600, 1215), 4: (20, 0.35, 600, 2126), 5: (25, 0.55, 600, 3342),
       6: (30, 0.80, 600, 4861), 7: (35, 1.10, 700, 6683), 8: (35, 1.10, 800, 6683)}  # fmt: skip


def _tcas2(level: int) -> Detector:
    tau, dmod, zthr = _TA[level]
    ta = Volume(tau, dmod * NMI, zthr * FT)
    if level in _RA:
        rtau, rdmod, rzthr, hmd = _RA[level]
        ra = Volume(rtau, rdmod * NMI, rzthr * FT, hmd_m=hmd * FT)
    else:  # SL2 is TA-only: an RA volume nobody can enter
        ra = Volume(0.0, 0.0, 0.0, hmd_m=0.0)
    return Detector(f"tcas2-sl{level}", "tcas2", ta, ra)


DETECTORS = {"paper": _paper(), **{f"tcas2-sl{k}": _tcas2(k) for k in _TA}}


def detector(name: str) -> Detector:
    if name not in DETECTORS:
        raise KeyError(f"unknown thresholds {name!r}; expected one of {sorted(DETECTORS)}")
    return DETECTORS[name]
