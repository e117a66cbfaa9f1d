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
