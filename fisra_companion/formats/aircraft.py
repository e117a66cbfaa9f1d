"""Aircraft response profiles, format ``fisra-aircraft/1`` (docs/dynamics.md).

A profile is the point-mass model's limits and inner-loop gains for one aircraft
and autopilot, fitted by ``fisra fit-aircraft`` to its recorded responses to
GUIDED commands. Scenarios (``aircraft_profile``), ``fisra eval``, ``fisra
train``, ``fisra sweep`` and ``fisra-sitl`` (``--aircraft``) name one, by a
shipped name (``configs/aircraft/<name>.yaml``) or a path.

Angles in the file are degrees; the loaded dataclasses are SI and radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np
import yaml

from fisra_companion.core.dynamics import Gains, Limits
from fisra_companion.core.units import DEG
from fisra_companion.formats.resources import config_path
from fisra_companion.formats.schema import FileFormatError, Node, load_yaml

FORMAT = "fisra-aircraft/1"
_TOP_KEYS = {"format", "name", "description", "source", "limits", "gains", "fit"}
# File key -> (Limits field, scale to SI).
_LIMITS = {
    "v_min_mps": ("v_min_mps", 1.0),
    "v_max_mps": ("v_max_mps", 1.0),
    "bank_max_deg": ("bank_max_rad", DEG),
    "gamma_max_deg": ("gamma_max_rad", DEG),
    "climb_max_mps": ("climb_max_mps", 1.0),
    "accel_max_mps2": ("accel_max_mps2", 1.0),
    "decel_max_mps2": ("decel_max_mps2", 1.0),
}
_GAINS = {f.name for f in fields(Gains)}


@dataclass(frozen=True)
class AircraftProfile:
    name: str
    limits: Limits = Limits()
    gains: Gains = Gains()
    description: str = ""
    source: str = ""  # the recording it was fitted to
    fit: dict = field(default_factory=dict, compare=False)  # the fit's per-step table


GENERIC = AircraftProfile("generic", description="the model's default limits and gains")


def load_aircraft(name_or_path: str | Path, relative_to: Path | None = None) -> AircraftProfile:
    """A shipped profile by name (``arduplane``, ``generic``) or a profile file;
    a relative path is taken from ``relative_to`` (a scenario's folder) if given."""
    text = str(name_or_path)
    if text == GENERIC.name:
        return GENERIC
    p = Path(text)
    if p.suffix not in (".yaml", ".yml"):
        shipped = config_path(f"aircraft/{text}.yaml")
        if not shipped.exists():
            raise FileFormatError(
                f"aircraft profile {text!r}: expected a shipped name "
                f"({', '.join(shipped_names())}) or a .yaml file"
            )
        p = shipped
    elif relative_to is not None and not p.is_absolute():
        p = relative_to / p
    return parse(load_yaml(p))


def parse_text(text: str, source: str | Path) -> AircraftProfile:
    return parse(Node(yaml.safe_load(text), str(source)))


def shipped_names() -> list[str]:
    folder = config_path("aircraft")
    return [GENERIC.name, *sorted(f.stem for f in folder.glob("*.yaml"))]


def parse(doc: Node) -> AircraftProfile:
    doc.mapping(_TOP_KEYS)
    fmt = doc["format"].string()
    if fmt != FORMAT:
        raise doc["format"].error(f"expected {FORMAT!r}, got {fmt!r}")
    lim = doc.get("limits", {}).mapping(set(_LIMITS))
    limits = Limits(**{
        attr: lim[key].number(positive=True) * scale
        for key, (attr, scale) in _LIMITS.items() if lim.has(key)
    })  # fmt: skip
    if limits.v_min_mps >= limits.v_max_mps:
        raise lim.error(f"expected v_min_mps < v_max_mps, got {limits.v_min_mps} and {limits.v_max_mps}")  # fmt: skip
    g = doc.get("gains", {}).mapping(_GAINS)
    gains = Gains(**{
        k: g[k].number(minimum=0.0) if k == "energy_share" else g[k].number(positive=True)
        for k in _GAINS if g.has(k)
    })  # fmt: skip
    if gains.energy_share > 1.0:
        raise g["energy_share"].error(f"expected a share in [0, 1], got {gains.energy_share}")
    return AircraftProfile(
        name=doc["name"].string(),
        limits=limits,
        gains=gains,
        description=doc.get("description", "").string(),
        source=doc.get("source", "").string(),
        fit=doc.get("fit", {}).mapping().value,
    )


def dump(profile: AircraftProfile) -> str:
    """The profile as ``fisra-aircraft/1`` YAML (numbers rounded for reading)."""
    lim = profile.limits
    doc = {
        "format": FORMAT,
        "name": profile.name,
        "description": profile.description,
        "source": profile.source,
        "limits": {
            key: round(float(getattr(lim, attr)) / scale, 4)
            for key, (attr, scale) in _LIMITS.items()
            if np.isfinite(getattr(lim, attr))
        },  # fmt: skip  (unbounded: left out)
        "gains": {f.name: round(float(getattr(profile.gains, f.name)), 4) for f in fields(Gains)},
        "fit": profile.fit,
    }
    return yaml.safe_dump(doc, sort_keys=False, width=100)


def write(profile: AircraftProfile, path: str | Path) -> Path:
    path = Path(path)
    path.write_text(dump(profile))
    return path
