"""DAIDALUS ``.daa`` encounter files: read, project onto a local tangent plane.

Line 1 names the columns, line 2 gives their units in brackets (always read
from the file: files differ), then one row per aircraft per time step,
ownship first. Lines starting with ``#`` are comments. Positions are
lat/lon/alt or x/y/z (sx/sy/sz); velocities vx/vy/vz (East/North/Up) or
trk/gs/vs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisra_companion.core.units import FPM, FT, KNOT, NMI
from fisra_companion.formats.schema import FileFormatError

_UNITS = {
    "m": 1.0, "ft": FT, "nmi": NMI, "NM": NMI, "km": 1000.0,
    "knot": KNOT, "kn": KNOT, "kts": KNOT, "m/s": 1.0, "mps": 1.0, "fpm": FPM, "ft/min": FPM,
    "deg": 1.0, "rad": 180.0 / math.pi, "s": 1.0, "none": 1.0, "unitless": 1.0, "unspecified": 1.0, "": 1.0,
}  # fmt: skip

# DAIDALUS's spherical Earth: one nautical mile per arc minute.
_R_EARTH_M = NMI * 60 * 180 / math.pi


def _tangent(lat_deg, lon_deg, alt_m, lat0, lon0, alt0):
    """Local NED of geodetic points: orthographic projection of DAIDALUS's sphere
    at (lat0, lon0), heights relative to alt0."""
    lat, dlon = np.radians(lat_deg), np.radians(np.asarray(lon_deg) - lon0)
    phi0 = math.radians(lat0)
    east = _R_EARTH_M * np.cos(lat) * np.sin(dlon)
    north = _R_EARTH_M * (
        math.cos(phi0) * np.sin(lat) - math.sin(phi0) * np.cos(lat) * np.cos(dlon)
    )
    return np.stack([north, east, -(np.asarray(alt_m) - alt0)], -1)


@dataclass(frozen=True)
class Step:
    """One time step: the ownship and its traffic, NED relative to the ownship [m, m/s]."""

    t_s: float
    ownship: str
    own_pos: np.ndarray  # (3,)
    own_vel: np.ndarray  # (3,)
    traffic: list[str]
    int_pos: np.ndarray  # (K, 3)
    int_vel: np.ndarray  # (K, 3)


def read_daa(path: str | Path) -> list[Step]:
    source = str(path)
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise FileFormatError(f"{source}: cannot read: {exc.strerror or exc}") from None
    body = [
        (n, line)
        for n, line in enumerate(lines, 1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if len(body) < 3:
        raise FileFormatError(f"{source}: expected a header line, a units line and data rows")
    split = lambda s: [c.strip() for c in s.replace(",", " ").split()]  # noqa: E731
    header = [h.lower() for h in split(body[0][1])]
    units = [u.strip("[]") for u in split(body[1][1])]
    if len(units) != len(header):
        raise FileFormatError(
            f"{source}: line {body[1][0]}: expected {len(header)} units, got {len(units)}"
        )
    for u in units:
        if u not in _UNITS:
            raise FileFormatError(
                f"{source}: line {body[1][0]}: unknown unit [{u}]; expected one of {sorted(_UNITS)}"
            )
    col = {h: i for i, h in enumerate(header)}
    name_col = col.get("name", 0)
    geodetic = "lat" in col
    pos_cols = ("lat", "lon", "alt") if geodetic else ("sx", "sy", "sz")
    vel_cols = ("vx", "vy", "vz") if "vx" in col else ("trk", "gs", "vs")
    for c in (*pos_cols, *vel_cols, "time"):
        if c not in col:
            raise FileFormatError(f"{source}: line {body[0][0]}: missing column {c!r}")
    rows = []
    for n, line in body[2:]:
        cells = split(line)
        try:
            vals = {
                c: float(cells[col[c]]) * _UNITS[units[col[c]]]
                for c in (*pos_cols, *vel_cols, "time")
            }
        except (ValueError, IndexError):
            raise FileFormatError(
                f"{source}: line {n}: expected numbers in {list((*pos_cols, *vel_cols))}"
            ) from None
        rows.append((n, cells[name_col], vals))
    steps: list[Step] = []
    i = 0
    while i < len(rows):
        t = rows[i][2]["time"]
        group = [rows[i]]
        i += 1
        while i < len(rows) and rows[i][2]["time"] == t:
            group.append(rows[i])
            i += 1
        steps.append(_step(group, geodetic, vel_cols))
    return steps


def _step(group, geodetic: bool, vel_cols) -> Step:
    names = [g[1] for g in group]
    v = [g[2] for g in group]
    if geodetic:
        o = v[0]
        pos = _tangent(
            [r["lat"] for r in v],
            [r["lon"] for r in v],
            [r["alt"] for r in v],
            o["lat"],
            o["lon"],
            o["alt"],
        )
    else:  # x East, y North, z Up
        pos = np.array([[r["sy"], r["sx"], -r["sz"]] for r in v])
    if vel_cols[0] == "vx":  # East, North, Up
        vel = np.array([[r["vy"], r["vx"], -r["vz"]] for r in v])
    else:  # track [deg from North], ground speed, vertical speed (up)
        trk = np.radians([r["trk"] for r in v])
        gs = np.array([r["gs"] for r in v])
        vel = np.stack([gs * np.cos(trk), gs * np.sin(trk), -np.array([r["vs"] for r in v])], -1)
    return Step(v[0]["time"], names[0], pos[0], vel[0], names[1:], pos[1:], vel[1:])
