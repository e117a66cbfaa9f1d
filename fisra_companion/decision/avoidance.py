"""The avoidance decision: detection -> threats -> FIS or baseline -> vertical
escape -> the resolution's state -> command.

One class serves the fast-time simulator (N = the aircraft that avoid, of
all encounters of a batch; K = aircraft intruders each) and the companion
service (N = 1 ownship, K = tracked intruders). Everything inside is array
code; each step lives in its own module:

- ``threats``: which pairs are threats, and which candidate an ownship with
  several flies (the multi-threat logic);
- ``candidates``: one command per threat, from the FIS or a baseline;
- ``escape``: the FIS's vertical escape when its command falls short, and the urgent
  escape at full performance when time is short too;
- ``state``: when each ownship avoids, hysteresis and command smoothing.

With one threat and ``escape: none`` this is the paper's logic exactly.
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass, replace

import numpy as np

from fisra_companion.core import turns, wellclear
from fisra_companion.core.detection import Volume, detector
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command, Gains, Limits, State
from fisra_companion.core.geometry import relative
from fisra_companion.core.resolution import command_velocity, flyable_climb
from fisra_companion.core.wind import ground_frame
from fisra_companion.decision.candidates import baseline_candidates, fis_candidates, geometric
from fisra_companion.decision.config import AvoidanceConfig, Decision
from fisra_companion.decision.escape import urgent_escape, vertical_escape
from fisra_companion.decision.state import ResolutionState
from fisra_companion.decision.threats import Situation, choose, resolved, threat_pairs
from fisra_companion.fis import FIS

# A well-clear resolution holds while returning would lose well clear within the
# alerting time and this much more [s]: hysteresis, as DAIDALUS's alerting has. The
# prediction moves by a tenth of a second a cycle with speed and track noise, and
# at the alerting time's edge the resolution started and stopped with it.
HOLD_MARGIN_S = 5.0
# Within this of a clear of conflict an RA starts on M of N detections
# (``AvoidanceConfig.ra_onset_m``) [s]; elsewhere on the first. The straight-line
# prediction flickers with the traffic's noise, and one unresolved cycle just after
# a clear started a 3 s RA: 79 of 137 gaps between two resolutions of one aircraft
# on the held-out split were under 10 s.
REALERT_S = 10.0


class Avoidance:
    """Stateful decision logic for N ownships. ``fis`` may carry per-lane
    parameters broadcasting against (N,) (the GA's population)."""

    def __init__(self, fis: FIS, n: int, cfg: AvoidanceConfig = AvoidanceConfig(),
                 gains: Gains = Gains(), share_rows: bool = False):  # fmt: skip
        """``share_rows``: decide once for ownships whose inputs and state are
        identical, byte for byte (``fisra sweep`` flies one encounter with several
        radars in one batch, and their flights are one until the views differ)."""
        self.fis = fis
        self.share_rows = share_rows
        self.cfg = cfg
        self.gains = gains
        self.detector = detector(cfg.thresholds)
        self.state = ResolutionState(
            n, cfg.decision_period_s, cfg.clear_s, cfg.smoothing_s, cfg.min_alt_m
        )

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
        int_rate: np.ndarray | None = None,
        ground_vel: np.ndarray | None = None,
    ) -> Decision:
        """One decision cycle. Shapes: own fields (N,), intruders (N, K, 3), seen (N, K).
        ``fis_lane`` (N,) maps each ownship to its parameter lane when the FIS has
        per-lane parameters of shape (L,). ``int_rate`` (N, K): each intruder's turn
        rate [rad/s]; a turning one is also checked on the hypotheses that it keeps
        turning (``core.turns``), the worst counting.

        ``ground_vel`` (N, 3): the ownship's NED velocity over the ground, where it
        differs from its air velocity (wind). The decision then reasons over the
        ground (``core.wind``): its prediction flies the ground velocity and its
        ``psi_c`` is a course, which the autopilot must hold as one; airspeeds in and
        out stay airspeeds (``core.wind.ground_frame``). None: calm; a ground velocity
        equal to the air velocity gives the same decision, to rounding."""
        offset = 0.0
        if ground_vel is not None:
            own, desired, limits, offset = ground_frame(own, desired, limits, ground_vel)
        args = (own, desired, dh_target_m, limits, equipped, int_pos, int_vel, seen, fis_lane,
                int_rate, offset)  # fmt: skip
        n = own.p_n.shape[0]
        d = None
        if self.share_rows:
            # The decision is row by row: rows alike in all it reads decide alike.
            first, inverse = distinct_rows(n, *args, *self.state.rows())
            if first.size < n:
                self.state = self.state.take(first)
                d = self._decide(*(_take(a, first, n) for a in args))
                self.state = self.state.take(inverse)
                d = d.take(inverse)
        d = self._decide(*args) if d is None else d
        if ground_vel is not None:
            d.command = replace(d.command, va_c=d.command.va_c - offset)
        return d

    def _decide(self, own, desired, dh_target_m, limits, equipped, int_pos, int_vel, seen,
                fis_lane, int_rate, offset) -> Decision:  # fmt: skip
        own_pos = np.stack([own.p_n, own.p_e, own.p_d], -1)
        own_vel = own.velocity_ned()
        k = int_pos.shape[1]
        ghosts = int_rate is not None and bool(
            (seen & (np.abs(int_rate) >= turns.MIN_RATE_RAD_S)).any()
        )
        if ghosts:  # only then: with none, the decision is the straight-line one exactly
            int_pos, int_vel, seen = turns.with_hypotheses(own_pos, own_vel, int_pos, int_vel,
                                                           int_rate, seen)  # fmt: skip
        rel = relative(own_pos[:, None], own_vel[:, None], int_pos, int_vel)  # (N, K)
        level = np.where(seen, self.detector.level(rel), 0)
        climb_max = np.broadcast_to(flyable_climb(own.v_a - offset, limits), own.h.shape)
        desired_vel = command_velocity(desired, own.h, self.gains.k_h, climb_max, offset)
        dz = np.abs(desired.h_c - own.h)  # the desired climb levels off there
        ra = threat_pairs(level, self.state.avoiding, equipped, own_pos, desired_vel, dz, int_pos,
                          int_vel, self.detector.ra)  # fmt: skip
        wc_level, wc = self._well_clear(own_pos, own_vel, desired_vel, dz,
                                        (desired, climb_max, offset), equipped, int_pos,
                                        int_vel, seen, turns.column_times(k, ghosts))  # fmt: skip
        cfg, wcfg = self.cfg, self.cfg.well_clear
        m, n = (cfg.ra_onset_m, cfg.ra_onset_n) if self._layered else (1, 1)
        m = np.where(self.state.since_clear() < REALERT_S, m, 1)  # a first RA starts at once
        ra &= self.state.onset("ra", ra.any(-1), m, n)[:, None]
        collision = ra.any(-1)
        wc &= ~collision[:, None]  # an RA is collision avoidance's: it takes over
        wc &= self.state.onset("wc", wc.any(-1), wcfg.onset_m, wcfg.onset_n)[:, None]
        threatened = collision | wc.any(-1)
        chosen = np.full(own.p_n.shape, -1)
        raw = desired
        if threatened.any():
            sit = Situation(own, own_pos, rel, ra, seen, desired, dh_target_m, limits, int_pos,
                            int_vel, fis_lane, offset)  # fmt: skip
            if collision.any():
                raw, chosen = self._resolve(sit, self.detector.ra)
            if wc.any():
                w = wc.any(-1)
                wc_raw, wc_chosen = self._resolve(replace(sit, ra=wc), wcfg.volume, wcfg.step_m)
                raw = Command(*(np.where(w, getattr(wc_raw, f), getattr(raw, f))
                                for f in COMMAND_FIELDS))  # fmt: skip
                chosen = np.where(w, wc_chosen, chosen)
        out = self.state.step(threatened, raw, desired, limits, collision)
        if ghosts:  # a hypothesis speaks for its intruder
            level, chosen = turns.fold(level, k), np.where(chosen >= 0, chosen % k, -1)
            wc_level = turns.fold(wc_level, k)
        return Decision(out, self.state.avoiding.copy(), level, chosen, self.state.decider(),
                        wc_level.astype(np.int8), self.state.layer())  # fmt: skip

    def _well_clear(self, own_pos, own_vel, desired_vel, dz, level, equipped, int_pos,
                    int_vel, seen, from_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """The well-clear alert level per pair (N, K'), and the pairs the layer
        resolves this cycle (N, K'): those at corrective level, and while avoiding those
        whose desired command, flown level at its height (``level``: the desired
        command, the flyable climb and the wind offset), would alert preventively within the alerting time and
        ``HOLD_MARGIN_S``, until resolved against the well-clear volume (as an RA is
        held, ``threats.threat_pairs``). ``from_s`` (K',): when each column's line
        begins to count (``turns.column_times``)."""
        wcfg = self.cfg.well_clear
        if not (wcfg.enabled and self._layered):
            return np.zeros(seen.shape, np.int8), np.zeros(seen.shape, bool)
        wc_level = np.where(seen, wellclear.level(own_pos[:, None], own_vel[:, None], int_pos,
                                                  int_vel, wcfg, from_s), 0)  # fmt: skip
        # An intruder that turns alerts correctively only where every hypothesis of its
        # turn agrees, and a hypothesis alone preventively: aircraft turning at the end
        # of their leg, 1.5 km away, alerted 14 of the 5,000 set's 546 non-conflicts
        # (4 with these rules).
        # The hypotheses still count in the resolution, and in the RA.
        k = int((from_s == 0).sum())
        if k < from_s.size:
            every = np.where(seen, wc_level, wellclear.CORRECTIVE).reshape(seen.shape[0], -1, k)
            wc_level[:, :k] = np.minimum(wc_level[:, :k], every.min(1))
            wc_level[:, k:] = np.minimum(wc_level[:, k:], wellclear.PREVENTIVE)
        holding = self.state.avoiding[:, None] & seen
        r, c = np.nonzero(holding)
        # Where the desired command levels off, flying it level: what returning to it meets.
        desired, climb_max, offset = level
        level_pos = np.concatenate([own_pos[:, :2], -desired.h_c[:, None]], -1)
        level_vel = command_velocity(desired, desired.h_c, self.gains.k_h, climb_max, offset)
        # Judged level at the desired height, not along the climb back to it: that line
        # crosses the intruder's level and goes on past it, and once it did so 0.5 s
        # into the alert, a crosswind head-on was called clear after 5 s, alerted again
        # 0.4 s later, and so on, four times in 16 s (the service test's flight).
        holding[r, c] = wellclear.time_to_loss(level_pos[r], level_vel[r], int_pos[r, c],
                                               int_vel[r, c], wcfg.dthr_m, wcfg.preventive_zthr_m,
                                               wcfg.tthr_s, from_s[c]) <= wcfg.alert_s + HOLD_MARGIN_S  # fmt: skip
        alert = (wc_level == wellclear.CORRECTIVE) | holding
        pairs = alert & equipped[:, None]
        r, c = np.nonzero(pairs)
        # Held until the pair passes its closest approach, not only until the desired
        # command would keep well clear: returned to its level early, the UAV met the
        # dark aircraft converging on the same point (14 NMACs on the 5,000 set).
        # Opening counts as resolved only from beyond DTHR, not the NMAC radius: 195 m
        # past a slow aircraft it overtook, the UAV climbed back to its level and lost
        # well clear (the library's overtaking, release 22).
        d = int_pos[r, c] - own_pos[r]
        opening = (d[:, :2] * (int_vel[r, c] - desired_vel[r])[:, :2]).sum(-1) > 0
        pairs[r, c] = ~(opening & resolved(own_pos[r], desired_vel[r], int_pos[r, c],
                                           int_vel[r, c], wcfg.volume, dz[r], wcfg.dthr_m))  # fmt: skip
        return wc_level, pairs

    @property
    def _layered(self) -> bool:
        """Whether the FIS flies with its escape: the logic the escapes, the well-clear
        layer and the M-of-N onsets are for; the paper's FIS alone and the baselines
        have none of them."""
        return self.cfg.logic == "fis" and self.cfg.escape == "vertical"

    def _resolve(self, sit: Situation, vol: Volume,
                 wc_step_m: float | None = None) -> tuple[Command, np.ndarray]:  # fmt: skip
        """The raw resolution per ownship (N,) and the threat it answers (-1 none),
        judged against ``vol``: the RA's, or with ``wc_step_m`` the well clear's (its
        bounded step, ``vertical_escape``, and no urgent escape: that is collision
        avoidance's, when time is short)."""
        k_h, floor = self.gains.k_h, self.cfg.min_alt_m
        if self.cfg.logic == "geometric":
            return geometric(sit, vol, k_h, floor)
        rows, cols = np.nonzero(sit.ra)
        if self.cfg.logic == "fis":
            cand = fis_candidates(sit, rows, cols, self.fis, self.cfg.fis_reference)
        else:
            cand = baseline_candidates(sit, rows, cols, self.cfg.logic, vol, k_h, floor)
        raw, chosen = choose(sit, cand, self.cfg.multi_threat, vol, k_h, floor)
        if self._layered:
            st, r = self.state, np.nonzero(sit.ra.any(-1))[0]
            first = self.cfg.fis_first
            raw, st.escape_sense[r], st.escape_turn[r] = vertical_escape(
                sit, raw, chosen, st.escape_sense, st.escape_turn, vol, k_h, floor, wc_step_m,
                first or self.cfg.well_clear.fis_first, give_back=first)  # fmt: skip
            if wc_step_m is None:
                raw, st.urgent_turn[r], st.urgent_heading[r], st.escape_sense[r] = urgent_escape(
                    sit, raw, chosen, st.escape_sense, st.urgent_turn, st.urgent_heading, vol, k_h, floor)  # fmt: skip
            else:  # an urgent escape ends with its RA
                st.urgent_turn[r] = 0.0
        return raw, np.where(sit.ra.any(-1), chosen, -1)


def _per_row(value, n: int) -> list[np.ndarray]:
    """The (n, -1) float arrays in ``value`` (an array, a dataclass of arrays, or None)
    that vary by row; scalars are alike for all."""
    if value is None:
        return []
    if is_dataclass(value):
        return [c for f in fields(value) for c in _per_row(getattr(value, f.name), n)]
    a = np.asarray(value)
    return [a.reshape(n, -1).astype(float)] if a.ndim and a.shape[0] == n else []


def _take(value, index: np.ndarray, n: int):
    """``value`` at rows ``index``, as ``_per_row`` reads rows."""
    if value is None:
        return None
    if is_dataclass(value):
        return replace(
            value, **{f.name: _take(getattr(value, f.name), index, n) for f in fields(value)}
        )
    a = np.asarray(value)
    return a[index] if a.ndim and a.shape[0] == n else value


def distinct_rows(n: int, *values) -> tuple[np.ndarray, np.ndarray]:
    """Of n rows read across ``values``: the first row of each distinct one, and
    for every row which of those it equals. Equal means equal bytes, so -0.0 and
    0.0 (or two NaNs) may count as two rows, never two rows as one."""
    table = np.ascontiguousarray(
        np.concatenate([np.zeros((n, 0)), *(c for v in values for c in _per_row(v, n))], axis=1)
    )
    keys = table.view(np.dtype((np.void, table.shape[1] * table.itemsize))).ravel()
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    return first, inverse.ravel()
