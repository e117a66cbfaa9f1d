"""What was avoidable: could *some* manoeuvre, started once the sensors first
showed the intruder, have avoided the NMAC? (docs/evaluation.md)

For each encounter flown without avoidance, the ownship (the first aircraft
that avoids; in generated sets, the UAV) is given a fixed grid of constant
commands (``GRID``): turns left and right, a climb and a descent at the
aircraft's limit, minimum and maximum airspeed, and their combinations. Each
is flown from one decision period after any of its sensors first detects an
intruder it meets in an NMAC, with the same dynamics and limits as every other
flight, against the intruders as they flew without avoidance. The encounter is
*avoidable* when one of them keeps clear of the NMAC volume with every
intruder; an intruder that no sensor ever detects before the NMAC makes it
*unavoidable with this sensor*. With several such intruders, each must be
detected before its NMAC, and the manoeuvre starts after the first detection.
A command is judged until HORIZON_S after the last NMAC without avoidance: held
for ever, a turn-away may meet the intruder again, which no logic would do.

A logic's real gap is what it lost of the avoidable ones. Pure array code over
(encounters x commands); the evaluator and the sweep are its shells.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core import dynamics
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, State
from fisra_companion.core.sensing import RadarConfig, radar_sees
from fisra_companion.core.units import DEG, NMAC_HORIZONTAL_M, NMAC_VERTICAL_M
from fisra_companion.fasttime.simulate import ALL_FIELDS, Run


@dataclass(frozen=True)
class Grid:
    """Constant commands, relative to the ownship at the manoeuvre's start: heading
    changes [rad], height changes [m] (floored at ``floor_m``; large enough that the
    climb or descent holds the aircraft's limit throughout), and airspeeds by name."""

    turns_rad: tuple[float, ...] = tuple(
        d * DEG for d in (0, -45, 45, -90, 90, -135, 135, -170, 170)
    )
    climbs_m: tuple[float, ...] = (0.0, 2000.0, -2000.0)
    speeds: tuple[str, ...] = ("hold", "min", "max")

    @property
    def size(self) -> int:
        return len(self.turns_rad) * len(self.climbs_m) * len(self.speeds)


GRID = Grid()
HORIZON_S = 30.0  # how long after the last unmitigated NMAC a command is judged [s]


def ownship_index(run: Run) -> np.ndarray:
    """(E,) the aircraft whose manoeuvres count: the first one that avoids, -1 none."""
    avoids = run.batch.avoidance & run.batch.active
    return np.where(avoids.any(-1), np.argmax(avoids, -1), -1)


def first_detection(run: Run, enc: np.ndarray, own: np.ndarray, radar: RadarConfig,
                    period_s: float) -> np.ndarray:  # fmt: skip
    """(C, A) vehicle time [s] at which ownship ``own`` (C,) of encounters ``enc`` (C,)
    first senses each aircraft, inf never: at once by ADS-B (it receives, the other
    broadcasts), else at the first decision time the other is in its radar's view."""
    b, s = run.batch, run.states
    every = max(1, round(period_s / b.dt_s))
    pick = lambda x: x[::every][:, enc]  # noqa: E731  (T', C, A)
    pos = np.stack([pick(s.p_n), pick(s.p_e), pick(s.p_d)], -1)
    c = np.arange(enc.size)
    rel = pos - pos[:, c, own][:, :, None]
    ang = lambda x: pick(x)[:, c, own][:, :, None]  # noqa: E731
    seen = radar_sees(rel, ang(s.psi), ang(s.gamma), ang(s.phi), radar)
    seen &= (b.has_radar[enc, own] & b.active[enc, own])[None, :, None]
    t = run.t_s[::every]
    radar_t = np.where(seen.any(0), t[np.argmax(seen, 0)], np.inf)
    adsb = (b.has_adsb[enc, own][:, None] & b.adsb_out[enc]) & b.active[enc]
    out = np.where(adsb, 0.0, radar_t)
    out[c, own] = np.inf  # itself
    return out


def nmac_pairs(run: Run, enc: np.ndarray, own: np.ndarray) -> tuple[np.ndarray, ...]:
    """(C, A) whether ownship ``own`` (C,) of encounters ``enc`` (C,) meets each
    aircraft in an NMAC, and the first and last times of it [s] (inf and -inf
    none), within each scenario's duration."""
    s, b = run.states, run.batch
    c = np.arange(enc.size)
    n, e, d = (x[:, enc] for x in (s.p_n, s.p_e, s.p_d))
    dh = np.hypot(n - n[:, c, own][:, :, None], e - e[:, c, own][:, :, None])
    dv = np.abs(d - d[:, c, own][:, :, None])
    end = np.array([round(b.scenarios[k].duration_s / b.dt_s) for k in enc])
    in_time = np.arange(run.t_s.size)[:, None] <= end[None, :]
    hit = (dh < NMAC_HORIZONTAL_M) & (dv < NMAC_VERTICAL_M) & in_time[..., None] & b.active[enc]
    hit[:, c, own] = False
    last = run.t_s[hit.shape[0] - 1 - np.argmax(hit[::-1], 0)]
    any_ = hit.any(0)
    return any_, np.where(any_, run.t_s[np.argmax(hit, 0)], np.inf), np.where(any_, last, -np.inf)


def avoidability(run: Run, radar: RadarConfig, period_s: float, floor_m: float,
                 grid: Grid = GRID, judge=None, owners=None) -> list[dict]:  # fmt: skip
    """Per encounter of a run *without avoidance* (positions and attitudes
    recorded): ``first_detected_s`` (when the ownship's sensors first showed an
    intruder it meets in an NMAC; None without an NMAC, or where one of those is
    not detected before its NMAC: unavoidable with this sensor), ``avoidable`` (True
    where there is no NMAC, or where one constant command of ``grid`` from one
    decision period after that keeps clear of every intruder). ``judge`` (E,) bool
    limits the work to those encounters (the evaluator: those its logic lost); the
    others get None for both. ``owners`` (E,) names each encounter's ownship (the
    evaluator: the first aircraft that avoids among those in the logic's NMACs);
    by default the first aircraft that avoids."""
    n = len(run.batch.scenarios)
    owner = ownship_index(run) if owners is None else np.asarray(owners, int)
    judged = np.ones(n, bool) if judge is None else np.asarray(judge, bool)
    enc = np.nonzero(judged & (owner >= 0))[0]
    out = [{"first_detected_s": None, "avoidable": None} for _ in range(n)]
    for e in np.nonzero(judged & (owner < 0))[0]:  # nobody avoids: nothing to judge by
        out[e]["avoidable"] = False
    if not enc.size:
        return out
    own = owner[enc]
    met, met_t, met_last = nmac_pairs(run, enc, own)
    detected = first_detection(run, enc, own, radar, period_s)
    # Every aircraft met in an NMAC must be detected before it; the manoeuvre then
    # starts one decision period after the first of those detections.
    conflict = met.any(-1)
    all_seen = ~(met & ~(detected < met_t)).any(-1)
    t_det = np.where(all_seen, np.where(met, detected, np.inf).min(-1), np.inf)
    t_start = t_det + period_s
    check = np.nonzero(conflict & np.isfinite(t_start) & (t_start < met_t.min(-1)))[0]
    ok = ~conflict
    if check.size:
        # Judged up to HORIZON_S after the last NMAC of the flight without avoidance: a
        # command held for ever may meet the intruder again, which no logic would do.
        until = met_last.max(-1)[check] + HORIZON_S
        ok[check] = _any_command_clears(run, own[check], enc[check], t_start[check], until,
                                        floor_m, grid)  # fmt: skip
    for k, e in enumerate(enc):
        t = float(t_det[k]) if conflict[k] and np.isfinite(t_det[k]) else None
        out[e] = {"first_detected_s": None if t is None else round(t, 3), "avoidable": bool(ok[k])}
    return out


def _any_command_clears(run: Run, own, enc, t_start, until_s, floor_m,
                        grid: Grid) -> np.ndarray:  # fmt: skip
    """(C,) for encounters ``enc`` with ownships ``own``: whether any grid command,
    flown from ``t_start`` to ``until_s`` [s] (or the scenario's end), keeps clear
    of the NMAC volume. One lane per (encounter, command); a lane that meets an
    intruder is dropped, so the work shrinks as the flights go on."""
    b, s = run.batch, run.states
    dt = b.dt_s
    k0 = np.ceil(t_start / dt - 1e-9).astype(int)
    end = np.array([round(b.scenarios[e].duration_s / dt) for e in enc])
    end = np.minimum(end, np.ceil(until_s / dt).astype(int))
    row = np.repeat(np.arange(enc.size), grid.size)  # each lane's encounter (index into enc)
    e, o = enc[row], own[row]
    state = State.from_arrays(**{f: getattr(s, f)[k0[row], e, o] for f in ALL_FIELDS})
    limits, gains = (
        type(x)(**{k: np.broadcast_to(np.asarray(v), b.shape)[e, o] for k, v in vars(x).items()})
        for x in (b.limits, b.gains)
    )
    turn, climb, speed = (np.tile(a.ravel(), enc.size) for a in np.meshgrid(
        np.array(grid.turns_rad), np.array(grid.climbs_m), np.arange(len(grid.speeds)), indexing="ij"))  # fmt: skip
    names = np.array(grid.speeds)[speed]
    va = np.where(
        names == "min", limits.v_min_mps, np.where(names == "max", limits.v_max_mps, state.v_a)
    )
    cmd = Command(wrap_pi(state.psi + turn), np.maximum(state.h + climb, floor_m), va)
    # In wind each grid command is a heading held (track_course=False): a turn from now.
    wind = None if b.wind is None else b.wind[e, o]
    others = b.active[enc].copy()
    others[np.arange(enc.size), own] = False
    found = np.zeros(enc.size, bool)
    lanes = np.arange(row.size)
    for k in range(1, int((end - k0).max()) + 1):
        r = row[lanes]
        done = k0[r] + k > end[r]
        if done.any():  # these reached their end clear
            found[r[done]] = True
            keep = ~done
            lanes, r = lanes[keep], r[keep]
            state, limits, gains, cmd = (_take(x, keep) for x in (state, limits, gains, cmd))
            wind = None if wind is None else wind[keep]
            if not lanes.size:
                break
        state = dynamics.step(state, cmd, limits, gains, dt, wind, track_course=False)
        i, e = k0[r] + k, enc[r]
        dn = s.p_n[i, e] - state.p_n[:, None]  # (lanes, A)
        de = s.p_e[i, e] - state.p_e[:, None]
        dd = s.p_d[i, e] - state.p_d[:, None]
        hit = (
            (np.hypot(dn, de) < NMAC_HORIZONTAL_M) & (np.abs(dd) < NMAC_VERTICAL_M) & others[r]
        ).any(-1)
        if hit.any():
            keep = ~hit
            lanes = lanes[keep]
            state, limits, gains, cmd = (_take(x, keep) for x in (state, limits, gains, cmd))
            wind = None if wind is None else wind[keep]
            if not lanes.size:
                break
    found[row[lanes]] = True  # clear to the end of the longest window
    return found


def _take(x, keep: np.ndarray):
    """The lanes ``keep`` of every field of a State, Limits, Gains or Command."""
    return type(x)(**{k: np.asarray(v)[keep] for k, v in vars(x).items()})
