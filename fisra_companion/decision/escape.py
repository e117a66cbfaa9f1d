"""The FIS's vertical escape (``escape: vertical``, the default; docs/avoidance.md).

When the flown candidate's worst normalised miss is predicted under ESCAPE_BELOW
and adding the ``vertical`` baseline's climb or descent to its turn and speed is
predicted to do better, that is flown, and held until clear of conflict,
whatever sensor sees the threat. The climb or descent is flown on the desired
course and speed, without the FIS's turn, unless the turn is clearly better
(TURN_BETTER_BY). Its sense is chosen at onset and held; it reverses only toward
the pair's tie-break (``baselines.coordinated_sense``), so that two aircraft that
both avoid, without a data link, take opposite senses and do not reverse together.
``escape: none`` is the paper's FIS alone.
"""

from __future__ import annotations

import numpy as np

from fisra_companion.core import baselines
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.detection import Volume
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command
from fisra_companion.core.units import NMAC_HORIZONTAL_M
from fisra_companion.decision.threats import Situation, worst_misses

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
# Time is short when the threat reaches the NMAC cylinder's edge within this, at the
# pair's current horizontal closure [s]: then, if the escape still falls short, it
# flies at full performance (``urgent_escape``).
SHORT_S = 8.0
# ... and the command so far is predicted to miss by less than this (normalised, as
# ESCAPE_BELOW): about the NMAC cylinder, 500 ft of DMOD's 0.32 nmi (0.26).
URGENT_BELOW = 0.3
# The escape keeps the FIS's turn and speed only where they predict a worst
# normalised miss larger than the desired course's by this much: a turn away and
# back is most of an avoidance's extra path, a climb or descent little of it. On the
# 300 recorded encounters the median extra path went 6.2 % -> 1.1 % with no NMAC
# more (docs/evaluation.md, release 16).
TURN_BETTER_BY = 0.1
# In the well-clear layer a turn must buy more: 610 m of horizontal miss costs a
# long detour, 76 m of height little path (docs/avoidance.md, the well-clear layer).
WC_TURN_BETTER_BY = 0.5
TURN_AWAY_RAD = np.pi / 2  # the urgent escape's turn, from the heading flown [rad]
# With ``fis_first`` a held escape gives the command back to the FIS once the FIS's
# own command is predicted to miss by ESCAPE_BELOW and this much more (normalised):
# hysteresis, so that the command does not switch with each cycle's noise.
FIS_RETURN_BY = 0.2


