"""Recorded ADS-B traffic, read into one time series per aircraft (docs/generator.md).

Read: the JSON record lists of the ``traffic`` library's samples (``timestamp``
ms, ``icao24``, ``latitude``, ``longitude``, ``altitude`` ft, ``groundspeed`` kt,
``track`` deg, ``vertical_rate`` ft/min; gzipped or not) and readsb / tar1090
trace JSON (``trace`` rows of seconds after ``timestamp``, lat, lon, altitude ft
or "ground", ground speed kt, track deg, flags, vertical rate ft/min, ...).

Output units: seconds since the epoch, degrees of latitude and longitude, metres
of barometric altitude, m/s, radians clockwise from north. Rows with a missing
position, altitude or velocity are left out; nothing else is cleaned here.
"""

from __future__ import annotations

import gzip
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisra_companion.core.units import DEG, FPM, FT, KNOT
from fisra_companion.formats.schema import FileFormatError


@dataclass(frozen=True, eq=False)
class Recorded:
    """One aircraft's reports, in time order."""

    icao24: str
    callsign: str
    kind: str  # what the source says it is (its folder: gliders, surveys, ...), or ""
    t_s: np.ndarray
    lat_deg: np.ndarray
    lon_deg: np.ndarray
    alt_m: np.ndarray
    gs_mps: np.ndarray
    track_rad: np.ndarray
    vrate_mps: np.ndarray
    source: str = ""


def read(path: str | Path) -> list[Recorded]:
    """Every aircraft of a recording file (JSON records or a readsb trace)."""
    path = Path(path)
    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rt") as f:
            doc = json.load(f)
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FileFormatError(f"{path}: expected JSON records or a readsb trace ({exc})") from None
    kind = path.parent.name if path.parent.name not in ("", ".") else ""
    if isinstance(doc, dict) and "trace" in doc:
        return [_readsb(doc, path, kind)]
    if isinstance(doc, list):
        return _records(doc, path, kind)
    raise FileFormatError(f"{path}: expected a list of records or a readsb trace object")


def _records(doc: list, path: Path, kind: str) -> list[Recorded]:
    rows: dict[str, list] = {}
    names: dict[str, str] = {}
    for k, r in enumerate(doc):
        if not isinstance(r, dict) or "icao24" not in r or "timestamp" not in r:
            raise FileFormatError(f"{path}: record {k}: expected icao24 and timestamp")
        v = [r.get(c) for c in ("timestamp", "latitude", "longitude", "altitude", "groundspeed",
                                "track", "vertical_rate")]  # fmt: skip
        if any(not isinstance(x, int | float) or isinstance(x, bool) for x in v):
            continue
        rows.setdefault(str(r["icao24"]), []).append(v)
        names.setdefault(str(r["icao24"]), str(r.get("callsign") or "").strip())
    out = []
    for icao, vals in rows.items():
        a = np.array(vals, float)
        a = a[np.argsort(a[:, 0], kind="stable")]
        out.append(_make(icao, names[icao], kind, a[:, 0] / 1000.0, a[:, 1:], str(path)))
    return out


def _readsb(doc: dict, path: Path, kind: str) -> Recorded:
    t0 = doc.get("timestamp")
    if not isinstance(t0, int | float):
        raise FileFormatError(f"{path}: timestamp: expected seconds since the epoch")
    vals = []
    for row in doc["trace"]:
        if not isinstance(row, list) or len(row) < 8:
            continue
        v = [row[0], row[1], row[2], row[3], row[4], row[5], row[7]]
        if any(not isinstance(x, int | float) or isinstance(x, bool) for x in v):
            continue  # "ground", or no velocity
        vals.append(v)
    a = np.array(vals, float).reshape(-1, 7)
    return _make(
        str(doc.get("icao", "")), str(doc.get("r", "")), kind, t0 + a[:, 0], a[:, 1:], str(path)
    )


def _make(icao, callsign, kind, t, a, source) -> Recorded:
    return Recorded(icao, callsign, kind, t, a[:, 0], a[:, 1], a[:, 2] * FT, a[:, 3] * KNOT,
                    a[:, 4] * DEG, a[:, 5] * FPM, source)  # fmt: skip
