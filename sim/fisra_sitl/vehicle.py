"""One simulated autopilot's MAVLink side: modes, GUIDED targets, stream rates,
commands and their ACKs, with ArduPlane's rules (SPEC §4), or PX4's where the
vehicle's ``autopilot`` is ``px4`` (shared/reference/px4/: packed custom
modes, DO_SET_MODE as main and sub-mode, OFFBOARD only with a live setpoint
stream, left when the stream stops).

The vehicle's physics is not here: the SITL steps every aircraft together
with the shared dynamics core and asks each vehicle for its command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.service.modes import PX4_LOITER, PX4_MISSION, PX4_OFFBOARD, Modes

# ArduPlane custom modes (PLANE_MODE).
MANUAL, CIRCLE, FBWA, AUTO, RTL, LOITER, GUIDED = 0, 1, 5, 10, 11, 12, 15
MODE_NAMES = {0: "MANUAL", 1: "CIRCLE", 2: "STABILIZE", 5: "FBWA", 6: "FBWB", 7: "CRUISE", 10: "AUTO",
              11: "RTL", 12: "LOITER", 15: "GUIDED"}  # fmt: skip

# Streams and their REQUEST_DATA_STREAM groups; a fresh link gets 1 Hz of each.
STREAMS = {
    "HEARTBEAT": None,
    "SYS_STATUS": mav.MAV_DATA_STREAM_EXTENDED_STATUS,
    "GLOBAL_POSITION_INT": mav.MAV_DATA_STREAM_POSITION,
    "ATTITUDE": mav.MAV_DATA_STREAM_EXTRA1,
    "VFR_HUD": mav.MAV_DATA_STREAM_EXTRA2,
    "NAV_CONTROLLER_OUTPUT": mav.MAV_DATA_STREAM_EXTENDED_STATUS,
    "ADSB_VEHICLE": mav.MAV_DATA_STREAM_EXTRA3,
    "OBSTACLE_DISTANCE_3D": None,  # the radar's own rate
    "GPS_RAW_INT": mav.MAV_DATA_STREAM_EXTENDED_STATUS,
    "EKF_STATUS_REPORT": mav.MAV_DATA_STREAM_EXTRA3,
    "HOME_POSITION": None,  # once at the fix, then every 10 s
    "ESTIMATOR_STATUS": None,  # PX4's, instead of EKF_STATUS_REPORT
    "POSITION_TARGET_GLOBAL_INT": None,  # PX4's mission setpoint, instead of NAV_CONTROLLER_OUTPUT
}
# Each autopilot's own: what the other does not send.
ONLY = {"arduplane": {"EKF_STATUS_REPORT", "NAV_CONTROLLER_OUTPUT"},
        "px4": {"ESTIMATOR_STATUS", "POSITION_TARGET_GLOBAL_INT"}}  # fmt: skip
MSG_IDS = {
    "HEARTBEAT": 0, "SYS_STATUS": 1, "GLOBAL_POSITION_INT": 33, "ATTITUDE": 30, "VFR_HUD": 74,
    "NAV_CONTROLLER_OUTPUT": 62, "ADSB_VEHICLE": 246, "OBSTACLE_DISTANCE_3D": 11037,
    "GPS_RAW_INT": 24, "EKF_STATUS_REPORT": 193, "HOME_POSITION": 242, "ESTIMATOR_STATUS": 230,
    "POSITION_TARGET_GLOBAL_INT": 87,
}  # fmt: skip
DEFAULT_INTERVAL_S = {name: 1.0 for name in STREAMS} | {
    "OBSTACLE_DISTANCE_3D": 0.1,
    "HOME_POSITION": 10.0,
}
# What each mode makes the aircraft fly (the server's physics step).
BEHAVIOUR = {
    "arduplane": {
        AUTO: "mission",
        GUIDED: "guided",
        LOITER: "loiter",
        CIRCLE: "loiter",
        RTL: "rtl",
    },
    "px4": {PX4_MISSION: "mission", PX4_OFFBOARD: "guided", PX4_LOITER: "loiter"},
}
OFFBOARD_LOSS_S = 1.0  # PX4's COM_OF_LOSS_T: setpoints older than this are no stream
GUIDED_ONLY = (
    mav.MAV_CMD_GUIDED_CHANGE_SPEED,
    mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE,
    mav.MAV_CMD_GUIDED_CHANGE_HEADING,
)


# 43001's frames that ArduPlane maps to an altitude (mavlink_coordinate_frame_to_location_alt_frame):
# above home, absolute (AMSL), above terrain (flat at the origin's height here).
ALT_FRAMES = {
    mav.MAV_FRAME_GLOBAL_RELATIVE_ALT: "home", mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT: "home",
    mav.MAV_FRAME_GLOBAL: "amsl", mav.MAV_FRAME_GLOBAL_INT: "amsl",
    mav.MAV_FRAME_GLOBAL_TERRAIN_ALT: "home", mav.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT: "home",
}  # fmt: skip
MIN_HEADING_ACCEL_MPS2 = 0.05  # ArduPlane: MAX(param3, 0.05f)


@dataclass
class Guided:
    """GUIDED targets: what the plane holds. None = not commanded (loiter)."""

    heading_rad: float | None = None
    course: bool = False  # the heading is a course over the ground (HEADING_TYPE 0)
    # 43002's param3 [m/s^2]: the lateral acceleration that bounds the bank.
    heading_accel_mps2: float = MIN_HEADING_ACCEL_MPS2
    alt_m: float | None = None  # above the origin
    alt_rate_mps: float | None = None  # 43001's param3; None: the most the aircraft can
    airspeed_mps: float | None = None
    accel_mps2: float | None = None  # 43000's param3; None: the most the aircraft can
    position_ne: tuple[float, float] | None = None  # DO_REPOSITION / position targets


@dataclass
class Vehicle:
    index: int
    sysid: int
    v_min_mps: float
    v_max_mps: float
    # What it streams: like ArduPlane, SET_MESSAGE_INTERVAL for anything else is DENIED
    # (ArduPlane does not stream OBSTACLE_DISTANCE_3D: an aircraft without radar here).
    streams: frozenset[str] = frozenset(STREAMS)
    autopilot: str = "arduplane"  # arduplane | px4
    mode: int = AUTO  # the HEARTBEAT's custom_mode, in the autopilot's encoding
    guided: Guided = field(default_factory=Guided)
    loiter_centre: tuple[float, float] = (0.0, 0.0)
    interval_s: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_INTERVAL_S))
    next_due_s: dict[str, float] = field(default_factory=lambda: {n: 0.0 for n in STREAMS})
    counts: dict[str, int] = field(default_factory=dict)
    setpoint_s: float = -math.inf  # PX4: vehicle time of the last position setpoint
    notices: list[str] = field(default_factory=list)  # STATUSTEXTs to send (PX4's words)

    def __post_init__(self):
        if self.autopilot == "px4" and self.mode == AUTO:
            self.mode = PX4_MISSION

    @property
    def behaviour(self) -> str:
        """mission | guided | loiter | rtl | hold (wings level: MANUAL, FBWA, ...)."""
        return BEHAVIOUR[self.autopilot].get(self.mode, "hold")

    def offboard_live(self, t_s: float) -> bool:
        return t_s - self.setpoint_s <= OFFBOARD_LOSS_S

    def count(self, key: str) -> None:
        self.counts[key] = self.counts.get(key, 0) + 1

    # --- modes -----------------------------------------------------------------------

    def set_mode(self, mode: int, here_ne: tuple[float, float]) -> bool:
        if self.autopilot == "arduplane" and mode not in MODE_NAMES:
            return False
        behaviour = BEHAVIOUR[self.autopilot].get(mode, "hold")
        if mode != self.mode and behaviour in ("guided", "loiter"):
            self.loiter_centre = here_ne
        if behaviour == "guided" and self.behaviour != "guided" and self.autopilot == "arduplane":
            self.guided = Guided()  # entering GUIDED: loiter until told otherwise
        self.mode = mode
        return True

    def px4_set_mode(self, p: list[float], here_ne, t_s: float) -> list[int]:
        """DO_SET_MODE as PX4 answers it: the COMMAND_ACK results it sends. PX4 ACKs
        ACCEPTED at once, and then TEMPORARILY_REJECTED if the mode cannot be had."""
        mode = Modes("px4").from_set_mode(p[0], p[1], p[2])
        if mode is None:
            self.notices.append("Unsupported main mode")
            return [mav.MAV_RESULT_ACCEPTED, mav.MAV_RESULT_TEMPORARILY_REJECTED]
        if mode == PX4_OFFBOARD and not self.offboard_live(t_s):
            self.notices.append("Switching to Offboard is currently not available")
            return [mav.MAV_RESULT_ACCEPTED, mav.MAV_RESULT_TEMPORARILY_REJECTED]
        self.set_mode(mode, here_ne)
        return [mav.MAV_RESULT_ACCEPTED]

    def px4_watch_offboard(self, t_s: float, here_ne) -> None:
        """PX4 leaves OFFBOARD when the setpoint stream stops (to AUTO.LOITER here)."""
        if self.mode == PX4_OFFBOARD and not self.offboard_live(t_s):
            self.notices.append("Offboard signal lost")
            self.set_mode(PX4_LOITER, here_ne)

    # --- commands --------------------------------------------------------------------

    def command(self, cmd: int, p: list[float], here_ne, to_ne, frame: int | None = None,
                home_amsl_m: float = 0.0) -> int:  # fmt: skip
        """Apply a COMMAND_LONG/INT; returns the MAV_RESULT ArduPlane would give.
        ``p`` are params 1-7 (for COMMAND_INT, 5-7 are x, y, z already scaled);
        ``frame`` is COMMAND_INT's (None for COMMAND_LONG)."""
        if cmd in GUIDED_ONLY and self.autopilot == "px4":
            return mav.MAV_RESULT_UNSUPPORTED  # ArduPlane's commands
        if cmd in GUIDED_ONLY and self.mode != GUIDED:
            return mav.MAV_RESULT_FAILED
        if cmd in GUIDED_ONLY:
            return self._guided_command(cmd, p, frame, home_amsl_m)
        if cmd == mav.MAV_CMD_DO_SET_MODE:
            return (
                mav.MAV_RESULT_ACCEPTED
                if self.set_mode(int(p[1]), here_ne)
                else mav.MAV_RESULT_DENIED
            )
        if cmd == mav.MAV_CMD_DO_REPOSITION:
            if not (math.isfinite(p[4]) and math.isfinite(p[5])):
                return mav.MAV_RESULT_DENIED
            self.set_mode(GUIDED, here_ne)
            self.guided.position_ne = to_ne(p[4], p[5])
            self.guided.heading_rad = None
            if math.isfinite(p[6]):
                self.guided.alt_m = p[6]
            return mav.MAV_RESULT_ACCEPTED
        if cmd == mav.MAV_CMD_SET_MESSAGE_INTERVAL:
            name = next((n for n, i in MSG_IDS.items() if i == int(p[0])), None)
            if name is None or name not in self.streams:
                # As each answers a message it does not stream (recordings: 11037).
                return mav.MAV_RESULT_FAILED if self.autopilot == "px4" else mav.MAV_RESULT_DENIED
            us = p[1]
            self.interval_s[name] = (
                DEFAULT_INTERVAL_S[name] if us == 0 else (math.inf if us < 0 else us / 1e6)
            )
            self.next_due_s[name] = 0.0
            return mav.MAV_RESULT_ACCEPTED
        if cmd == mav.MAV_CMD_REQUEST_MESSAGE:
            name = next((n for n, i in MSG_IDS.items() if i == int(p[0])), None)
            if name is None:
                return mav.MAV_RESULT_UNSUPPORTED
            self.next_due_s[name] = 0.0  # send it now
            return mav.MAV_RESULT_ACCEPTED
        if cmd in (mav.MAV_CMD_COMPONENT_ARM_DISARM, mav.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES):
            return mav.MAV_RESULT_ACCEPTED
        return mav.MAV_RESULT_UNSUPPORTED

    def _guided_command(
        self, cmd: int, p: list[float], frame: int | None, home_amsl_m: float
    ) -> int:
        """43000-43002 in GUIDED, as ArduPlane's handle_command_int_guided_slew_commands
        answers them (a COMMAND_LONG converted to COMMAND_INT first: ``frame`` None,
        its z above home). ``p[6]`` is z in the frame's own units. Non-finite values
        are DENIED where ArduPlane would take them: stricter, never looser."""
        g = self.guided
        if not all(math.isfinite(x) for x in (p[0], p[1], p[2])):
            return mav.MAV_RESULT_DENIED
        if cmd == mav.MAV_CMD_GUIDED_CHANGE_HEADING:
            if not 0.0 <= p[1] < 360.0:
                return mav.MAV_RESULT_DENIED
            kind = int(p[0])
            if kind == mav.HEADING_TYPE_DEFAULT:  # clears the heading target: loiter again
                g.heading_rad = None
                return mav.MAV_RESULT_ACCEPTED
            if kind not in (mav.HEADING_TYPE_COURSE_OVER_GROUND, mav.HEADING_TYPE_HEADING):
                return mav.MAV_RESULT_DENIED
            g.heading_rad, g.course = (
                math.radians(p[1]),
                kind == mav.HEADING_TYPE_COURSE_OVER_GROUND,
            )
            g.heading_accel_mps2 = max(p[2], MIN_HEADING_ACCEL_MPS2)
            g.position_ne = None
            return mav.MAV_RESULT_ACCEPTED
        if cmd == mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE:
            z = p[6]
            # ArduPlane: "disallow default value of -1 and dangerous value of zero".
            if z in (0.0, -1.0) or not math.isfinite(z):
                return mav.MAV_RESULT_DENIED
            kind = "home" if frame is None else ALT_FRAMES.get(frame)
            if kind is None:
                return mav.MAV_RESULT_DENIED
            g.alt_m = z - home_amsl_m if kind == "amsl" else z
            g.alt_rate_mps = abs(p[2]) if p[2] != 0.0 else None  # 0: the most it can
            return mav.MAV_RESULT_ACCEPTED
        # MAV_CMD_GUIDED_CHANGE_SPEED
        if int(p[0]) != mav.SPEED_TYPE_AIRSPEED:
            return mav.MAV_RESULT_DENIED
        if not self.v_min_mps <= p[1] <= self.v_max_mps:
            return mav.MAV_RESULT_FAILED  # outside AIRSPEED_MIN..AIRSPEED_MAX
        g.airspeed_mps = p[1]
        g.accel_mps2 = abs(p[2]) if p[2] != 0.0 else None  # 0: the most it can
        return mav.MAV_RESULT_ACCEPTED

    def request_data_stream(self, stream_id: int, rate_hz: int, start: int) -> None:
        for name, group in STREAMS.items():
            if group is not None and (stream_id == mav.MAV_DATA_STREAM_ALL or stream_id == group):
                self.interval_s[name] = 1.0 / rate_hz if (start and rate_hz > 0) else math.inf
                self.next_due_s[name] = 0.0

    def due(self, name: str, t_s: float) -> bool:
        """True (once per interval) when stream ``name`` is due at sim time ``t_s``."""
        if t_s + 1e-9 < self.next_due_s[name]:
            return False
        self.next_due_s[name] = t_s + self.interval_s[name]  # inf: off (after a one-shot request)
        return True
