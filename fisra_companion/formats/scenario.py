"""Scenario files, format ``fisra-scenario/1`` (SPEC §3).

Loading is strict: an unknown key is an error, and every error names the
file, the key path and what was expected. Angles in the file are degrees,
heights are up positive; the loaded dataclasses are SI and radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fisra_companion.core.dynamics import Limits, State
from fisra_companion.core.follower import speed_gain
from fisra_companion.core.units import DEG
from fisra_companion.formats.schema import FileFormatError, Node, load_yaml

FORMAT = "fisra-scenario/1"
DEFAULT_DT_S = 0.05
SENSORS = ("radar", "adsb")

_TOP_KEYS = {"format", "name", "duration_s", "dt_s", "origin", "aircraft", "description"}
_AIRCRAFT_KEYS = {
    "id", "start", "target", "avoidance", "adsb_out", "sensors", "v_opt_mps", "sysid",
    "v_min_mps", "v_max_mps", "bank_max_deg", "climb_max_mps",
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


@dataclass(frozen=True)
class Scenario:
    name: str
    duration_s: float
    aircraft: tuple[AircraftSpec, ...]
    dt_s: float = DEFAULT_DT_S
    origin: Origin | None = None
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
        ac = self.aircraft
        return Limits(
            v_min_mps=np.array([a.v_min_mps for a in ac]),
            v_max_mps=np.array([a.v_max_mps for a in ac]),
            bank_max_rad=np.array([a.bank_max_rad for a in ac]),
            gamma_max_rad=np.full(len(ac), Limits.gamma_max_rad),
            climb_max_mps=np.array([a.climb_max_mps for a in ac]),
        )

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


def _aircraft(node: Node) -> AircraftSpec:
    node.mapping(_AIRCRAFT_KEYS)
    start = node["start"].mapping(_START_KEYS)
    sensors_node = node.get("sensors", ["radar"])
    sensors = tuple(s.string(list(SENSORS)) for s in sensors_node.list())
    spec = AircraftSpec(
        id=node["id"].string(),
        start_ned=_position(start, _START_KEYS),
        start_airspeed_mps=start["airspeed_mps"].number(positive=True),
        start_heading_rad=start["heading_deg"].number() * DEG,
        target_ned=_position(node["target"], _TARGET_KEYS),
        avoidance=node.get("avoidance", True).boolean(),
        adsb_out=node.get("adsb_out", True).boolean(),
        sensors=sensors,
        v_opt_mps=node["v_opt_mps"].number(positive=True) if node.has("v_opt_mps") else None,
        sysid=node["sysid"].integer(minimum=1) if node.has("sysid") else None,
        v_min_mps=node.get("v_min_mps", AircraftSpec.v_min_mps).number(positive=True),
        v_max_mps=node.get("v_max_mps", AircraftSpec.v_max_mps).number(positive=True),
        bank_max_rad=node.get("bank_max_deg", 45.0).number(positive=True) * DEG,
        climb_max_mps=node.get("climb_max_mps", AircraftSpec.climb_max_mps).number(positive=True),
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


def parse_scenario(root: Node) -> Scenario:
    """Validate a parsed document and build the ``Scenario``."""
    root.mapping(_TOP_KEYS)
    fmt = root["format"]
    if fmt.value != FORMAT:
        raise fmt.error(f"expected {FORMAT!r}, got {fmt.value!r}")
    aircraft_nodes = root["aircraft"].list()
    if not aircraft_nodes:
        raise root["aircraft"].error("expected at least one aircraft")
    aircraft = tuple(_aircraft(n) for n in aircraft_nodes)
    seen: set[str] = set()
    for node, spec in zip(aircraft_nodes, aircraft, strict=True):
        if spec.id in seen:
            raise node["id"].error(f"duplicate aircraft id {spec.id!r}")
        seen.add(spec.id)
    origin = None
    if root.has("origin"):
        o = root["origin"].mapping(_ORIGIN_KEYS)
        lat, lon = o["lat_deg"].number(), o["lon_deg"].number()
        if not -90 <= lat <= 90:
            raise o["lat_deg"].error(f"expected a latitude in [-90, 90], got {lat}")
        if not -180 <= lon <= 180:
            raise o["lon_deg"].error(f"expected a longitude in [-180, 180], got {lon}")
        origin = Origin(lat, lon, o.get("alt_m", 0.0).number())
    dt_s = root.get("dt_s", DEFAULT_DT_S).number(positive=True)
    if dt_s > 0.1:
        raise root["dt_s"].error(f"expected a step of at most 0.1 s (10 Hz output), got {dt_s}")
    return Scenario(
        name=root["name"].string(),
        duration_s=root["duration_s"].number(positive=True),
        aircraft=aircraft,
        dt_s=dt_s,
        origin=origin,
        source=root.source,
        description=root["description"].string() if root.has("description") else "",
    )


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario file. Raises ``FileFormatError`` (one line)."""
    return parse_scenario(load_yaml(path))


__all__ = ["FORMAT", "AircraftSpec", "FileFormatError", "Origin", "Scenario", "load_scenario"]