def vertical_escape(sit: Situation, raw: Command, chosen: np.ndarray, held_sense: np.ndarray,
                    held_turn: np.ndarray, ra: Volume, k_h: float, floor_m: float,
                    wc_step_m: float | None = None, fis_first: bool = False,
                    give_back: bool = False) -> tuple[Command, np.ndarray, np.ndarray]:  # fmt: skip
    """The command with the escape where it applies, (N,), and each threatened
    ownship's escape sense (+1 climb, -1 descend, 0 none) and whether the escape
    keeps the FIS's turn (1, else 0), indexed like ``np.nonzero(sit.ra.any(-1))``.
    ``held_sense`` and ``held_turn`` (N,) are those held so far.

    ``wc_step_m``: the well-clear layer's resolution (``ra`` is then the well-clear
    volume), vertical first and bounded: a climb or descent that levels off this far
    from the desired height [m], on the desired course, flown wherever it is
    predicted to keep well clear; the FIS's turn is kept only where it is better by
    WC_TURN_BETTER_BY. None: the RA's escape. ``fis_first``: in the well-clear layer,
    the FIS's own command wherever it is predicted to keep well clear, as in the RA's
    escape (``WellClear.fis_first``). ``give_back``: an escape is held only until the
    FIS's own command is predicted to resolve by FIS_RETURN_BY more
    (``AvoidanceConfig.fis_first``); else until clear of conflict."""
    well_clear = wc_step_m is not None
    r = np.nonzero(sit.ra.any(-1))[0]
    c = chosen[r]
    held = held_sense[r]
    h = sit.own.h[r]
    fis = Command(raw.psi_c[r], raw.h_c[r], raw.va_c[r])
    # The escape adds a climb or descent to the desired course, or to the FIS's turn
    # and speed where they do clearly better: against an intruder that avoids too,
    # turns the two FIS commands make compatible can stay, and the vertical senses
    # are made opposite below.
    wanted = Command(fis.psi_c, sit.desired.h_c[r], fis.va_c)
    plain = Command(sit.desired.psi_c[r], sit.desired.h_c[r], sit.desired.va_c[r])
    # The RA climbs on from where it is; the well-clear layer to a height it holds.
    base_h = wanted.h_c if well_clear else h
    step = wc_step_m if well_clear else baselines.VERTICAL_STEP_M
    senses = [baselines.vertical_command(cmd, base_h, s, floor_m, step) for cmd in (wanted, plain)
              for s in (1.0, -1.0)]  # fmt: skip
    fis_miss, up, down, plain_up, plain_down = worst_misses(sit, r, [fis, *senses], ra, k_h,
                                                            floor_m)  # fmt: skip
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
                                     k_h, ra.dmod_m, ra.zthr_m, ESCAPE_TIE_M, floor_m,
                                     sit.offset[r])  # fmt: skip
    worse = np.where(held > 0, down - up, up - down) > ESCAPE_REVERSE_BY
    coordinated = baselines.coordinated_sense(own_pos, int_pos, ESCAPE_TIE_M) == -held
    flip = (held != 0) & worse & coordinated
    sense = np.where(held == 0, onset, np.where(flip, -held, held))
    vert_miss = np.where(sense > 0, up, down)
    hold = held != 0
    if give_back:
        hold &= fis_miss < ESCAPE_BELOW + FIS_RETURN_BY
    e = hold | ((fis_miss < ESCAPE_BELOW) & (vert_miss > fis_miss))
    plain_miss = np.where(sense > 0, plain_up, plain_down)
    if well_clear and not fis_first:
        e |= plain_miss >= ESCAPE_BELOW
    # Once kept, the turn is held: chosen anew each cycle, the heading commanded
    # switched between the FIS's and the desired one up to 26 times an encounter.
    better_by = WC_TURN_BETTER_BY if well_clear else TURN_BETTER_BY
    turn = (held_turn[r] > 0) | (vert_miss - plain_miss > better_by)
    vert = baselines.vertical_command(
        Command(np.where(turn, wanted.psi_c, plain.psi_c), wanted.h_c,
                np.where(turn, wanted.va_c, plain.va_c)), base_h, sense, floor_m, step)  # fmt: skip
    out = Command(raw.psi_c.copy(), raw.h_c.copy(), raw.va_c.copy())
    for f in COMMAND_FIELDS:
        getattr(out, f)[r] = np.where(e, getattr(vert, f), getattr(fis, f))
    return out, np.where(e, sense, 0.0), (e & turn).astype(float)


def time_to_nmac(own_pos, own_vel, int_pos, int_vel) -> np.ndarray:
    """Seconds until a pair (..., 3 NED) reaches the NMAC cylinder's horizontal edge
    at its current horizontal closure: 0 inside it, inf where the range opens."""
    d, v = (int_pos - own_pos)[..., :2], (int_vel - own_vel)[..., :2]
    rng = np.hypot(d[..., 0], d[..., 1])
    closure = -(d * v).sum(-1) / np.maximum(rng, 1e-9)
    gap = np.maximum(rng - NMAC_HORIZONTAL_M, 0.0)
    return np.where(gap <= 0, 0.0, np.where(closure > 0, gap / np.maximum(closure, 1e-9), np.inf))


