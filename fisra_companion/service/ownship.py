"""The ownship estimate from the autopilot's telemetry, in a local NED frame
anchored at the first good fix; whether that fix can be trusted, from the
autopilot's own word (``PositionStatus``); and the mission target remembered
from NAV_CONTROLLER_OUTPUT while the autopilot flies its mission."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from fisra_companion.core.dynamics import State
from fisra_companion.core.geo import Origin, geodetic_to_ned, ned_to_geodetic

# EKF_STATUS_REPORT (ArduPilot) and ESTIMATOR_STATUS (PX4) share these bits.
POS_HORIZ_ABS = 16  # EKF_POS_HORIZ_ABS / ESTIMATOR_POS_HORIZ_ABS
UNINITIALIZED = 1024  # EKF_UNINITIALIZED (ArduPilot only)
FIX_3D = 3  # GPS_RAW_INT fix_type: GPS_FIX_TYPE_3D_FIX and better
# Autopilots that report none of these: the fix is trusted after this many
# consecutive plausible fixes, each consistent with the one before (1 s at 10 Hz).
FALLBACK_FIXES = 10
# Fixes that contradict the reference but agree with each other, this many in a
# row, replace it: the jump check must never latch onto a bad reference.
JUMP_CONFIRM = 5
# The ownship's recent fixes and attitudes are kept this long [s, vehicle time], so
# that a radar track is placed from the pose it was measured in (``pose_at``).
POSE_HISTORY_S = 5.0
# A measurement this much newer than the latest fix is still placed, on the fix
# extrapolated [s]: the radar's scan may come a step before the fix.
POSE_AHEAD_S = 0.5


@dataclass
class PositionStatus:
    """What the autopilot says of its position estimate. ``None``: never reported."""

    estimator_ok: bool | None = None  # absolute horizontal position, initialised
    gps_fix_type: int | None = None
    home: bool = False  # HOME_POSITION seen: with a 3D fix, the position is good

    def word(self) -> bool | None:
        """The autopilot's word on its fixes: True when its estimator has an absolute
        horizontal position, or its GPS a 3D fix and it has set home (ArduPlane's
        position before its EKF aligns: 9 s to 21 s after boot in the recording);
        False when what it reports rules that out; None when it reports nothing that
        decides (no estimator, no home, and no GPS or a GPS with a 3D fix)."""
        gps_ok = self.gps_fix_type is None or self.gps_fix_type >= FIX_3D
        if self.estimator_ok or (self.home and gps_ok):
            return True
        if self.estimator_ok is False or not gps_ok:
            return False
        return None

    def valid(self, streak: int) -> bool:
        """Whether fixes may be used: the autopilot's word, else (an autopilot that
        says nothing) FALLBACK_FIXES consecutive consistent fixes (``streak``)."""
        word = self.word()
        return word if word is not None else streak >= FALLBACK_FIXES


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
    streak: int = 0  # consecutive accepted fixes
    resets: int = 0  # references replaced by consistent contradicting fixes
    _contradicting: list = field(default_factory=list)  # (lat, lon, t_s) since the last accepted
    _fixes: deque = field(default_factory=deque)  # (t_s, north, east, down) [s, m]
    _attitudes: deque = field(default_factory=deque)  # (t_s, yaw, pitch, roll) [s, rad]

    def accept_fix(
        self, lat_deg, lon_deg, rel_alt_m, vel_ned, t_s: float, wall_s: float, v_max_mps: float
    ) -> tuple[str, str] | None:
        """Update from GLOBAL_POSITION_INT; returns (reason, detail) of a rejection,
        or None. The reason is one of a few fixed strings (a counter key)."""
        if not (-90 <= lat_deg <= 90 and -180 <= lon_deg <= 180) or (lat_deg == 0 and lon_deg == 0):
            return self._reject("lat/lon out of range or 0/0", f"{lat_deg:.7f}, {lon_deg:.7f}")
        if not all(math.isfinite(x) for x in (*vel_ned, rel_alt_m)) or abs(rel_alt_m) > 20000:
            return self._reject("altitude or velocity not plausible", f"alt {rel_alt_m} m")
        if self.origin is None:
            self.origin = Origin(lat_deg, lon_deg, 0.0)
        n, e, _ = geodetic_to_ned(self.origin, lat_deg, lon_deg, 0.0)
        if self.fix_wall_s is not None:
            dt = max(t_s - self.vehicle_time_s, 0.0)
            jump = math.hypot(float(n) - self.north_m, float(e) - self.east_m)
            if jump > _jump_limit(v_max_mps, dt):
                if not self._confirms(lat_deg, lon_deg, t_s, v_max_mps):
                    return self._reject("position jumped", f"{jump:.0f} m in {dt:.2f} s")
                # Consistent fixes contradict the reference: it was the bad one.
                self.resets += 1
                self.origin = Origin(lat_deg, lon_deg, 0.0)
                n, e = 0.0, 0.0
                self._fixes.clear()  # in the old frame
        self._contradicting.clear()
        self.streak += 1
        self.north_m, self.east_m, self.alt_m = float(n), float(e), rel_alt_m
        self.vel_ned = tuple(float(v) for v in vel_ned)
        self.vehicle_time_s = t_s
        self.fix_wall_s = wall_s
        _remember(self._fixes, (t_s, self.north_m, self.east_m, -rel_alt_m))
        return None

    def set_attitude(
        self, t_s: float, roll: float, pitch: float, yaw: float, roll_rate: float
    ) -> None:
        """From ATTITUDE [s, rad, rad/s]; remembered for ``pose_at``."""
        self.roll_rad, self.pitch_rad, self.yaw_rad, self.roll_rate = roll, pitch, yaw, roll_rate
        _remember(self._attitudes, (t_s, yaw, pitch, roll))

    def pose_at(self, t_s: float) -> tuple[np.ndarray, float, float, float] | None:
        """The ownship's NED position [m] and yaw, pitch, roll [rad] at vehicle time
        ``t_s``, interpolated between the fixes and attitudes around it; None when it
        is older than the history or more than POSE_AHEAD_S newer than the latest fix.

        A body-frame measurement must be turned and placed with the pose it was taken
        in: a companion that ran behind placed radar tracks from its latest pose,
        and while the ownship turned they circled it at its own turn rate."""
        if not self._fixes or not self._attitudes:
            return None
        fixes, atts = np.array(self._fixes), np.array(self._attitudes)
        oldest = max(fixes[0, 0], atts[0, 0])
        if not oldest - 1e-6 <= t_s <= fixes[-1, 0] + POSE_AHEAD_S:
            return None
        if t_s > fixes[-1, 0]:  # a little ahead: the latest fix, flown on at its velocity
            pos = fixes[-1, 1:] + np.array(self.vel_ned) * (t_s - fixes[-1, 0])
        else:
            pos = np.array([np.interp(t_s, fixes[:, 0], fixes[:, k]) for k in (1, 2, 3)])
        yaw = float(np.interp(t_s, atts[:, 0], np.unwrap(atts[:, 1])))
        pitch, roll = (float(np.interp(t_s, atts[:, 0], atts[:, k])) for k in (2, 3))
        return pos, yaw, pitch, roll

    def _reject(self, reason: str, detail: str) -> tuple[str, str]:
        self.rejected_fixes += 1
        self.streak = 0
        return reason, detail

    def _confirms(self, lat_deg, lon_deg, t_s: float, v_max_mps: float) -> bool:
        """Whether this contradicting fix makes JUMP_CONFIRM in a row that agree with
        each other (each within the jump limit of the one before)."""
        run = self._contradicting
        if run:
            lat0, lon0, t0 = run[-1]
            n, e, _ = geodetic_to_ned(Origin(lat0, lon0, 0.0), lat_deg, lon_deg, 0.0)
            if math.hypot(float(n), float(e)) > _jump_limit(v_max_mps, max(t_s - t0, 0.0)):
                run.clear()
        run.append((lat_deg, lon_deg, t_s))
        return len(run) >= JUMP_CONFIRM

    def forget(self) -> None:
        """Drop the reference (the autopilot says its position is not valid)."""
        self.origin, self.fix_wall_s, self.streak = None, None, 0
        self._contradicting.clear()
        self._fixes.clear()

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

    def lat_lon(self) -> tuple[float, float] | None:
        """Where the ownship is [deg], once it has a fix."""
        if self.origin is None:
            return None
        lat, lon, _ = ned_to_geodetic(self.origin, self.north_m, self.east_m, 0.0)
        return float(lat), float(lon)


def _remember(history: deque, sample: tuple) -> None:
    """Append ``sample`` (its time first) and drop what is older than POSE_HISTORY_S;
    a time that goes back (a reboot, a replayed log) starts the history again."""
    if history and sample[0] < history[-1][0]:
        history.clear()
    history.append(sample)
    while history[0][0] < sample[0] - POSE_HISTORY_S:
        history.popleft()


def _jump_limit(v_max_mps: float, dt_s: float) -> float:
    """The largest plausible move between two fixes dt_s apart [m]."""
    return 2.0 * v_max_mps * dt_s + 30.0
