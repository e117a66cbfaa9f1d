"""Recorded ADS-B traffic, read into one time series per aircraft (docs/generator.md).

Read, by the file's name:
- ``.json`` / ``.json.gz``: the JSON record lists of the ``traffic`` library's
  samples (``timestamp`` ms, ``icao24``, ``latitude``, ``longitude``,
  ``altitude`` ft, ``groundspeed`` kt, ``track`` deg, ``vertical_rate`` ft/min),
  or a readsb / tar1090 trace (``trace`` rows of seconds after ``timestamp``,
  lat, lon, altitude ft or "ground", ground speed kt, track deg, flags,
  vertical rate ft/min, ...);
- ``.bin`` / ``.beast``: a Beast capture of a readsb or dump1090 receiver
  (``nc HOST 30005 > capture.bin``), decoded with pyModeS (``formats.adsb``);
  time is the receiver's 12 MHz counter;
- ``.tlog``: the ADSB_VEHICLE messages of a MAVLink tlog; time is the latest
  ``time_boot_ms`` the autopilot sent before each (a SITL's wall time can run
  slower than its vehicle time), less the report's ``tslc``.

Output units: seconds (since the epoch for JSON), degrees of latitude and
longitude, metres of altitude (barometric; a Beast capture's is GNSS where the
aircraft sends its difference, a tlog's is what the autopilot forwarded), m/s,
radians clockwise from north. Rows with a missing position, altitude or
velocity are left out; nothing else is cleaned here.
"""

from __future__ import annotations

import gzip
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisra_companion.core.units import DEG, FPM, FT, KNOT
from fisra_companion.formats.adsb import BEAST_HZ, ModeS, Report, beast_frames
from fisra_companion.formats.schema import FileFormatError

# What a folder given to ``fisra generate --from-recordings`` stands for.
PATTERNS = ("**/*.json", "**/*.json.gz", "**/*.bin", "**/*.beast", "**/*.tlog")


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
    """Every aircraft of a recording file (JSON records, a readsb trace, Beast, tlog)."""
    path = Path(path)
    kind = path.parent.name if path.parent.name not in ("", ".") else ""
    if path.suffix in (".bin", ".beast"):
        return _beast(path, kind)
    if path.suffix == ".tlog":
        return _tlog(path, kind)
    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rt") as f:
            doc = json.load(f)
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FileFormatError(f"{path}: expected JSON records or a readsb trace ({exc})") from None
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


def _beast(path: Path, kind: str) -> list[Recorded]:
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise FileFormatError(f"{path}: cannot read ({exc.strerror})") from None
    frames = beast_frames(data)[0]
    if not frames:
        raise FileFormatError(f"{path}: expected a Beast capture (0x1a-framed Mode S), found none")
    modes = ModeS()
    reports = [r for ticks, f in frames if (r := modes.frame(f, ticks / BEAST_HZ)) is not None]
    return _from_reports([*reports, *modes.flush()], path, kind)


def _tlog(path: Path, kind: str) -> list[Recorded]:
    from pymavlink import mavutil
    from pymavlink.dialects.v20 import ardupilotmega as mav

    need = mav.ADSB_FLAGS_VALID_COORDS | mav.ADSB_FLAGS_VALID_ALTITUDE
    need |= mav.ADSB_FLAGS_VALID_HEADING | mav.ADSB_FLAGS_VALID_VELOCITY
    try:
        conn = mavutil.mavlink_connection(str(path), dialect="ardupilotmega")
    except OSError as exc:
        raise FileFormatError(f"{path}: cannot read ({exc.strerror})") from None
    boot_s, reports = None, []
    while (m := conn.recv_match()) is not None:
        if isinstance(getattr(m, "time_boot_ms", None), int) and m.get_srcComponent() == 1:
            boot_s = m.time_boot_ms / 1000.0
        if m.get_type() != "ADSB_VEHICLE" or boot_s is None or m.flags & need != need:
            continue
        hdg, spd = math.radians(m.heading / 100.0), m.hor_velocity / 100.0
        vel = (spd * math.cos(hdg), spd * math.sin(hdg), -m.ver_velocity / 100.0)
        reports.append(Report(m.ICAO_address, m.lat / 1e7, m.lon / 1e7, m.altitude / 1000.0, vel,
                              boot_s - m.tslc, "tlog", m.callsign.strip()))  # fmt: skip
    conn.close()
    return _from_reports(reports, path, kind)


def _from_reports(reports: list[Report], path: Path, kind: str) -> list[Recorded]:
    rows: dict[int, list] = {}
    names: dict[int, str] = {}
    for r in reports:
        if r.alt_amsl_m is None or r.vel_ned is None:
            continue
        n, e, d = r.vel_ned
        rows.setdefault(r.icao, []).append([r.t_s, r.lat_deg, r.lon_deg, r.alt_amsl_m,
                                            math.hypot(n, e), math.atan2(e, n), -d])  # fmt: skip
        names[r.icao] = r.callsign or names.get(r.icao, "")
    out = []
    for icao, vals in rows.items():
        a = np.array(vals, float)
        a = a[np.argsort(a[:, 0], kind="stable")]
        out.append(Recorded(f"{icao:06x}", names[icao], kind, a[:, 0], a[:, 1], a[:, 2], a[:, 3],
                            a[:, 4], a[:, 5], a[:, 6], str(path)))  # fmt: skip
    return out
