"""Scenario files, format ``fisra-scenario/1`` (SPEC §3).

Loading is strict: an unknown key is an error, and every error names the
file, the key path and what was expected. Angles in the file are degrees,
heights are up positive; the loaded dataclasses are SI and radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from itertools import takewhile
from pathlib import Path

import numpy as np

from fisra_companion.core import tracks
from fisra_companion.core.dynamics import Gains, Limits, State
from fisra_companion.core.follower import speed_gain
from fisra_companion.core.units import DEG
from fisra_companion.core.wind import wind_ne
from fisra_companion.formats.aircraft import AircraftProfile, load_aircraft
from fisra_companion.formats.schema import FileFormatError, Node, load_yaml
from fisra_companion.formats.trajectory import read_track

FORMAT = "fisra-scenario/1"
DEFAULT_DT_S = 0.05
SENSORS = ("radar", "adsb")

_TOP_KEYS = {"format", "name", "duration_s", "dt_s", "origin", "aircraft", "description", "wind"}
_WIND_KEYS = {"speed_mps", "from_deg"}
MAX_WIND_MPS = 60.0  # beyond any wind a small UAV flies in: a typo, not weather
_AIRCRAFT_KEYS = {
    "id", "start", "target", "avoidance", "adsb_out", "sensors", "v_opt_mps", "sysid",
    "v_min_mps", "v_max_mps", "bank_max_deg", "climb_max_mps", "aircraft_profile", "track",
}  # fmt: skip
_START_KEYS = {"north_m", "east_m", "alt_m", "airspeed_mps", "heading_deg"}
_TARGET_KEYS = {"north_m", "east_m", "alt_m"}
_ORIGIN_KEYS = {"lat_deg", "lon_deg", "alt_m"}


@dataclass(frozen=True)
class Origin:
    """Geodetic origin of the local NED frame (for geodetic output)."""

    lat_deg: float
    lon_deg: float
    alt_m: float  # above mean sea level [m]


@dataclass(frozen=True)
class Wind:
    """A steady wind blowing FROM ``from_deg`` (true, clockwise from north) at
    ``speed_mps``, as a METAR gives it (SPEC §3)."""

    speed_mps: float = 0.0
    from_deg: float = 0.0

    def ne(self) -> np.ndarray:
        """The air's velocity over the ground (north, east) [m/s], shape (2,)."""
        return wind_ne(self.speed_mps, self.from_deg)


@dataclass(frozen=True, eq=False)
class Track:
    """A recorded track: times [s] (K,) rising strictly, NED positions [m] (K, 3)."""

    t_s: np.ndarray
    ned: np.ndarray
    source: str = ""


@dataclass(frozen=True)
class AircraftSpec:
    """One aircraft of a scenario. SI units, radians."""

    id: str
    start_ned: tuple[float, float, float]  # [m], down positive
    start_airspeed_mps: float
    start_heading_rad: float
    target_ned: tuple[float, float, float]  # [m], down positive
    avoidance: bool = True
    adsb_out: bool = True
    sensors: tuple[str, ...] = ("radar",)
    v_opt_mps: float | None = None  # default: the start airspeed
    sysid: int | None = None
    v_min_mps: float = Limits.v_min_mps
    v_max_mps: float = Limits.v_max_mps
    bank_max_rad: float = Limits.bank_max_rad
    climb_max_mps: float = Limits.climb_max_mps
    gamma_max_rad: float = Limits.gamma_max_rad
    accel_max_mps2: float = Limits.accel_max_mps2
    decel_max_mps2: float = Limits.decel_max_mps2
    gains: Gains = Gains()
    profile: str = ""  # the aircraft profile its limits and gains came from, if any
    # A recorded track it flies exactly (never avoiding); start and target are then
    # the track's position at t = 0 and its last point.
    track: Track | None = field(default=None, compare=False)

    def with_profile(self, profile: AircraftProfile) -> AircraftSpec:
        """This aircraft with the limits and gains of ``profile``."""
        lim = {f.name: float(getattr(profile.limits, f.name)) for f in fields(Limits)}
        return replace(self, **lim, gains=profile.gains, profile=profile.name)


