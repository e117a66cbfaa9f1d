"""The avoidance decision: detection -> threat handling -> FIS -> command, with
the state that makes it a controller (when each aircraft avoids, command
smoothing, clear-of-conflict hysteresis).

One class serves the fast-time simulator (N = encounters x aircraft
ownships, K = aircraft intruders each) and the companion service (N = 1
ownship, K = tracked intruders). Everything inside is array code.

Threat handling for several intruders (docs/avoidance.md):

1. every perceived intruder is checked; those at RA level are threats;
2. the FIS is evaluated per threat, giving one candidate command each;
3. each candidate's straight-line CPA is predicted against *all* perceived
   intruders; the candidate whose worst normalised miss
   max(HMD/DMOD, VMD/ZTHR) is largest is flown.
With one threat this is the paper's logic exactly. ``multi_threat:
nearest`` keeps the paper's choice (the nearest threat) for comparison.

4. ``escape: vertical`` (the default) adds a vertical escape to the FIS: when
   the flown candidate's worst normalised miss is predicted under ESCAPE_BELOW
   and adding the ``vertical`` baseline's climb or descent to its turn and speed
   is predicted to do better, that is flown, and held until clear of conflict,
   whatever sensor sees the threat. Its sense is chosen at onset and held; it
   reverses only toward the pair's tie-break (``baselines.coordinated_sense``),
   so that two aircraft that both avoid, without a data link, take opposite
   senses and do not reverse together. ``escape: none`` is the paper's FIS alone.

Nothing here assumes that an intruder will manoeuvre: an ADS-B track says
only where it is. Every prediction holds the intruder's velocity (as DAIDALUS,
ACAS Xu's uncoordinated mode and AP_Avoidance do), and a pair stops being a
threat once it is *resolved* (``resolved``): flying the desired command it is
predicted to miss by the RA volume, or it diverges horizontally clear of the
NMAC cylinder. The paper's thresholds alone would hold an RA while the range
stays under DMOD, even with the intruder moving away.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fisra_companion.core import baselines
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.detection import RA, TA, Volume, detector
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.core.geometry import Relative, relative
from fisra_companion.core.resolution import (
    ca_command,
    command_miss,
    command_velocity,
    fis_inputs,
    predicted_miss,
)
from fisra_companion.core.sensing import AdsbConfig, RadarConfig
from fisra_companion.core.units import NMAC_HORIZONTAL_M
from fisra_companion.fis import FIS

# The escape starts when the FIS's command is predicted to miss by less than the RA
# volume (DMOD, ZTHR). Since the escape keeps the FIS's turn, 0.5, 1.0 and 2.0 gave
# the same NMACs on a 500-encounter set of the mixed traffic (seed 3); with the
# escape on the desired heading (until release 5) 1.0 cost NMACs in converging ones.
ESCAPE_BELOW = 1.0
ESCAPES = ("vertical", "none")
# An escape's sense is reversed when the other sense predicts a worst normalised miss
# larger by this much (and the pair's tie-break gives it that sense). Tuned on the
# same set: 0.0 gave 1 NMAC fewer than 0.1, but no margin at all lets sensor noise flip it.
ESCAPE_REVERSE_BY = 0.1
# The escape flies on measured tracks (the service's radar), so its sense tie-break
# counts heights within 15 m, and north positions within 50 m, as equal
# (baselines.coordinated_sense): the SITL's radar tracks, one aircraft's height seen
# from the other's attitude, were off by about a metre and picked the same sense.
ESCAPE_TIE_M = (15.0, 50.0)


@dataclass(frozen=True)
class AvoidanceConfig:
    """Decision parameters. Times in seconds, distances in metres."""

    thresholds: str = "paper"  # a name of fisra_companion.core.detection.DETECTORS
    decision_period_s: float = 0.1  # 10 Hz decision cycle
    clear_s: float = 3.0  # RA-free time before clear of conflict (hysteresis)
    smoothing_s: float = 1.0  # first-order time constant of the command filter
    min_alt_m: float = 30.0  # never command below this height
    # A track not updated for this long is forgotten; until then it is extrapolated
    # (the service's traffic table, and the simulated sensors, alike).
    track_timeout_s: float = 5.0
    multi_threat: str = "best-miss"  # best-miss | nearest
    escape: str = "vertical"  # vertical | none: the FIS's vertical escape (step 4 above)
    logic: str = (
        "fis"  # fis | vertical | perpendicular | geometric (fisra_companion.core.baselines)
    )
    radar: RadarConfig = field(default_factory=RadarConfig)
    adsb: AdsbConfig = field(default_factory=AdsbConfig)


@dataclass
class Decision:
    command: Command  # what to fly, (N,)
    avoiding: np.ndarray  # (N,) bool
    level: np.ndarray  # (N, K) alert level per intruder
    threat: np.ndarray  # (N,) index of the threat whose command is flown, -1 none


@dataclass(frozen=True)
class _Situation:
    """What one decision cycle knows, for the resolution helpers. Shapes: (N,) per
    ownship, (N, K) per ownship-intruder pair, (..., 3) NED vectors."""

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

    @property
    def climb_max(self) -> np.ndarray:
        """(N,) climb-rate limit [m/s]."""
        return np.broadcast_to(np.asarray(self.limits.climb_max_mps), self.own.p_n.shape)


class Avoidance:
    """Stateful decision logic for N ownships. ``fis`` may carry per-lane
    parameters broadcasting against (N,) (the GA's population)."""

    def __init__(
        self, fis: FIS, n: int, cfg: AvoidanceConfig = AvoidanceConfig(), gains: Gains = Gains()
    ):
        self.fis = fis
        self.cfg = cfg
        self.gains = gains
        self.detector = detector(cfg.thresholds)
        self.avoiding = np.zeros(n, bool)
        self.clear_timer = np.zeros(n)
        self.alerted = np.zeros(n, bool)
        # The vertical escape: +1 climb, -1 descend, chosen at onset and held; 0 not escaping.
        self.escape_sense = np.zeros(n)
        self.filtered = Command(np.zeros(n), np.zeros(n), np.zeros(n))
        self.lane = np.arange(n)

    def decide(
        self,
        own: State,
        desired: Command,
        dh_target_m: np.ndarray,
        limits: Limits,
        equipped: np.ndarray,
        int_pos: np.ndarray,
        int_vel: np.ndarray,
        seen: np.ndarray,
        fis_lane: np.ndarray | None = None,
    ) -> Decision:
        """One decision cycle. Shapes: own fields (N,), intruders (N, K, 3), seen (N, K).
        ``fis_lane`` (N,) maps each ownship to its parameter lane when the FIS has
        per-lane parameters of shape (L,)."""
        own_pos = np.stack([own.p_n, own.p_e, own.p_d], -1)
        own_vel = own.velocity_ned()
        rel = relative(own_pos[:, None], own_vel[:, None], int_pos, int_vel)  # (N, K)
        level = np.where(seen, self.detector.level(rel), 0)
        desired_vel = command_velocity(
            desired, own.h, self.gains.k_h, np.broadcast_to(limits.climb_max_mps, own.h.shape)
        )
        # An RA holds until its threat is resolved, even when the pair leaves the RA
        # volume first (a vertical escape that takes it beyond ZTHR), as long as the
        # pair is still at TA level: returning to the desired course would bring it back.
        alert = (level == RA) | (self.avoiding[:, None] & (level >= TA))
        ra = alert & equipped[:, None]
        r, c = np.nonzero(ra)  # only the alerting pairs need the prediction
        dz = np.abs(desired.h_c - own.h)[r]  # the desired climb levels off there
        ra[r, c] = ~resolved(own_pos[r], desired_vel[r], int_pos[r, c], int_vel[r, c],
                             self.detector.ra, dz)  # fmt: skip
        threatened = ra.any(-1)
        self.alerted |= threatened

        chosen = np.full(own.p_n.shape, -1)
        raw = desired
        if threatened.any():
            sit = _Situation(
                own,
                own_pos,
                rel,
                ra,
                seen,
                desired,
                dh_target_m,
                limits,
                int_pos,
                int_vel,
                fis_lane,
            )
            raw, chosen = self._resolve(sit)

        onset = threatened & ~self.avoiding
        self.clear_timer = np.where(threatened, 0.0, self.clear_timer + self.cfg.decision_period_s)
        self.avoiding = (self.avoiding | threatened) & (self.clear_timer < self.cfg.clear_s)
        self.escape_sense = np.where(self.avoiding, self.escape_sense, 0.0)
        # Smooth the command; on onset the filter starts from the follower's command.
        a = self.cfg.decision_period_s / (self.cfg.smoothing_s + self.cfg.decision_period_s)
        start = lambda f, d: np.where(onset, d, f)  # noqa: E731
        f_psi, f_h, f_v = (
            start(getattr(self.filtered, n), getattr(desired, n)) for n in ("psi_c", "h_c", "va_c")
        )
        active = threatened  # between threats (clearing) the last command is held
        self.filtered = Command(
            psi_c=np.where(active, wrap_pi(f_psi + a * wrap_pi(raw.psi_c - f_psi)), f_psi),
            h_c=np.where(active, f_h + a * (raw.h_c - f_h), f_h),
            va_c=np.where(active, f_v + a * (raw.va_c - f_v), f_v),
        )
        out = Command(
            psi_c=np.where(self.avoiding, self.filtered.psi_c, desired.psi_c),
            h_c=np.where(
                self.avoiding, np.maximum(self.filtered.h_c, self.cfg.min_alt_m), desired.h_c
            ),
            va_c=np.clip(
                np.where(self.avoiding, self.filtered.va_c, desired.va_c),
                limits.v_min_mps,
                limits.v_max_mps,
            ),
        )
        return Decision(out, self.avoiding.copy(), level, chosen)

    def _candidates(self, sit: _Situation, rows, cols, logic: str) -> Command:
        """One candidate command per RA pair (rows, cols), from the FIS or a baseline."""
        own = sit.own
        if logic == "fis":
            rel = sit.rel
            pair_rel = type(rel)(
                **{f: getattr(rel, f)[rows, cols] for f in rel.__dataclass_fields__}
            )
            int_vel = sit.int_vel[rows, cols]
            inputs = fis_inputs(
                pair_rel, own.psi[rows], int_vel, sit.desired.psi_c[rows], sit.dh_target_m[rows]
            )
            fis = self.fis if sit.fis_lane is None else self.fis.take_lanes(sit.fis_lane[rows])
            return ca_command(pair_rel, own.psi[rows], own.h[rows], int_vel, fis.evaluate(inputs))
        baseline = getattr(baselines, logic)
        d = sit.desired
        wanted = Command(d.psi_c[rows], d.h_c[rows], d.va_c[rows])
        vol = self.detector.ra
        return baseline(sit.own_pos[rows], own.psi[rows], own.h[rows], own.v_a[rows], sit.int_pos[rows, cols],
                        sit.int_vel[rows, cols], sit.climb_max[rows], wanted, self.gains.k_h, vol.dmod_m,
                        vol.zthr_m, floor_m=self.cfg.min_alt_m)  # fmt: skip

    def _geometric(self, sit: _Situation):
        own, ra = sit.own, sit.ra
        threatened = ra.any(-1)
        rows = np.nonzero(threatened)[0]
        vol = self.detector.ra
        cmd = baselines.geometric(sit.own_pos[rows], sit.desired.psi_c[rows], own.h[rows], own.v_a[rows], sit.int_pos[rows],
                                  sit.int_vel[rows], sit.seen[rows], sit.climb_max[rows], self.gains.k_h,
                                  vol.dmod_m, vol.zthr_m, self.cfg.min_alt_m)  # fmt: skip
        d = sit.desired
        out = Command(d.psi_c.copy(), d.h_c.copy(), d.va_c.copy())
        out.psi_c[rows], out.h_c[rows], out.va_c[rows] = cmd.psi_c, cmd.h_c, cmd.va_c
        return out, np.where(threatened, np.argmax(ra, axis=-1), -1)

    def _resolve(self, sit: _Situation):
        if self.cfg.logic == "geometric":
            return self._geometric(sit)
        rel, ra, desired = sit.rel, sit.ra, sit.desired
        n, k = ra.shape
        rows, cols = np.nonzero(ra)
        cand = self._candidates(sit, rows, cols, self.cfg.logic)
        # Candidate commands per ownship, (N, K); non-threats cannot be chosen.
        cand_psi, cand_h, cand_v = (np.zeros((n, k)) for _ in range(3))
        cand_psi[rows, cols], cand_h[rows, cols], cand_v[rows, cols] = (
            cand.psi_c,
            cand.h_c,
            cand.va_c,
        )
        if self.cfg.multi_threat == "nearest":
            slant = np.where(ra, np.hypot(rel.d_h_m, rel.d_v_m), np.inf)
            chosen = np.argmin(slant, axis=-1)
        else:
            # The first threat unless an ownship has several: then the candidate with the
            # largest worst-case predicted miss against everything it sees.
            chosen = np.argmax(ra, axis=-1)
            multi = np.nonzero(ra.sum(-1) > 1)[0]
            if multi.size:
                # Only the candidates (C of them) against every intruder: (C, K), never (K, K).
                mr, mc = np.nonzero(ra[multi])
                r = multi[mr]
                cand_cmd = Command(cand_psi[r, mc], cand_h[r, mc], cand_v[r, mc])
                score = np.full((multi.size, k), -np.inf)
                score[mr, mc] = self._worst_miss(sit, r, cand_cmd)
                chosen[multi] = np.argmax(score, axis=-1)
        threatened = ra.any(-1)
        lane = self.lane
        raw = Command(
            psi_c=np.where(threatened, cand_psi[lane, chosen], desired.psi_c),
            h_c=np.where(threatened, cand_h[lane, chosen], desired.h_c),
            va_c=np.where(threatened, cand_v[lane, chosen], desired.va_c),
        )
        if self.cfg.escape == "vertical" and self.cfg.logic == "fis":
            raw = self._escape(sit, raw, chosen)
        return raw, np.where(threatened, chosen, -1)

    def _worst_miss(self, sit: _Situation, r, cmd: Command) -> np.ndarray:
        """(C,) worst normalised straight-line miss of candidate commands of ownships
        ``r`` (C,) against everything each of them perceives: (C, K), never (K, K).
        Each flies the command as ``decide`` will send it: its climb or descent levels
        off at the commanded height, never below ``min_alt_m``, so that neither a small
        W_v step nor a descent into the floor is credited with an endless climb."""
        lim = sit.limits
        per = lambda x: np.broadcast_to(np.asarray(x), sit.own.p_n.shape)[r]  # noqa: E731
        col = lambda x: np.asarray(x)[:, None]  # noqa: E731  (C,) against (C, K)
        cmd = Command(col(cmd.psi_c), col(np.maximum(cmd.h_c, self.cfg.min_alt_m)),
                      col(np.clip(cmd.va_c, per(lim.v_min_mps), per(lim.v_max_mps))))  # fmt: skip
        vol = self.detector.ra
        miss = command_miss(sit.own_pos[r, None], col(sit.own.h[r]), cmd, sit.int_pos[r], sit.int_vel[r],
                            self.gains.k_h, col(per(lim.climb_max_mps)), vol.dmod_m, vol.zthr_m)  # fmt: skip
        return np.where(sit.seen[r], miss, np.inf).min(-1)

    def _escape(self, sit: _Situation, raw: Command, chosen: np.ndarray) -> Command:
        """Step 4 of the module docstring: the vertical escape, per threatened ownship."""
        r = np.nonzero(sit.ra.any(-1))[0]
        c = chosen[r]
        held = self.escape_sense[r]
        h = sit.own.h[r]
        fis = Command(raw.psi_c[r], raw.h_c[r], raw.va_c[r])
        fis_miss = self._worst_miss(sit, r, fis)
        # The escape adds a climb or descent to the FIS's turn and speed: against an
        # intruder that avoids too, the turns the two FIS commands make compatible
        # stay, and the vertical senses are made opposite below.
        wanted = Command(fis.psi_c, sit.desired.h_c[r], fis.va_c)
        floor = self.cfg.min_alt_m
        up, down = (
            self._worst_miss(sit, r, baselines.vertical_command(wanted, h, s, floor))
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
        vol = self.detector.ra
        onset = baselines.vertical_sense(own_pos, h, int_pos, int_vel, sit.climb_max[r], wanted,
                                         self.gains.k_h, vol.dmod_m, vol.zthr_m, ESCAPE_TIE_M, floor)  # fmt: skip
        worse = np.where(held > 0, down - up, up - down) > ESCAPE_REVERSE_BY
        coordinated = baselines.coordinated_sense(own_pos, int_pos, ESCAPE_TIE_M) == -held
        flip = (held != 0) & worse & coordinated
        sense = np.where(held == 0, onset, np.where(flip, -held, held))
        vert = baselines.vertical_command(wanted, h, sense, floor)
        vert_miss = np.where(sense > 0, up, down)
        e = (held != 0) | ((fis_miss < ESCAPE_BELOW) & (vert_miss > fis_miss))
        self.escape_sense[r] = np.where(e, sense, 0.0)
        out = Command(raw.psi_c.copy(), raw.h_c.copy(), raw.va_c.copy())
        for f in ("psi_c", "h_c", "va_c"):
            getattr(out, f)[r] = np.where(e, getattr(vert, f), getattr(fis, f))
        return out


def resolved(own_pos, own_vel, int_pos, int_vel, ra: Volume, dz_max_m=None) -> np.ndarray:
    """True where a pair needs no resolution: with the ownship on ``own_vel`` (the
    desired command's velocity, its climb levelling off after ``dz_max_m``) and the
    intruder holding its own, the straight-line miss is at least the RA volume, or
    the pair diverges horizontally from beyond the NMAC cylinder's radius (straight
    lines can then only open the range). Broadcasts (..., 3) NED arrays [m, m/s]."""
    miss = predicted_miss(own_pos, own_vel, int_pos, int_vel, ra.dmod_m, ra.zthr_m, dz_max_m)
    d, v = int_pos - own_pos, int_vel - own_vel
    opening = (d[..., :2] * v[..., :2]).sum(-1) > 0
    return (miss >= 1.0) | (opening & (np.hypot(d[..., 0], d[..., 1]) > NMAC_HORIZONTAL_M))
