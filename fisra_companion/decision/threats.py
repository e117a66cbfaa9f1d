"""Which perceived intruders are threats, and, for an ownship with several,
which candidate command to fly (docs/avoidance.md, multi-threat logic).

1. every perceived intruder is checked; those at RA level are threats, until
   they are *resolved* (``resolved``);
2. the FIS (or a baseline) gives one candidate command per threat
   (``decision.candidates``);
3. each candidate's straight-line CPA is predicted against *all* perceived
   intruders; the candidate whose worst normalised miss max(HMD/DMOD, VMD/ZTHR)
   is largest is flown (``choose``). ``multi_threat: nearest`` keeps the paper's
   choice, the nearest threat, for comparison.

Nothing here assumes that an intruder will manoeuvre: every prediction holds
its velocity (as DAIDALUS, ACAS Xu's uncoordinated mode and AP_Avoidance do).
The paper's thresholds alone would hold an RA while the range stays under DMOD,
even with the intruder moving away; ``resolved`` ends it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core.detection import RA, TA, Volume
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command, Limits, State
from fisra_companion.core.geometry import Relative
from fisra_companion.core.resolution import (
    climb_speed,
    command_miss,
    flyable_climb,
    predicted_miss,
)
from fisra_companion.core.units import NMAC_HORIZONTAL_M


@dataclass(frozen=True)
class Situation:
    """What one decision cycle knows, for the resolution helpers. Shapes: (N,) per
    ownship, (N, K) per ownship-intruder pair, (..., 3) NED vectors [m, m/s]."""

    own: State
    own_pos: np.ndarray
    rel: Relative
    ra: np.ndarray
    seen: np.ndarray
    desired: Command
    dh_target_m: np.ndarray
    limits: Limits
    int_pos: np.ndarray
    int_vel: np.ndarray
    fis_lane: np.ndarray | None
    # Ground speed minus airspeed of the frame the decision reasons in [m/s]: 0 in
    # the air's (calm), the wind's along-track part over the ground (core.wind).
    ground_offset: np.ndarray | float = 0.0

    @property
    def climb_max(self) -> np.ndarray:
        """(N,) the climb rate [m/s] each ownship can hold at its airspeed
        (``flyable_climb``), what every prediction of its commands climbs at."""
        air = self.own.v_a - self.offset
        return np.broadcast_to(flyable_climb(air, self.limits), self.own.p_n.shape)

    @property
    def climb_speed(self) -> np.ndarray:
        """(N,) the airspeed command [m/s, in the decision's frame] at which each
        ownship climbs or descends fastest without slowing down (``climb_speed``)."""
        best = climb_speed(self.own.v_a, self.limits, self.offset)
        return np.broadcast_to(best, self.own.p_n.shape)

    @property
    def offset(self) -> np.ndarray:
        """(N,) ground speed minus airspeed of the decision's frame [m/s] (0 calm)."""
        return np.broadcast_to(np.asarray(self.ground_offset), self.own.p_n.shape)


def threat_pairs(level, avoiding, equipped, own_pos, desired_vel, dz_m, int_pos, int_vel,
                 ra: Volume) -> np.ndarray:  # fmt: skip
    """(N, K) bool: the pairs that need a resolution this cycle. ``level`` (N, K) is
    the detector's alert level, ``avoiding`` (N,) whether each ownship already
    avoids, ``equipped`` (N,) whether it may; ``desired_vel`` (N, 3) and ``dz_m``
    (N,) the desired command's velocity and the height at which its climb levels off.

    An RA holds until its threat is resolved, even when the pair leaves the RA
    volume first (a vertical escape that takes it beyond ZTHR), as long as the pair
    is still at TA level: returning to the desired course would bring it back."""
    alert = (level == RA) | (avoiding[:, None] & (level >= TA))
    pairs = alert & equipped[:, None]
    r, c = np.nonzero(pairs)  # only the alerting pairs need the prediction
    pairs[r, c] = ~resolved(own_pos[r], desired_vel[r], int_pos[r, c], int_vel[r, c], ra, dz_m[r])
    return pairs


def resolved(own_pos, own_vel, int_pos, int_vel, ra: Volume, dz_max_m=None,
             radius_m: float = NMAC_HORIZONTAL_M) -> np.ndarray:  # fmt: skip
    """True where a pair needs no resolution: with the ownship on ``own_vel`` (the
    desired command's velocity, its climb levelling off after ``dz_max_m``) and the
    intruder holding its own, the straight-line miss is at least the RA volume, or
    the pair diverges horizontally from beyond ``radius_m``, the horizontal size of
    what is to be kept clear (straight lines can then only open the range): the NMAC
    cylinder's for the RA, the well clear's DTHR for its layer. Broadcasts (..., 3)
    NED arrays [m, m/s]."""
    miss = predicted_miss(own_pos, own_vel, int_pos, int_vel, ra.dmod_m, ra.zthr_m, dz_max_m)
    d, v = int_pos - own_pos, int_vel - own_vel
    opening = (d[..., :2] * v[..., :2]).sum(-1) > 0
    return (miss >= 1.0) | (opening & (np.hypot(d[..., 0], d[..., 1]) > radius_m))


def worst_miss(
    sit: Situation, r, cmd: Command, ra: Volume, k_h: float, floor_m: float
) -> np.ndarray:
    """(C,) worst normalised straight-line miss of candidate commands of ownships
    ``r`` (C,) against everything each of them perceives: (C, K), never (K, K).
    Each flies the command as the decision will send it: its climb or descent
    levels off at the commanded height, never below ``floor_m``, so that neither a
    small W_v step nor a descent into the floor is credited with an endless climb."""
    lim = sit.limits
    r = np.asarray(r)
    # Only the pairs perceived: most columns are not (the ownship itself, ghosts of
    # intruders that do not turn), and the prediction is the decision's main cost.
    c, k = np.nonzero(sit.seen[r])
    own = r[c]
    per = lambda x: np.broadcast_to(np.asarray(x), sit.own.p_n.shape)[own]  # noqa: E731
    cmd = Command(np.asarray(cmd.psi_c)[c], np.maximum(cmd.h_c, floor_m)[c],
                  np.clip(np.asarray(cmd.va_c)[c], per(lim.v_min_mps), per(lim.v_max_mps)))  # fmt: skip
    miss = command_miss(sit.own_pos[own], sit.own.h[own], cmd, sit.int_pos[own, k], sit.int_vel[own, k],
                        k_h, sit.climb_max[own], ra.dmod_m, ra.zthr_m,
                        sit.offset[own])  # fmt: skip
    out = np.full(r.shape, np.inf)
    if c.size:  # the least per candidate: pairs come row by row (np.nonzero's order)
        first = np.flatnonzero(np.r_[True, c[1:] != c[:-1]])
        out[c[first]] = np.minimum.reduceat(miss, first)
    return out


def worst_misses(sit: Situation, r, cmds: list[Command], ra: Volume, k_h: float,
                 floor_m: float) -> list[np.ndarray]:  # fmt: skip
    """``worst_miss`` of several candidates per ownship ``r`` (C,), ``cmds`` each (C,),
    in one pass: the per-call cost, not the arithmetic, is what counts at these sizes."""
    both = Command(*(np.concatenate([np.broadcast_to(getattr(c, f), np.shape(r)) for c in cmds])
                     for f in COMMAND_FIELDS))  # fmt: skip
    miss = worst_miss(sit, np.tile(r, len(cmds)), both, ra, k_h, floor_m)
    return np.split(miss, len(cmds))


def choose(sit: Situation, cand: Command, multi_threat: str, ra: Volume, k_h: float,
           floor_m: float) -> tuple[Command, np.ndarray]:  # fmt: skip
    """The command to fly per ownship, (N,), and the threat it answers, (N,) (the
    first RA pair where none is threatened). ``cand`` holds one candidate per RA
    pair, in ``np.nonzero(sit.ra)`` order; an ownship without a threat keeps its
    desired command."""
    rel, pairs, desired = sit.rel, sit.ra, sit.desired
    n, k = pairs.shape
    rows, cols = np.nonzero(pairs)
    # Candidate commands per ownship, (N, K); non-threats cannot be chosen.
    cand_psi, cand_h, cand_v = (np.zeros((n, k)) for _ in range(3))
    cand_psi[rows, cols], cand_h[rows, cols], cand_v[rows, cols] = cand.psi_c, cand.h_c, cand.va_c
    if multi_threat == "nearest":
        slant = np.where(pairs, np.hypot(rel.d_h_m, rel.d_v_m), np.inf)
        chosen = np.argmin(slant, axis=-1)
    else:
        # The first threat unless an ownship has several: then the candidate with the
        # largest worst-case predicted miss against everything it sees.
        chosen = np.argmax(pairs, axis=-1)
        multi = np.nonzero(pairs.sum(-1) > 1)[0]
        if multi.size:
            # Only the candidates (C of them) against every intruder: (C, K), never (K, K).
            mr, mc = np.nonzero(pairs[multi])
            r = multi[mr]
            cand_cmd = Command(cand_psi[r, mc], cand_h[r, mc], cand_v[r, mc])
            score = np.full((multi.size, k), -np.inf)
            score[mr, mc] = worst_miss(sit, r, cand_cmd, ra, k_h, floor_m)
            chosen[multi] = np.argmax(score, axis=-1)
    threatened = pairs.any(-1)
    lane = np.arange(n)
    raw = Command(
        psi_c=np.where(threatened, cand_psi[lane, chosen], desired.psi_c),
        h_c=np.where(threatened, cand_h[lane, chosen], desired.h_c),
        va_c=np.where(threatened, cand_v[lane, chosen], desired.va_c),
    )
    return raw, chosen
