"""The FIS's vertical escape (``escape: vertical``, the default; docs/avoidance.md).

When the flown candidate's worst normalised miss is predicted under ESCAPE_BELOW
and adding the ``vertical`` baseline's climb or descent to its turn and speed is
predicted to do better, that is flown, and held until clear of conflict,
whatever sensor sees the threat. Its sense is chosen at onset and held; it
reverses only toward the pair's tie-break (``baselines.coordinated_sense``), so
that two aircraft that both avoid, without a data link, take opposite senses and
do not reverse together. ``escape: none`` is the paper's FIS alone.
"""

from __future__ import annotations

import numpy as np

from fisra_companion.core import baselines
from fisra_companion.core.detection import Volume
from fisra_companion.core.dynamics import Command
from fisra_companion.decision.threats import Situation, worst_miss

# The escape starts when the FIS's command is predicted to miss by less than the RA
# volume (DMOD, ZTHR). Since the escape keeps the FIS's turn, 0.5, 1.0 and 2.0 gave
# the same NMACs on a 500-encounter set of the mixed traffic (seed 3); with the
# escape on the desired heading (until release 5) 1.0 cost NMACs in converging ones.
ESCAPE_BELOW = 1.0
# An escape's sense is reversed when the other sense predicts a worst normalised miss
# larger by this much (and the pair's tie-break gives it that sense). Tuned on the
# same set: 0.0 gave 1 NMAC fewer than 0.1, but no margin at all lets sensor noise flip it.
ESCAPE_REVERSE_BY = 0.1
# The escape flies on measured tracks (the service's radar), so its sense tie-break
# counts heights within 15 m, and north positions within 50 m, as equal
# (baselines.coordinated_sense): the SITL's radar tracks, one aircraft's height seen
# from the other's attitude, were off by about a metre and picked the same sense.
ESCAPE_TIE_M = (15.0, 50.0)


def vertical_escape(sit: Situation, raw: Command, chosen: np.ndarray, held_sense: np.ndarray,
                    ra: Volume, k_h: float, floor_m: float) -> tuple[Command, np.ndarray]:  # fmt: skip
    """The command with the escape where it applies, (N,), and each threatened
    ownship's escape sense (+1 climb, -1 descend, 0 none), indexed like
    ``np.nonzero(sit.ra.any(-1))``. ``held_sense`` (N,) is the sense held so far."""
    r = np.nonzero(sit.ra.any(-1))[0]
    c = chosen[r]
    held = held_sense[r]
    h = sit.own.h[r]
    fis = Command(raw.psi_c[r], raw.h_c[r], raw.va_c[r])
    fis_miss = worst_miss(sit, r, fis, ra, k_h, floor_m)
    # The escape adds a climb or descent to the FIS's turn and speed: against an
    # intruder that avoids too, the turns the two FIS commands make compatible
    # stay, and the vertical senses are made opposite below.
    wanted = Command(fis.psi_c, sit.desired.h_c[r], fis.va_c)
    up, down = (
        worst_miss(sit, r, baselines.vertical_command(wanted, h, s, floor_m), ra, k_h, floor_m)
        for s in (1.0, -1.0)
    )
    # The sense is chosen at onset, against the threat, with the TCAS-like
    # coordination of the ``vertical`` baseline, and then held: chosen anew each
    # cycle, two aircraft that each see the other climb both reverse, in step, and
    # meet (seen in the SITL, where radar velocities are estimated). It reverses
    # when the other sense is clearly better against everything perceived (a new
    # threat, or an intruder that moved), but only to the sense the pair's
    # tie-break gives it: two aircraft that find themselves in the same sense
    # would otherwise both reverse, in step, again.
    own_pos, int_pos, int_vel = sit.own_pos[r], sit.int_pos[r, c], sit.int_vel[r, c]
    onset = baselines.vertical_sense(own_pos, h, int_pos, int_vel, sit.climb_max[r], wanted,
                                     k_h, ra.dmod_m, ra.zthr_m, ESCAPE_TIE_M, floor_m)  # fmt: skip
    worse = np.where(held > 0, down - up, up - down) > ESCAPE_REVERSE_BY
    coordinated = baselines.coordinated_sense(own_pos, int_pos, ESCAPE_TIE_M) == -held
    flip = (held != 0) & worse & coordinated
    sense = np.where(held == 0, onset, np.where(flip, -held, held))
    vert = baselines.vertical_command(wanted, h, sense, floor_m)
    vert_miss = np.where(sense > 0, up, down)
    e = (held != 0) | ((fis_miss < ESCAPE_BELOW) & (vert_miss > fis_miss))
    out = Command(raw.psi_c.copy(), raw.h_c.copy(), raw.va_c.copy())
    for f in ("psi_c", "h_c", "va_c"):
        getattr(out, f)[r] = np.where(e, getattr(vert, f), getattr(fis, f))
    return out, np.where(e, sense, 0.0)
