"""Well clear: ASTM F3442's small-UAS volume with DAIDALUS's modified tau (DWC).

A pair is *not* well clear when, at once,

- horizontally: the horizontal miss distance HMD <= DTHR and either the range
  r <= DTHR or, while closing, the modified tau (DTHR^2 - r^2) / (r r_dot) <= TTHR;
- vertically: |dz| <= ZTHR (time to co-altitude TCOA = 0, as F3442's volume).

This is DAIDALUS's ``WCV_TAUMOD`` with F3442's thresholds (2000 ft, 250 ft). Along
straight lines both parts are intervals of time, solved here in closed form, so
the time to a loss of well clear costs a few array operations per pair, not a
search (``Detector.time_to_violation``), and serves the 10 Hz decision of
thousands of aircraft in fast time.

The alert levels follow DO-365's shape, scaled to small UAS: *preventive* where a
loss of a vertically larger volume (``preventive_zthr_m``) is predicted within the
alerting time, *corrective* where a loss of well clear itself is. Only the
corrective alert manoeuvres (``decision``); the RA (``core.detection``) is the
warning, where collision avoidance takes over.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core.detection import Volume
from fisra_companion.core.units import FT

NONE, PREVENTIVE, CORRECTIVE = 0, 1, 2
# ASTM F3442's small-UAS well clear, the "hockey puck" [m]: what the layer keeps, and
# what ``fasttime.metrics`` counts a loss of.
F3442_HORIZONTAL_M = 2000 * FT
F3442_VERTICAL_M = 250 * FT
LEVEL_NAMES = ("none", "preventive", "corrective")


@dataclass(frozen=True)
class WellClear:
    """The well-clear layer's thresholds (SI; docs/config.md ``well_clear``)."""

    enabled: bool = True
    dthr_m: float = F3442_HORIZONTAL_M
    zthr_m: float = F3442_VERTICAL_M  # the vertical margin the layer aims for
    tthr_s: float = 15.0  # modified tau threshold, DAIDALUS DWC's TTHR
    preventive_zthr_m: float = 450 * FT  # the preventive alert's vertical threshold
    alert_s: float = 55.0  # alerting time of both alerts (DO-365's 55 s)
    # The corrective resolution's climb or descent levels off this far from the
    # desired height [m]: 2 x ZTHR, enough for the margin without the RA's
    # unbounded climb.
    step_m: float = 500 * FT
    # Whether the FIS's own command flies wherever it is predicted to keep well clear,
    # the bounded step only where it is not (as the RA's escape); False: the step
    # wherever it keeps well clear, the FIS's turn only where clearly better.
    fis_first: bool = False
    # A resolution starts once the layer has asked for one in M of the last N decision
    # cycles (DAIDALUS's M-of-N alerting); once started, it holds as before. A
    # corrective alert at its 55 s edge flickers for a cycle with the traffic's noise.
    onset_m: int = 3
    onset_n: int = 5

    @property
    def volume(self) -> Volume:
        """The volume the corrective resolution is judged against (as the RA's)."""
        return Volume(tau_s=self.tthr_s, dmod_m=self.dthr_m, zthr_m=self.zthr_m)


def time_to_loss(own_pos, own_vel, int_pos, int_vel, dthr_m: float, zthr_m: float,
                 tthr_s: float, from_s=0.0) -> np.ndarray:  # fmt: skip
    """Seconds until the straight-line projection of a pair first loses well clear,
    counting from ``from_s`` on (0: not well clear now; inf: never). ``from_s``
    broadcasts against the pairs: a turn hypothesis's line is fictitious before its
    turn ends (``core.turns.column_times``). Broadcasts (..., 3) NED arrays [m, m/s]."""
    s, v = np.asarray(int_pos) - own_pos, np.asarray(int_vel) - own_vel
    sn, se, sd = np.moveaxis(s, -1, 0)
    vn, ve, vd = np.moveaxis(v, -1, 0)
    a = vn * vn + ve * ve
    sv = sn * vn + se * ve
    ss = sn * sn + se * se
    moving = a > 1e-9
    safe_a = np.where(moving, a, 1.0)
    # Horizontal: the range disk [t_d1, t_d2] is entered iff HMD <= DTHR; the modified
    # tau's set before the CPA is the quadratic r^2 + TTHR r r_dot - DTHR^2 <= 0.
    disc_d = sv * sv - a * (ss - dthr_m**2)
    hmd_ok = moving & (disc_d >= 0)
    root_d = np.sqrt(np.maximum(disc_d, 0.0))
    t_d1, t_d2 = (-sv - root_d) / safe_a, (-sv + root_d) / safe_a
    b = 2 * sv + tthr_s * a
    disc_q = b * b - 4 * a * (ss + tthr_s * sv - dthr_m**2)
    t_q1 = (-b - np.sqrt(np.maximum(disc_q, 0.0))) / (2 * safe_a)
    h_in = np.where(disc_q >= 0, np.minimum(t_q1, t_d1), t_d1)
    still = ss <= dthr_m**2  # no horizontal motion: the range holds
    h_in = np.where(hmd_ok, h_in, np.where(~moving & still, -np.inf, np.inf))
    h_out = np.where(hmd_ok, t_d2, np.where(~moving & still, np.inf, -np.inf))
    # Vertical (TCOA = 0): |dz + vz t| <= ZTHR.
    level = np.abs(vd) < 1e-9
    safe_vd = np.where(level, 1.0, vd)
    t_v1, t_v2 = (-zthr_m - sd) / safe_vd, (zthr_m - sd) / safe_vd
    inside_v = np.abs(sd) <= zthr_m
    v_in = np.where(level, np.where(inside_v, -np.inf, np.inf), np.minimum(t_v1, t_v2))
    v_out = np.where(level, np.where(inside_v, np.inf, -np.inf), np.maximum(t_v1, t_v2))
    start = np.maximum(np.maximum(h_in, v_in), from_s)
    end = np.minimum(h_out, v_out)
    return np.where(start <= end, start, np.inf)


def level(own_pos, own_vel, int_pos, int_vel, wc: WellClear, from_s=0.0) -> np.ndarray:
    """(...) int alert level per pair, NONE / PREVENTIVE / CORRECTIVE: a loss of the
    volume predicted within ``wc.alert_s`` on the straight line, from ``from_s`` on
    (``time_to_loss``). Broadcasts (..., 3) NED [m, m/s]."""
    args = (own_pos, own_vel, int_pos, int_vel, wc.dthr_m)
    corrective = time_to_loss(*args, wc.zthr_m, wc.tthr_s, from_s) <= wc.alert_s
    preventive = time_to_loss(*args, wc.preventive_zthr_m, wc.tthr_s, from_s) <= wc.alert_s
    return np.where(corrective, CORRECTIVE, np.where(preventive, PREVENTIVE, NONE))
