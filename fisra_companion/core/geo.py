"""Geodetic <-> local NED around an origin, for the MAVLink edges (SITL and service).

A local-tangent (equirectangular) approximation with the WGS-84 radii of
curvature at the origin: exact inverses of each other, and within 0.1 m of
the ellipsoid over the few kilometres of an encounter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_A = 6378137.0  # WGS-84 semi-major axis [m]
_E2 = 6.69437999014e-3  # first eccentricity squared


@dataclass(frozen=True)
class Origin:
    lat_deg: float
    lon_deg: float
    alt_m: float = 0.0  # AMSL of the local frame's zero height [m]

    @property
    def radii(self) -> tuple[float, float]:
        """(meridian, prime-vertical x cos(lat)) metres per radian."""
        phi = math.radians(self.lat_deg)
        w = math.sqrt(1 - _E2 * math.sin(phi) ** 2)
        return _A * (1 - _E2) / w**3, _A / w * math.cos(phi)


DEFAULT_ORIGIN = Origin(-35.363262, 149.165237, 584.0)  # ArduPilot's SITL home (CMAC)


def ned_to_geodetic(origin: Origin, north_m, east_m, down_m):
    """(lat_deg, lon_deg, alt_m AMSL) of local NED points."""
    r_m, r_e = origin.radii
    lat = origin.lat_deg + np.degrees(np.asarray(north_m) / r_m)
    lon = origin.lon_deg + np.degrees(np.asarray(east_m) / r_e)
    return lat, lon, origin.alt_m - np.asarray(down_m)


def geodetic_to_ned(origin: Origin, lat_deg, lon_deg, alt_m):
    """Local NED [m] of geodetic points (alt AMSL)."""
    r_m, r_e = origin.radii
    north = np.radians(np.asarray(lat_deg) - origin.lat_deg) * r_m
    east = np.radians(np.asarray(lon_deg) - origin.lon_deg) * r_e
    return north, east, origin.alt_m - np.asarray(alt_m)
