"""The trajectory CSV (SPEC §3), written by ``fisra eval --trajectories`` and
``fisra-sitl --truth``: one row per aircraft per sample."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

COLUMNS = (
    "t_s", "id", "north_m", "east_m", "alt_m", "airspeed_mps",
    "heading_deg", "gamma_deg", "roll_deg", "avoiding",
)  # fmt: skip


def rows(t_s, ids, p_n, p_e, p_d, v_a, psi, gamma, phi, avoiding):
    """Yield CSV rows from (T,) times and (T, A) arrays in SI/radians."""
    heading = np.mod(np.degrees(psi), 360.0)
    for k in range(len(t_s)):
        for a, ident in enumerate(ids):
            yield (
                f"{t_s[k]:.3f}", ident, f"{p_n[k, a]:.3f}", f"{p_e[k, a]:.3f}",
                f"{-p_d[k, a]:.3f}", f"{v_a[k, a]:.3f}", f"{heading[k, a]:.3f}",
                f"{np.degrees(gamma[k, a]):.3f}", f"{np.degrees(phi[k, a]):.3f}",
                int(bool(avoiding[k, a])),
            )  # fmt: skip


def write(path: str | Path, row_iter) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(row_iter)


def read(path: str | Path) -> dict[str, dict[str, np.ndarray]]:
    """Read a trajectory CSV into ``{id: {column: array}}``."""
    out: dict[str, dict[str, list]] = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            col = out.setdefault(row["id"], {c: [] for c in COLUMNS if c != "id"})
            for c in col:
                col[c].append(float(row[c]))
    return {i: {c: np.array(v) for c, v in cols.items()} for i, cols in out.items()}


def read_track(path: str | Path, origin=None, duration_s: float = 0.0):
    """A recorded track (SPEC §3): ``t_s`` (K,) and NED positions (K, 3) [m] from a
    CSV of ``t_s,north_m,east_m,alt_m`` or ``t_s,lat_deg,lon_deg,alt_m`` (``alt_m``
    above the origin; lat/lon need ``origin``, a ``scenario.Origin``). Extra columns
    are ignored; an ``id`` column must hold one aircraft. Raises ``ValueError``
    with a one-line message naming the row or column."""
    from fisra_companion.core.geo import Origin, geodetic_to_ned

    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        cols = set(reader.fieldnames or ())
        if {"north_m", "east_m"} <= cols:
            horizontal = ("north_m", "east_m")
        elif {"lat_deg", "lon_deg"} <= cols:
            horizontal = ("lat_deg", "lon_deg")
            if origin is None:
                raise ValueError("lat_deg/lon_deg columns need the scenario's origin")
        else:
            raise ValueError(
                "expected columns t_s,north_m,east_m,alt_m or t_s,lat_deg,lon_deg,alt_m, "
                f"got {sorted(cols)}"
            )
        if not {"t_s", "alt_m"} <= cols:
            raise ValueError(f"expected columns t_s and alt_m, got {sorted(cols)}")
        ids, values = set(), []
        for k, row in enumerate(reader, start=2):  # line 1 is the header
            try:
                v = [float(row[c]) for c in ("t_s", *horizontal, "alt_m")]
            except (TypeError, ValueError):
                raise ValueError(
                    f"line {k}: expected numbers in t_s, {', '.join(horizontal)}, alt_m"
                ) from None
            if not np.all(np.isfinite(v)):
                raise ValueError(f"line {k}: expected finite numbers, got {v}")
            values.append(v)
            ids.add(row.get("id"))
    if len(ids) > 1:
        raise ValueError(f"expected the track of one aircraft, the id column holds {sorted(map(str, ids))[:5]}")  # fmt: skip
    if len(values) < 2:
        raise ValueError(f"expected at least 2 points, got {len(values)}")
    a = np.array(values)
    t = a[:, 0]
    bad = np.nonzero(np.diff(t) <= 0)[0]
    if bad.size:
        raise ValueError(f"line {bad[0] + 3}: expected t_s to rise strictly, got {t[bad[0] + 1]} after {t[bad[0]]}")  # fmt: skip
    if t[0] > 0:
        raise ValueError(f"expected the track to start at t_s 0 or before, got {t[0]}")
    if t[-1] < duration_s:
        raise ValueError(f"expected the track to cover duration_s {duration_s:g}, it ends at {t[-1]:g}")  # fmt: skip
    if horizontal == ("lat_deg", "lon_deg"):
        if np.any(np.abs(a[:, 1]) > 90) or np.any(np.abs(a[:, 2]) > 180):
            raise ValueError("expected latitudes in [-90, 90] and longitudes in [-180, 180]")
        frame = Origin(origin.lat_deg, origin.lon_deg, origin.alt_m)
        north, east, _ = geodetic_to_ned(frame, a[:, 1], a[:, 2], origin.alt_m)
    else:
        north, east = a[:, 1], a[:, 2]
    return t, np.stack([north, east, -a[:, 3]], -1)
