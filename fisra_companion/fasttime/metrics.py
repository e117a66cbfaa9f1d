"""Encounter metrics from a batch run: separations, collisions, NMACs, path cost.

All separations are between active aircraft pairs, in metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core.units import NMAC_HORIZONTAL_M, NMAC_VERTICAL_M
from fisra_companion.core.wellclear import F3442_HORIZONTAL_M, F3442_VERTICAL_M
from fisra_companion.decision.config import DECIDERS
from fisra_companion.fasttime.simulate import Run


@dataclass(frozen=True)
class Volume:
    """A cylinder: horizontal radius and vertical half-height [m]."""

    horizontal_m: float
    vertical_m: float

    def contains(self, horizontal_m, vertical_m):
        """Whether separations [m] (arrays broadcast) lie inside the cylinder."""
        return (horizontal_m < self.horizontal_m) & (vertical_m < self.vertical_m)


NMAC = Volume(NMAC_HORIZONTAL_M, NMAC_VERTICAL_M)
# The small-UAS well-clear volume, ASTM F3442's "hockey puck": 2000 ft, 250 ft.
WELL_CLEAR = Volume(F3442_HORIZONTAL_M, F3442_VERTICAL_M)

# The per-encounter keys that describe separation alone (the no-avoidance ``baseline``).
SEPARATION_KEYS = (
    "nmac",
    "collision",
    "min_horizontal_m",
    "min_vertical_m",
    "min_slant_m",
    "nmac_equipped",
    "collision_equipped",
    "min_slant_equipped_m",
    "lowc",
    "lowc_equipped",
    "cpa_horizontal_m",
    "cpa_vertical_m",
)


def track_separation(a: dict, b: dict) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal and vertical separation [m] of two recorded trajectories
    (``trajectory.read`` columns: north_m, east_m, alt_m), over their common samples."""
    n = min(a["t_s"].size, b["t_s"].size)
    h = np.hypot(a["north_m"][:n] - b["north_m"][:n], a["east_m"][:n] - b["east_m"][:n])
    return h, np.abs(a["alt_m"][:n] - b["alt_m"][:n])


