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
*unavoidable with this sensor*.

A logic's real gap is what it lost of the avoidable ones. Pure array code over
(encounters x commands); the evaluator and the sweep are its shells.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core import dynamics
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.core.sensing import RadarConfig, radar_sees
from fisra_companion.core.units import DEG, NMAC_HORIZONTAL_M, NMAC_VERTICAL_M
from fisra_companion.fasttime.simulate import Run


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


def ownship_index(run: Run) -> np.ndarray:
    """(E,) the aircraft whose manoeuvres count: the first one that avoids, -1 none."""
    avoids = run.batch.avoidance & run.batch.active
    return np.where(avoids.any(-1), np.argmax(avoids, -1), -1)


def first_detection(run: Run, own: np.ndarray, radar: RadarConfig, period_s: float) -> np.ndarray:
    """(E, A) vehicle time [s] at which ownship ``own`` (E,) first senses each
    aircraft, inf never: at once by ADS-B (it receives, the other broadcasts),
    else at the first decision time the other is in its radar's view."""
    b = run.batch
    e = np.arange(own.size)
    o = np.maximum(own, 0)
    s = run.states
    every = max(1, round(period_s / b.dt_s))
    pos = np.stack([s.p_n[::every], s.p_e[::every], s.p_d[::every]], -1)  # (T', E, A, 3)
    rel = pos - pos[:, e, o][:, :, None]
    ang = lambda x: x[::every][:, e, o][:, :, None]  # noqa: E731
    seen = radar_sees(rel, ang(s.psi), ang(s.gamma), ang(s.phi), radar)
    seen &= (b.has_radar[e, o] & b.active[e, o])[None, :, None]
    t = run.t_s[::every]
    radar_t = np.where(seen.any(0), t[np.argmax(seen, 0)], np.inf)
    adsb = (b.has_adsb[e, o][:, None] & b.adsb_out) & b.active
    out = np.where(adsb, 0.0, radar_t)
    out[e, o] = np.inf  # itself
    return np.where((own >= 0)[:, None], out, np.inf)


def nmac_pairs(run: Run, own: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(E, A) whether the ownship meets each aircraft in an NMAC, and the first
    time of it [s] (inf none), within each scenario's duration."""
    s, b = run.states, run.batch
    e = np.arange(own.size)
    o = np.maximum(own, 0)
    dh = np.hypot(s.p_n - s.p_n[:, e, o][:, :, None], s.p_e - s.p_e[:, e, o][:, :, None])
    dv = np.abs(s.p_d - s.p_d[:, e, o][:, :, None])
    end = np.array([round(sc.duration_s / b.dt_s) for sc in b.scenarios])
    in_time = np.arange(run.t_s.size)[:, None] <= end[None, :]
    hit = (dh < NMAC_HORIZONTAL_M) & (dv < NMAC_VERTICAL_M) & in_time[..., None] & b.active
    hit[:, e, o] = False
    hit &= (own >= 0)[None, :, None]
    return hit.any(0), np.where(hit.any(0), run.t_s[np.argmax(hit, 0)], np.inf)


def avoidability(run: Run, radar: RadarConfig, period_s: float, floor_m: float,
                 gains: Gains = Gains(), grid: Grid = GRID) -> list[dict]:  # fmt: skip
    """Per encounter of a run *without avoidance* (positions and attitudes
    recorded): ``first_detected_s`` (when the ownship's sensors first showed an
    intruder it meets in an NMAC, None if never or no NMAC), ``avoidable`` (True
    where there is no NMAC, or where one constant command of ``grid`` from one
    decision period after that keeps clear of every intruder)."""
    b = run.batch
    own = ownship_index(run)
    met, met_t = nmac_pairs(run, own)
    detected = first_detection(run, own, radar, period_s)
    # The manoeuvre answers the first detection of an aircraft met in an NMAC, if
    # that detection comes before the NMAC itself.
    t_det = np.where(met & (detected < met_t), detected, np.inf).min(-1)
    t_start = t_det + period_s
    conflict = met.any(-1)
    check = np.nonzero(conflict & np.isfinite(t_start) & (t_start < met_t.min(-1)))[0]
    ok = ~conflict
    if check.size:
        ok[check] = _any_command_clears(
            run, own[check], check, t_start[check], floor_m, gains, grid
        )
    out = []
    for e in range(len(b.scenarios)):
        t = float(t_det[e]) if conflict[e] and np.isfinite(t_det[e]) else None
        out.append(
            {"first_detected_s": None if t is None else round(t, 3), "avoidable": bool(ok[e])}
        )
    return out


def _any_command_clears(run: Run, own, enc, t_start, floor_m, gains, grid: Grid) -> np.ndarray:
    """(C,) for encounters ``enc`` with ownships ``own``: whether any grid command,
    flown from ``t_start`` [s] to the end, keeps clear of the NMAC volume."""
    b, s = run.batch, run.states
    dt = b.dt_s
    k0 = np.ceil(t_start / dt - 1e-9).astype(int)
    end = np.array([round(b.scenarios[e].duration_s / dt) for e in enc])
    n_cmd = grid.size
    at = lambda x: x[k0, enc, own][:, None]  # noqa: E731  (C, 1) at the start
    state = State.from_arrays(**{f: np.broadcast_to(at(getattr(s, f)), (enc.size, n_cmd))
                                 for f in ("p_n", "p_e", "p_d", "v_a", "psi", "gamma", "phi", "phi_dot")})  # fmt: skip
    lim = b.limits
    limits = Limits(**{k: np.asarray(v)[enc, own][:, None] for k, v in vars(lim).items()})
    turn, climb, speed = (a.ravel() for a in np.meshgrid(
        np.array(grid.turns_rad), np.array(grid.climbs_m), np.arange(len(grid.speeds)), indexing="ij"))  # fmt: skip
    names = np.array(grid.speeds)[speed]
    va = np.where(
        names == "min", limits.v_min_mps, np.where(names == "max", limits.v_max_mps, state.v_a)
    )
    cmd = Command(
        psi_c=wrap_pi(state.psi + turn),
        h_c=np.maximum(state.h + climb, floor_m),
        va_c=np.broadcast_to(va, state.v_a.shape),
    )
    clear = np.ones((enc.size, n_cmd), bool)
    others = b.active[enc].copy()
    others[np.arange(enc.size), own] = False
    for k in range(1, int((end - k0).max()) + 1):
        state = dynamics.step(state, cmd, limits, gains, dt)
        i = np.minimum(k0 + k, end)
        live = (k0 + k <= end)[:, None]
        dn = s.p_n[i, enc][:, None, :] - state.p_n[..., None]  # (C, cmd, A)
        de = s.p_e[i, enc][:, None, :] - state.p_e[..., None]
        dd = s.p_d[i, enc][:, None, :] - state.p_d[..., None]
        hit = (np.hypot(dn, de) < NMAC_HORIZONTAL_M) & (np.abs(dd) < NMAC_VERTICAL_M)
        clear &= ~((hit & others[:, None, :]).any(-1) & live)
        if not clear.any(-1).any():
            break
    return clear.any(-1)
