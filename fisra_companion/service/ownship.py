"""The ownship estimate from the autopilot's telemetry, in a local NED frame
anchored at the first good fix; and the mission target remembered from
NAV_CONTROLLER_OUTPUT while the autopilot flies its mission."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fisra_companion.core.dynamics import State
from fisra_companion.geo import Origin, geodetic_to_ned


@dataclass
class Ownship:
    origin: Origin | None = None
    north_m: float = 0.0
    east_m: float = 0.0
    alt_m: float = 0.0  # above home (relative_alt)
    vel_ned: tuple[float, float, float] = (0.0, 0.0, 0.0)
    airspeed_mps: float | None = None
    roll_rad: float = 0.0
    pitch_rad: float = 0.0
    yaw_rad: float = 0.0
    roll_rate: float = 0.0
    mode: int | None = None
    armed: bool = False
    vehicle_time_s: float = 0.0  # from time_boot_ms
    fix_wall_s: float | None = None  # wall time of the last accepted fix
    target_ne: tuple[float, float] | None = None  # the mission waypoint, local NED
    target_alt_m: float | None = None
    rejected_fixes: int = 0

    def accept_fix(
        self, lat_deg, lon_deg, rel_alt_m, vel_ned, t_s: float, wall_s: float, v_max_mps: float
    ) -> str | None:
        """Update from GLOBAL_POSITION_INT; returns why a fix was rejected, or None."""
        if not (-90 <= lat_deg <= 90 and -180 <= lon_deg <= 180) or (lat_deg == 0 and lon_deg == 0):
            self.rejected_fixes += 1
            return "lat/lon out of range or 0/0"
        if not all(math.isfinite(x) for x in (*vel_ned, rel_alt_m)) or abs(rel_alt_m) > 20000:
            self.rejected_fixes += 1
            return "altitude or velocity not plausible"
        if self.origin is None:
            self.origin = Origin(lat_deg, lon_deg, 0.0)
        n, e, _ = geodetic_to_ned(self.origin, lat_deg, lon_deg, 0.0)
        if self.fix_wall_s is not None:
            dt = max(t_s - self.vehicle_time_s, 0.0)
            jump = math.hypot(float(n) - self.north_m, float(e) - self.east_m)
            if jump > 2.0 * v_max_mps * dt + 30.0:
                self.rejected_fixes += 1
                return f"position jumped {jump:.0f} m in {dt:.2f} s"
        self.north_m, self.east_m, self.alt_m = float(n), float(e), rel_alt_m
        self.vel_ned = tuple(float(v) for v in vel_ned)
        self.vehicle_time_s = t_s
        self.fix_wall_s = wall_s
        return None

    def ground_speed(self) -> float:
        return math.hypot(self.vel_ned[0], self.vel_ned[1])

    def remember_target(self, bearing_deg: float, wp_dist_m: float, alt_error_m: float) -> None:
        b = math.radians(bearing_deg)
        self.target_ne = (
            self.north_m + wp_dist_m * math.cos(b),
            self.east_m + wp_dist_m * math.sin(b),
        )
        self.target_alt_m = self.alt_m + alt_error_m

    def state(self) -> State:
        """The core's (1,)-shaped state. gamma from the velocity (no wind)."""
        speed = max(self.airspeed_mps or math.hypot(*self.vel_ned), 1.0)
        gamma = math.asin(max(-1.0, min(1.0, -self.vel_ned[2] / speed)))
        return State.from_arrays(
            p_n=[self.north_m], p_e=[self.east_m], p_d=[-self.alt_m], v_a=[speed], psi=[self.yaw_rad],
            gamma=[gamma], phi=[self.roll_rad], phi_dot=[self.roll_rate],
        )  # fmt: skip

    def position_ned(self) -> np.ndarray:
        return np.array([self.north_m, self.east_m, -self.alt_m])