def pair_separations(run: Run) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Horizontal and vertical separation for each aircraft pair over time.

    Returns ``(horizontal_m, vertical_m, pair_active)``: the first two are
    (T, E, P) for the P = A(A-1)/2 pairs (i < j), the last is (E, P).
    """
    s, active = run.states, run.batch.active
    i, j = np.triu_indices(active.shape[1], k=1)
    horizontal = np.hypot(s.p_n[..., i] - s.p_n[..., j], s.p_e[..., i] - s.p_e[..., j])
    vertical = np.abs(s.p_d[..., i] - s.p_d[..., j])
    return horizontal, vertical, active[:, i] & active[:, j]


def path_lengths(run: Run) -> np.ndarray:
    """Distance flown by each aircraft [m], (E, A); 3-D, summed over steps."""
    s = run.states
    step = np.sqrt(
        np.diff(s.p_n, axis=0) ** 2 + np.diff(s.p_e, axis=0) ** 2 + np.diff(s.p_d, axis=0) ** 2
    )
    # Each scenario counts only up to its own duration.
    limit = np.array([round(sc.duration_s / run.batch.dt_s) for sc in run.batch.scenarios])
    within = np.arange(step.shape[0])[:, None] < limit[None, :]
    return np.where(within[..., None], step, 0.0).sum(axis=0)


TARGET_REACHED_M = 50.0  # horizontal distance that counts as reaching the target [m]


def time_to_target(run: Run) -> np.ndarray:
    """First time each aircraft is within 50 m (horizontally) of its target [s], NaN if never."""
    s, tgt = run.states, run.batch.targets_ned
    d = np.hypot(s.p_n - tgt[None, ..., 0], s.p_e - tgt[None, ..., 1])
    reached = d <= TARGET_REACHED_M
    first = np.argmax(reached, axis=0)
    return np.where(reached.any(axis=0), run.t_s[first], np.nan)


def encounter_metrics(run: Run, collision: Volume) -> list[dict]:
    """One result dict per scenario, with SPEC §3's fixed keys and a few more.

    ``nmac``, ``collision`` and ``min_slant_m`` take every pair (SPEC §3). The
    ``*_equipped`` keys take only the pairs with at least one aircraft that avoids:
    an NMAC between two aircraft that fly blind is outside any logic's reach, and
    it must not count for or against one (the risk ratio, and the GA's fitness)."""
    horizontal, vertical, pair_active = pair_separations(run)
    limit = np.array([round(sc.duration_s / run.batch.dt_s) for sc in run.batch.scenarios])
    in_time = (np.arange(horizontal.shape[0])[:, None] <= limit[None, :])[..., None]
    valid = in_time & pair_active[None]
    big = np.inf
    h = np.where(valid, horizontal, big)
    v = np.where(valid, vertical, big)
    slant = np.where(valid, np.hypot(horizontal, vertical), big)
    coll_t = collision.contains(h, v)  # (T, E, P)
    nmac_t = NMAC.contains(h, v)
    lowc_t = WELL_CLEAR.contains(h, v)
    coll, nmac, lowc = (x.any(axis=(0, 2)) for x in (coll_t, nmac_t, lowc_t))
    i, j = np.triu_indices(run.batch.active.shape[1], k=1)
    avoids = run.batch.avoidance & run.batch.active
    equipped = (avoids[:, i] | avoids[:, j])[None]  # (1, E, P)
    coll_eq = (coll_t & equipped).any(axis=(0, 2))
    nmac_eq = (nmac_t & equipped).any(axis=(0, 2))
    nmac_pair = (nmac_t & equipped).any(axis=0)  # (E, P): which pairs met
    lowc_eq = (lowc_t & equipped).any(axis=(0, 2))
    # How far outside F3442's well clear the pairs with an aircraft that avoids stayed:
    # the least over time of max(h / 2000 ft, v / 250 ft), below 1 a loss of well clear.
    wc_ratio_t = np.maximum(h / WELL_CLEAR.horizontal_m, v / WELL_CLEAR.vertical_m)
    wc_ratio = np.where(equipped, wc_ratio_t, big).min(axis=(0, 2), initial=big)
    slant_eq = np.where(equipped, slant, big)
    # The miss at the closest approach: the horizontal and vertical separation when the
    # pairs with an aircraft that avoids (else all pairs) are closest in slant range.
    closest = np.where(equipped.any(-1, keepdims=True), slant_eq, slant)  # (T, E, P)
    n_enc = closest.shape[1]
    cpa_h = cpa_v = np.full(n_enc, big)  # None in the results: no pair to approach
    if closest.shape[2]:
        flat = closest.transpose(1, 0, 2).reshape(n_enc, -1).argmin(-1)
        t_cpa, p_cpa = np.unravel_index(flat, closest[:, 0].shape)
        cpa_h, cpa_v = h[t_cpa, np.arange(n_enc), p_cpa], v[t_cpa, np.arange(n_enc), p_cpa]
    lengths = path_lengths(run)
    # Only within each scenario's own duration: a batch flies its longest, and what
    # happens after a scenario's end must not depend on which batch it was in.
    deciding = np.where(in_time, run.deciding, 0)
    avoiding = deciding > 0
    avoid_time = avoiding.sum(axis=0) * run.batch.dt_s
    # (D, E, A): how long each part of the logic set the command (DECIDERS)
    decided = (
        np.stack([(deciding == c + 1).sum(axis=0) for c in range(len(DECIDERS))]) * run.batch.dt_s
    )
    # An RA at any time: an aircraft avoids from its first RA on, so this is derived.
    alerts = avoiding.any(axis=0)
    ttt = time_to_target(run)
    cost = lengths + remaining_to_target(run)
    results = []
    for e, sc in enumerate(run.batch.scenarios):
        ids = [a.id for a in sc.aircraft]
        k = len(ids)
        alert = alerts[e, :k]
        results.append(
            {
                "scenario": sc.name,
                "min_horizontal_m": _finite(h[:, e].min()),
                "min_vertical_m": _finite(v[:, e].min()),
                "min_slant_m": _finite(slant[:, e].min()),
                "collision": bool(coll[e]),
                "nmac": bool(nmac[e]),
                "nmac_equipped": bool(nmac_eq[e]),
                "collision_equipped": bool(coll_eq[e]),
                "nmac_aircraft": [
                    ids[a] for a in range(k) if (nmac_pair[e] & ((i == a) | (j == a))).any()
                ],
                "min_slant_equipped_m": _finite(slant_eq[:, e].min()),
                "cpa_horizontal_m": _finite(cpa_h[e]),
                "cpa_vertical_m": _finite(cpa_v[e]),
                "lowc": bool(lowc[e]),
                "lowc_equipped": bool(lowc_eq[e]),
                "well_clear_ratio_equipped": _finite(wc_ratio[e]),
                "alerted": {i: bool(a) for i, a in zip(ids, alert, strict=True)},
                "path_length_m": _per(ids, lengths[e, :k]),
                "path_cost_m": _per(ids, cost[e, :k]),
                "time_avoiding_s": _per(ids, avoid_time[e, :k]),
                "time_deciding_s": {
                    ids[a]: {name: float(decided[c, e, a]) for c, name in enumerate(DECIDERS)}
                    for a in range(k)
                    if sc.aircraft[a].avoidance
                },
                "time_to_target_s": _per(ids, ttt[e, :k]),
            }
        )
    return results


def remaining_to_target(run: Run) -> np.ndarray:
    """Straight-line 3-D distance from each aircraft to its target at the end of its scenario [m]."""
    end = np.array([round(sc.duration_s / run.batch.dt_s) for sc in run.batch.scenarios])
    e = np.arange(end.size)
    s, tgt = run.states, run.batch.targets_ned
    last = np.stack([s.p_n[end, e], s.p_e[end, e], s.p_d[end, e]], -1)  # (E, A, 3)
    return np.linalg.norm(tgt - last, axis=-1)


def add_extra_path(results: list[dict], baseline: list[dict]) -> None:
    """Extra path versus the no-avoidance run of the same scenarios [m and %], on the
    path cost: distance flown plus the straight-line distance still to go at the
    end, so that a detour counts even when the scenario ends before the target."""
    for r, b in zip(results, baseline, strict=True):
        r["extra_path_m"] = {
            i: round(r["path_cost_m"][i] - b["path_cost_m"][i], 3) for i in r["path_cost_m"]
        }
        r["extra_path_pct"] = {
            i: round(100.0 * r["extra_path_m"][i] / b["path_cost_m"][i], 4)
            if b["path_cost_m"][i] > 0
            else 0.0
            for i in r["path_cost_m"]
        }


def _per(ids: list[str], values: np.ndarray) -> dict[str, float | None]:
    return {i: _finite(x) for i, x in zip(ids, values, strict=True)}


def _finite(x: float) -> float | None:
    """A value rounded to mm (or ms), or None where it does not exist."""
    return round(float(x), 3) if np.isfinite(x) else None