def urgent_escape(sit: Situation, raw: Command, chosen: np.ndarray, sense: np.ndarray,
                  held_turn: np.ndarray, held_heading: np.ndarray, ra: Volume, k_h: float,
                  floor_m: float) -> tuple[Command, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """When time is short (SHORT_S) and the command so far is predicted to miss by
    little more than the NMAC volume (URGENT_BELOW): escape at full performance, a
    climb or descent at the limit (``sense`` (N,), the vertical escape's, else the
    pair's best) with a turn of TURN_AWAY_RAD from the heading flown, to whichever
    side predicts the larger worst miss. The turn and its heading are held until
    clear (``held_turn`` (N,): +1 right, -1 left, 0 none; ``held_heading`` (N,)
    [rad]), and so is the climb or descent: it becomes the vertical escape's sense.
    Returns the command (N,), and the turn, heading and escape sense per threatened
    ownship (in ``np.nonzero(sit.ra.any(-1))`` order)."""
    r_all = np.nonzero(sit.ra.any(-1))[0]
    c = chosen[r_all]
    short = time_to_nmac(sit.own_pos[r_all], sit.own.velocity_ned()[r_all], sit.int_pos[r_all, c],
                         sit.int_vel[r_all, c]) < SHORT_S  # fmt: skip
    turn_all, heading_all = np.zeros(r_all.size), held_heading[r_all].copy()
    sense_all = sense[r_all].copy()
    pick = short | (held_turn[r_all] != 0)  # only these can escape urgently: the rest is cheap
    if not pick.any():
        return raw, turn_all, heading_all, sense_all
    r, c, short = r_all[pick], c[pick], short[pick]
    own, h, held = sit.own, sit.own.h[r], held_turn[r]
    sense = sense[r]
    own_pos, int_pos, int_vel = sit.own_pos[r], sit.int_pos[r, c], sit.int_vel[r, c]
    now = Command(raw.psi_c[r], raw.h_c[r], raw.va_c[r])
    best = baselines.vertical_sense(own_pos, h, int_pos, int_vel, sit.climb_max[r], now, k_h,
                                    ra.dmod_m, ra.zthr_m, ESCAPE_TIE_M, floor_m,
                                    sit.offset[r])  # fmt: skip
    vs = np.where(sense != 0, sense, best)
    up_or_down = np.maximum(h + vs * baselines.VERTICAL_STEP_M, floor_m)
    # At full performance: no slower than the speed of the fastest climb. At cruise the
    # flight-path angle, not the climb limit, binds on the generic model (22 m/s x
    # sin 15 deg = 5.7 of its 8 m/s). On the 300 held-out recorded encounters the
    # losses a manoeuvre could have avoided went 10 -> 1 (docs/avoidance.md).
    fast = np.maximum(now.va_c, sit.climb_speed[r])
    side = [Command(own.psi[r] + s * TURN_AWAY_RAD, up_or_down, fast) for s in (1.0, -1.0)]
    right, left, now_miss = worst_misses(sit, r, [*side, now], ra, k_h, floor_m)
    turn = np.where(held != 0, held, np.where(right >= left, 1.0, -1.0))
    miss = np.where(turn > 0, right, left)
    urgent = (held != 0) | (short & (now_miss < URGENT_BELOW) & (miss > now_miss))
    heading = np.where(held != 0, held_heading[r], wrap_pi(own.psi[r] + turn * TURN_AWAY_RAD))
    out = Command(raw.psi_c.copy(), raw.h_c.copy(), raw.va_c.copy())
    out.psi_c[r] = np.where(urgent, heading, now.psi_c)
    out.h_c[r] = np.where(urgent, up_or_down, now.h_c)
    out.va_c[r] = np.where(urgent, fast, now.va_c)
    turn_all[pick], heading_all[pick] = np.where(urgent, turn, 0.0), heading
    # Held as the escape's sense: else, with none yet, the vertical escape's onset
    # (judged on the FIS's turn, not this one) could take the other sense next cycle.
    sense_all[pick] = np.where(urgent, vs, sense)
    return out, turn_all, heading_all, sense_all
