"""Encounters built from real recorded traffic: ``fisra generate --from-recordings``
(docs/generator.md).

1. **Clean** each aircraft's reports (``clean``): drop stale repeats (OpenSky
   repeats the last position until a new one arrives), fixes that imply an
   impossible speed, and split at gaps.
2. **Flyable tracks** (``smooth``): positions can lag the reported velocity by
   seconds, so the raw fixes alone do not give a flyable path. The reported
   velocity (track angle interpolated on the circle) is integrated on a 1 s
   grid, and that path is pulled onto the fixes by their offsets, smoothed
   over about 15 s. Height likewise from the vertical rate.
3. **Pieces** (``pieces``): windows of the tracks that are low and slow, each
   marked manoeuvring (it turns or climbs) or straight.
4. **Encounters** (``generate``): the UAV flies straight onto the piece, so that
   both are at one point at a random time; kept only if it is an NMAC without
   avoidance (checked in fast time). The intruder flies the piece as a recorded
   track (``track: {file}``, SPEC §3) and never avoids.

Pure but for ``generate``, which writes the files. The same seed gives the same set.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from fisra_companion.core.dynamics import Limits
from fisra_companion.core.geo import Origin, geodetic_to_ned
from fisra_companion.core.units import DEG
from fisra_companion.core.wind import wind_ne
from fisra_companion.formats.recordings import Recorded
from fisra_companion.formats.scenario import FORMAT
from fisra_companion.studies.generate import (
    WIND_STREAM,
    _start_for,
    crab_heading,
    draw_wind,
    wind_stretch,
)

MAX_GAP_S = 20.0  # a longer silence splits a track [s]: a circling glider turns 180 deg in 20 s
SMOOTH_S = 7.5  # 1-sigma of the offsets' Gaussian smoothing [s]: "about 15 s"
MAX_SPEED_MPS = 150.0  # a fix that implies more than this from the last is an outlier
LOW_M, SLOW_MPS = 2500.0, 100.0  # a piece is low and slow below these (barometric, ground speed)
TURN_RAD, CLIMB_M = 45 * DEG, 60.0  # a piece manoeuvres if it turns or climbs this much
PIECE_S = 140.0  # a piece: the encounter's duration and a margin
DURATION_S = 120.0
UAV_SPEED_MPS, UAV_HEIGHT_M = 22.0, 150.0  # an ArduPlane's cruise (shared/reference)
MEET_S = (45.0, 75.0)  # when the UAV and the intruder would meet without avoidance
MISS_M = (0.0, 80.0)  # horizontal and vertical offsets of that meeting
MISS_VERTICAL_M = (-20.0, 20.0)
BEYOND_M = 2000.0  # the UAV's target beyond the meeting point [m]


@dataclass(frozen=True, eq=False)
class Piece:
    """A cut of a recorded track on a 1 s grid: NED [m] about its first point."""

    kind: str
    icao24: str
    callsign: str
    ned: np.ndarray  # (T, 3), t = 0, 1, 2, ... s
    manoeuvring: bool
    source: str


def clean(r: Recorded) -> list[Recorded]:
    """The runs of fresh, plausible fixes: stale repeats and implausible jumps
    dropped, split where the reports stop for more than ``MAX_GAP_S``."""
    keep = np.ones(len(r.t_s), bool)
    last = 0
    origin = Origin(float(r.lat_deg[0]), float(r.lon_deg[0])) if len(r.t_s) else None
    for k in range(1, len(r.t_s)):
        dt = r.t_s[k] - r.t_s[last]
        same = r.lat_deg[k] == r.lat_deg[last] and r.lon_deg[k] == r.lon_deg[last]
        n0, e0, _ = geodetic_to_ned(origin, r.lat_deg[last], r.lon_deg[last], 0.0)
        n1, e1, _ = geodetic_to_ned(origin, r.lat_deg[k], r.lon_deg[k], 0.0)
        jump = dt > 0 and math.hypot(n1 - n0, e1 - e0) / dt > MAX_SPEED_MPS and dt < MAX_GAP_S
        if same or dt <= 0 or jump:
            keep[k] = False
        else:
            last = k
    idx = np.nonzero(keep)[0]
    runs = np.split(idx, np.nonzero(np.diff(r.t_s[idx]) > MAX_GAP_S)[0] + 1)
    return [_take(r, run) for run in runs if len(run) >= 3]


def _take(r: Recorded, k: np.ndarray) -> Recorded:
    cols = ("t_s", "lat_deg", "lon_deg", "alt_m", "gs_mps", "track_rad", "vrate_mps")
    return Recorded(r.icao24, r.callsign, r.kind, *(getattr(r, c)[k] for c in cols), r.source)


def smooth(r: Recorded) -> np.ndarray:
    """A flyable track on a 1 s grid from the first fix: (T, 3) NED [m] about the
    first fix. The integrated velocity, pulled onto the fixes."""
    origin = Origin(float(r.lat_deg[0]), float(r.lon_deg[0]))
    n, e, _ = geodetic_to_ned(origin, r.lat_deg, r.lon_deg, 0.0)
    fixes = np.stack([n, e, -r.alt_m], -1)
    t = np.arange(0.0, r.t_s[-1] - r.t_s[0] + 1e-9, 1.0)
    tf = r.t_s - r.t_s[0]
    # The track angle on the circle (a track crossing north must not swing through south).
    c = np.interp(t, tf, np.cos(r.track_rad))
    s = np.interp(t, tf, np.sin(r.track_rad))
    gs = np.interp(t, tf, r.gs_mps)
    norm = np.maximum(np.hypot(c, s), 1e-9)
    vel = np.stack([gs * c / norm, gs * s / norm, -np.interp(t, tf, r.vrate_mps)], -1)
    dr = np.concatenate(
        [np.zeros((1, 3)), np.cumsum((vel[1:] + vel[:-1]) / 2, 0)]
    )  # trapezoid, dt 1 s
    offsets = fixes - np.stack([np.interp(tf, t, dr[:, k]) for k in range(3)], -1)
    w = np.exp(-0.5 * ((t[:, None] - tf[None, :]) / SMOOTH_S) ** 2)  # (T, fixes)
    pull = (w @ offsets) / np.maximum(w.sum(1), 1e-12)[:, None]
    return dr + pull


def pieces(
    records: list[Recorded], length_s: float = PIECE_S, stride_s: float = 30.0
) -> list[Piece]:
    """Every window of ``length_s`` (each ``stride_s``) of the cleaned, smoothed
    tracks that is low and slow throughout."""
    out = []
    n = int(length_s) + 1
    for r in records:
        for run in clean(r):
            track = smooth(run)
            grid, tf = np.arange(len(track)), run.t_s - run.t_s[0]
            alt, gs = np.interp(grid, tf, run.alt_m), np.interp(grid, tf, run.gs_mps)
            for k in range(0, len(track) - n + 1, int(stride_s)):
                p = track[k : k + n]
                step = np.diff(p, axis=0)  # per second: the velocity [m/s]
                speed = np.hypot(step[:, 0], step[:, 1])
                if alt[k : k + n].max() > LOW_M or speed.max() > SLOW_MPS or speed.min() < 5.0:
                    continue
                if speed.max() > 1.3 * gs[k : k + n].max() + 5.0:  # not flyable as reported
                    continue
                heading = np.unwrap(np.arctan2(step[:, 1], step[:, 0]))
                turns = np.ptp(heading) >= TURN_RAD
                climbs = np.ptp(p[:, 2]) >= CLIMB_M
                out.append(
                    Piece(r.kind, r.icao24, run.callsign, p - p[0], bool(turns or climbs), r.source)
                )
    return out


def encounter_doc(
    piece: Piece, rng: np.random.Generator, name: str, adsb_out: bool, wind: dict | None = None
) -> tuple[dict, np.ndarray]:
    """The scenario document and the intruder's track rows (t_s, north, east, alt)
    of one draw: the UAV flies straight at ``UAV_SPEED_MPS`` and meets the piece at
    a random time, from a random bearing, with small random offsets. In ``wind`` (a
    scenario's ``wind``) the UAV's path is stretched along its course to meet it at
    the same time (``generate.wind_stretch``); the track is a ground path, unchanged."""
    t_meet = rng.uniform(*MEET_S)
    bearing = rng.uniform(0, 2 * math.pi)
    side = rng.uniform(*MISS_M) * rng.choice([-1, 1])
    dz = rng.uniform(*MISS_VERTICAL_M)
    k = round(t_meet)
    at = piece.ned[k]
    # The meeting point is the origin; the intruder's height there is the UAV's + dz.
    shift = np.array([-at[0], -at[1], -at[2] - UAV_HEIGHT_M - dz])
    ned = piece.ned + shift
    ned[:, 0] += side * -math.sin(bearing)
    ned[:, 1] += side * math.cos(bearing)
    t = np.arange(len(ned), dtype=float)
    # Placed as the generator places its aircraft: under the follower's speed law it
    # is at the meeting point at t_meet (``generate._start_for``).
    before, _ = _start_for(UAV_SPEED_MPS, t_meet, BEYOND_M, Limits.v_min_mps)
    w_ne = None if wind is None else wind_ne(wind["speed_mps"], wind["from_deg"])
    stretch = wind_stretch(UAV_SPEED_MPS, bearing, w_ne)
    heading = np.array([math.cos(bearing), math.sin(bearing)]) * stretch
    start, target = -before * heading, BEYOND_M * heading
    manoeuvre = "manoeuvring" if piece.manoeuvring else "straight"
    intruder = "adsb-out" if adsb_out else "dark"
    doc = {
        "format": FORMAT,
        "name": name,
        "description": f"recorded: {piece.kind or 'recorded'}, radar+adsb vs {intruder}, conflict",
        "duration_s": DURATION_S,
        **({"wind": wind} if wind is not None else {}),
        "aircraft": [
            {"id": "uav",
             "start": {"north_m": round(float(start[0]), 2), "east_m": round(float(start[1]), 2),
                       "alt_m": UAV_HEIGHT_M, "airspeed_mps": UAV_SPEED_MPS,
                       "heading_deg": round(math.degrees(crab_heading(UAV_SPEED_MPS, bearing,
                                                                      w_ne)), 3)},
             "target": {"north_m": round(float(target[0]), 2), "east_m": round(float(target[1]), 2),
                        "alt_m": UAV_HEIGHT_M},
             "sensors": ["radar", "adsb"]},
            {"id": piece.callsign or piece.icao24, "track": {"file": f"{name}.csv"},
             "avoidance": False, "adsb_out": adsb_out},
        ],
    }  # fmt: skip
    note = (f"# {manoeuvre} {piece.kind} {piece.callsign or piece.icao24} ({piece.icao24}) "
            f"from {Path(piece.source).name}\n")  # fmt: skip
    rows = np.column_stack([t, ned[:, 0], ned[:, 1], -ned[:, 2]])
    return doc | {"_note": note}, rows


_SOURCE = re.compile(r"^# .* from (\S+)$")


def source_recording(path: Path) -> str | None:
    """The recording (file name) an encounter of ``generate`` was cut from, read from
    its first line; None for any other scenario file."""
    with open(path) as f:
        m = _SOURCE.match(f.readline().rstrip("\n"))
    return m.group(1) if m else None


def generate(paths: list[str | Path], count: int, seed: int, out: Path, prefix: str = "rec",
             adsb_out: float = 0.5, manoeuvring: float = 0.7,
             wind_mps: float = 0.0) -> list[Path]:  # fmt: skip
    """``count`` encounters from the recordings at ``paths``, each an NMAC without
    avoidance, into ``out`` (``<prefix>-NNNNN.yaml`` and its track ``.csv``). A
    fraction ``adsb_out`` of the intruders broadcast ADS-B; ``manoeuvring`` of the
    pieces drawn turn or climb (where the recordings have both). Draws are checked
    in batches, in the order drawn, so the set depends on the seed alone."""
    import tempfile

    from fisra_companion.fasttime.evaluate import run_scenarios
    from fisra_companion.formats.recordings import read
    from fisra_companion.formats.scenario import load_scenario

    found = pieces([r for p in paths for r in read(p)])
    if not found:
        raise ValueError("no low, slow pieces in the recordings")
    groups = [[p for p in found if p.manoeuvring], [p for p in found if not p.manoeuvring]]
    rng = np.random.default_rng(seed)
    wind_rng = np.random.default_rng([seed, WIND_STREAM])  # the same draws with or without
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for _ in range(50):  # batches of draws; a set that needs more is refused
        draws = []
        for k in range(max(2 * (count - len(written)), 8)):
            group = (
                groups[0]
                if (groups[0] and rng.random() < manoeuvring) or not groups[1]
                else groups[1]
            )
            piece = group[int(rng.integers(len(group)))]
            draws.append(encounter_doc(piece, rng, f"draw-{k:05d}", bool(rng.random() < adsb_out),
                                       draw_wind(wind_rng, wind_mps)))  # fmt: skip
        with tempfile.TemporaryDirectory() as tmp:
            scs = [load_scenario(_write(Path(tmp), d["name"], dict(d), rows)) for d, rows in draws]
            results, _ = run_scenarios(scs)  # without avoidance: is each a conflict?
        for (doc, rows), res in zip(draws, results, strict=True):
            if res["nmac"] and len(written) < count:
                name = f"{prefix}-{len(written):05d}"
                doc["name"], doc["aircraft"][1]["track"]["file"] = name, f"{name}.csv"
                written.append(_write(out, name, doc, rows))
        if len(written) == count:
            return written
    raise ValueError(f"only {len(written)} of {count} draws were NMACs without avoidance")


def _write(out: Path, name: str, doc: dict, rows: np.ndarray) -> Path:
    doc = dict(doc)
    note = doc.pop("_note")
    with open(out / f"{name}.csv", "w") as f:
        f.write("t_s,north_m,east_m,alt_m\n")
        f.writelines(f"{r[0]:.1f},{r[1]:.2f},{r[2]:.2f},{r[3]:.2f}\n" for r in rows)
    path = out / f"{name}.yaml"
    path.write_text(note + yaml.safe_dump(doc, sort_keys=False, width=110))
    return path