@dataclass(frozen=True)
class Scenario:
    name: str
    duration_s: float
    aircraft: tuple[AircraftSpec, ...]
    dt_s: float = DEFAULT_DT_S
    origin: Origin | None = None
    wind: Wind = Wind()
    source: str = field(default="", compare=False)
    description: str = field(default="", compare=False)

    @property
    def n_aircraft(self) -> int:
        return len(self.aircraft)

    def initial_state(self) -> State:
        """State arrays of shape (n_aircraft,), level flight, wings level."""
        ac = self.aircraft
        return State.from_arrays(
            p_n=[a.start_ned[0] for a in ac],
            p_e=[a.start_ned[1] for a in ac],
            p_d=[a.start_ned[2] for a in ac],
            v_a=[a.start_airspeed_mps for a in ac],
            psi=[a.start_heading_rad for a in ac],
            gamma=0.0,
            phi=0.0,
            phi_dot=0.0,
        )

    def limits(self) -> Limits:
        """Per-aircraft limits, arrays of shape (n_aircraft,)."""
        return Limits(**{f.name: np.array([getattr(a, f.name) for a in self.aircraft])
                         for f in fields(Limits)})  # fmt: skip

    def gains(self) -> Gains:
        """Per-aircraft inner-loop gains, arrays of shape (n_aircraft,)."""
        return Gains(**{f.name: np.array([getattr(a.gains, f.name) for a in self.aircraft])
                        for f in fields(Gains)})  # fmt: skip

    def with_aircraft(self, profile: AircraftProfile) -> Scenario:
        """Every aircraft that avoids, and names no profile of its own, flies
        ``profile`` (``--aircraft``): the UAV, not the traffic."""
        return replace(self, aircraft=tuple(
            a.with_profile(profile) if a.avoidance and not a.profile else a for a in self.aircraft))  # fmt: skip

    def targets_ned(self) -> np.ndarray:
        """Targets, shape (n_aircraft, 3) [m]."""
        return np.array([a.target_ned for a in self.aircraft], dtype=float)

    def speed_gains(self) -> np.ndarray:
        """k_{V_a^d} of eq. 18 per aircraft [1/s]."""
        start = np.array([a.start_ned for a in self.aircraft], dtype=float)
        d0 = np.linalg.norm(self.targets_ned() - start, axis=-1)
        v_opt = [a.v_opt_mps or a.start_airspeed_mps for a in self.aircraft]
        return speed_gain(v_opt, d0)


def _position(node: Node, keys: set[str]) -> tuple[float, float, float]:
    node.mapping(keys)
    return (node["north_m"].number(), node["east_m"].number(), -node["alt_m"].number())


def _sensors(node: Node) -> tuple[str, ...]:
    return tuple(s.string(list(SENSORS)) for s in node.get("sensors", ["radar"]).list())


def _track(node: Node, origin: Origin | None, duration_s: float) -> Track:
    node.mapping({"file"})
    name = node["file"].string()
    path = Path(name)
    if not path.is_absolute() and node.source:
        path = Path(node.source).parent / path
    try:
        t, ned = read_track(path, origin, duration_s)
    except OSError as exc:
        raise node["file"].error(f"{path}: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise node["file"].error(f"{path}: {exc}") from None
    return Track(t, ned, str(path))


def _aircraft(node: Node, origin: Origin | None = None, duration_s: float = 0.0) -> AircraftSpec:
    node.mapping(_AIRCRAFT_KEYS)
    if node.has("track"):
        return _tracked(node, origin, duration_s)
    start = node["start"].mapping(_START_KEYS)
    # A profile gives the defaults; the aircraft's own limit keys still win.
    base = AircraftSpec("", (0, 0, 0), 1.0, 0.0, (0, 0, 0))
    if node.has("aircraft_profile"):
        where = Path(node.source).parent if node.source else None
        try:
            profile = load_aircraft(node["aircraft_profile"].string(), relative_to=where)
        except (FileFormatError, OSError) as exc:
            raise node["aircraft_profile"].error(str(exc)) from None
        base = base.with_profile(profile)
    spec = AircraftSpec(
        id=node["id"].string(),
        start_ned=_position(start, _START_KEYS),
        start_airspeed_mps=start["airspeed_mps"].number(positive=True),
        start_heading_rad=start["heading_deg"].number() * DEG,
        target_ned=_position(node["target"], _TARGET_KEYS),
        avoidance=node.get("avoidance", True).boolean(),
        adsb_out=node.get("adsb_out", True).boolean(),
        sensors=_sensors(node),
        v_opt_mps=node["v_opt_mps"].number(positive=True) if node.has("v_opt_mps") else None,
        sysid=node["sysid"].integer(minimum=1) if node.has("sysid") else None,
        v_min_mps=node.get("v_min_mps", base.v_min_mps).number(positive=True),
        v_max_mps=node.get("v_max_mps", base.v_max_mps).number(positive=True),
        bank_max_rad=node["bank_max_deg"].number(positive=True) * DEG
        if node.has("bank_max_deg")
        else base.bank_max_rad,
        climb_max_mps=node.get("climb_max_mps", base.climb_max_mps).number(positive=True),
        gamma_max_rad=base.gamma_max_rad,
        accel_max_mps2=base.accel_max_mps2,
        decel_max_mps2=base.decel_max_mps2,
        gains=base.gains,
        profile=base.profile,
    )
    if spec.v_min_mps >= spec.v_max_mps:
        raise node.get("v_max_mps").error(f"expected more than v_min_mps ({spec.v_min_mps})")
    if not spec.v_min_mps <= spec.start_airspeed_mps <= spec.v_max_mps:
        raise start["airspeed_mps"].error(
            f"expected a speed within [v_min_mps, v_max_mps] = "
            f"[{spec.v_min_mps}, {spec.v_max_mps}], got {spec.start_airspeed_mps}"
        )
    if spec.bank_max_rad >= 89.0 * DEG:
        raise node["bank_max_deg"].error("expected a bank limit below 89 degrees")
    return spec


def _tracked(node: Node, origin: Origin | None, duration_s: float) -> AircraftSpec:
    """An aircraft that flies a recorded track: it never avoids, and its limits do
    not apply (it is exactly on the track)."""
    for key in ("start", "target"):
        if node.has(key):
            raise node[key].error("expected no start or target beside track")
    if node.get("avoidance", True).boolean():
        raise node["track"].error("expected avoidance: false on an aircraft that flies a track")
    for key in ("v_opt_mps", "v_min_mps", "v_max_mps", "bank_max_deg", "climb_max_mps",
                "aircraft_profile"):  # fmt: skip
        if node.has(key):
            raise node[key].error("expected no performance keys beside track (it flies the track)")
    track = _track(node["track"], origin, duration_s)
    pos, vel = tracks.sample(np.array([0.0]), track.t_s, track.ned)
    speed, psi, _ = tracks.attitude(vel)
    return AircraftSpec(
        id=node["id"].string(),
        start_ned=tuple(float(x) for x in pos[0]),
        start_airspeed_mps=float(speed[0]),
        start_heading_rad=float(psi[0]),
        target_ned=tuple(float(x) for x in track.ned[-1]),
        avoidance=False,
        adsb_out=node.get("adsb_out", True).boolean(),
        sensors=_sensors(node),
        sysid=node["sysid"].integer(minimum=1) if node.has("sysid") else None,
        # Wide enough that the model's clipping never binds: the track sets the state.
        v_min_mps=tracks.MIN_SPEED_MPS,
        v_max_mps=1e6,
        track=track,
    )


def parse_scenario(root: Node) -> Scenario:
    """Validate a parsed document and build the ``Scenario``."""
    root.mapping(_TOP_KEYS)
    fmt = root["format"]
    if fmt.value != FORMAT:
        raise fmt.error(f"expected {FORMAT!r}, got {fmt.value!r}")
    origin = _origin(root)
    duration_s = root["duration_s"].number(positive=True)
    aircraft_nodes = root["aircraft"].list()
    if not aircraft_nodes:
        raise root["aircraft"].error("expected at least one aircraft")
    aircraft = tuple(_aircraft(n, origin, duration_s) for n in aircraft_nodes)
    seen: set[str] = set()
    for node, spec in zip(aircraft_nodes, aircraft, strict=True):
        if spec.id in seen:
            raise node["id"].error(f"duplicate aircraft id {spec.id!r}")
        seen.add(spec.id)
    dt_s = root.get("dt_s", DEFAULT_DT_S).number(positive=True)
    if dt_s > 0.1:
        raise root["dt_s"].error(f"expected a step of at most 0.1 s (10 Hz output), got {dt_s}")
    return Scenario(
        name=root["name"].string(),
        duration_s=duration_s,
        aircraft=aircraft,
        dt_s=dt_s,
        origin=origin,
        wind=_wind(root),
        source=root.source,
        description=root["description"].string() if root.has("description") else "",
    )


def _origin(root: Node) -> Origin | None:
    if not root.has("origin"):
        return None
    o = root["origin"].mapping(_ORIGIN_KEYS)
    lat, lon = o["lat_deg"].number(), o["lon_deg"].number()
    if not -90 <= lat <= 90:
        raise o["lat_deg"].error(f"expected a latitude in [-90, 90], got {lat}")
    if not -180 <= lon <= 180:
        raise o["lon_deg"].error(f"expected a longitude in [-180, 180], got {lon}")
    return Origin(lat, lon, o.get("alt_m", 0.0).number())


def _wind(root: Node) -> Wind:
    if not root.has("wind"):
        return Wind()
    w = root["wind"].mapping(_WIND_KEYS)
    speed = w["speed_mps"].number()
    if not 0.0 <= speed <= MAX_WIND_MPS:
        raise w["speed_mps"].error(
            f"expected a wind speed in [0, {MAX_WIND_MPS:g}] m/s, got {speed}"
        )
    return Wind(speed, w["from_deg"].number() % 360.0)


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario file. Raises ``FileFormatError`` (one line)."""
    return parse_scenario(load_yaml(path))


def name_profile(path: Path, profile: str) -> None:
    """Rewrite scenario file ``path`` so that every aircraft that avoids, flies no
    recorded track and names no profile of its own, names ``profile`` (a shipped
    name or an absolute file path; ``fisra generate --aircraft``). Leading comment
    lines are kept: they say where a recorded encounter was cut from."""
    import yaml

    text = path.read_text()
    note = "".join(takewhile(lambda line: line.startswith("#"), text.splitlines(keepends=True)))
    doc = yaml.safe_load(text)
    for a in doc["aircraft"]:
        if a.get("avoidance", True) and "track" not in a and "aircraft_profile" not in a:
            a["aircraft_profile"] = profile
    path.write_text(note + yaml.safe_dump(doc, sort_keys=False, width=110))


__all__ = ["FORMAT", "AircraftSpec", "FileFormatError", "Origin", "Scenario", "Wind",
           "load_scenario", "name_profile"]  # fmt: skip
