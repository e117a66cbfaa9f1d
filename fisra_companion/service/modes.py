"""Flight modes as each autopilot encodes them: names for pilots, DO_SET_MODE
parameters for the wire, and the HEARTBEAT's ``custom_mode`` decoded back.

- ArduPlane: ``custom_mode`` is the mode number (PLANE_MODE); DO_SET_MODE
  takes param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, param2 = that number.
- PX4: ``custom_mode`` packs the main mode in bits 16-23 and the sub-mode in
  bits 24-31 (px4_custom_mode.h); DO_SET_MODE takes param1 =
  MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, param2 = main mode, param3 = sub-mode.
  A packed value in param2 is "Unsupported main mode" to PX4.
"""

from __future__ import annotations

from dataclasses import dataclass

from pymavlink.dialects.v20 import ardupilotmega as mav

ARDUPLANE_NAMES = {0: "MANUAL", 1: "CIRCLE", 2: "STABILIZE", 3: "TRAINING", 4: "ACRO", 5: "FBWA",
                   6: "FBWB", 7: "CRUISE", 8: "AUTOTUNE", 10: "AUTO", 11: "RTL", 12: "LOITER",
                   13: "TAKEOFF", 15: "GUIDED", 17: "QSTABILIZE", 18: "QHOVER", 19: "QLOITER",
                   20: "QLAND", 21: "QRTL"}  # fmt: skip
PX4_MAIN = {1: "MANUAL", 2: "ALTCTL", 3: "POSCTL", 4: "AUTO", 5: "ACRO", 6: "OFFBOARD",
            7: "STABILIZED", 8: "RATTITUDE"}  # fmt: skip
PX4_AUTO_SUB = {1: "READY", 2: "TAKEOFF", 3: "LOITER", 4: "MISSION", 5: "RTL", 6: "LAND",
                8: "FOLLOW_TARGET", 9: "PRECLAND", 10: "VTOL_TAKEOFF"}  # fmt: skip


def px4_mode(main: int, sub: int = 0) -> int:
    """PX4's packed ``custom_mode``."""
    return (sub & 0xFF) << 24 | (main & 0xFF) << 16


def px4_parts(custom_mode: int) -> tuple[int, int]:
    """(main, sub) of a PX4 ``custom_mode``."""
    return (custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF


PX4_OFFBOARD = px4_mode(6)
PX4_MISSION = px4_mode(4, 4)
PX4_LOITER = px4_mode(4, 3)


@dataclass(frozen=True)
class Modes:
    """One autopilot's mode encoding."""

    autopilot: str  # arduplane | px4

    def name(self, custom_mode: int | None) -> str:
        """A mode as a pilot reads it: GUIDED, AUTO.MISSION, OFFBOARD, ..."""
        if custom_mode is None:
            return "unknown"
        if self.autopilot == "px4":
            main, sub = px4_parts(custom_mode)
            if main == 4:
                return f"AUTO.{PX4_AUTO_SUB.get(sub, sub)}"
            return PX4_MAIN.get(main, f"mode {main}.{sub}")
        return ARDUPLANE_NAMES.get(custom_mode, f"mode {custom_mode}")

    def set_mode_params(self, custom_mode: int) -> tuple[float, float, float]:
        """DO_SET_MODE's param1-3 for ``custom_mode`` (the HEARTBEAT's encoding)."""
        flag = float(mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED)
        if self.autopilot == "px4":
            main, sub = px4_parts(custom_mode)
            return flag, float(main), float(sub)
        return flag, float(custom_mode), 0.0

    def from_set_mode(self, p1: float, p2: float, p3: float) -> int | None:
        """The ``custom_mode`` a DO_SET_MODE asks for, as this autopilot reads it
        (the SITL's side); None when it does not know the main mode."""
        if self.autopilot == "px4":
            main, sub = int(p2), int(p3)
            if main not in PX4_MAIN or (main == 4 and sub not in PX4_AUTO_SUB):
                return None
            return px4_mode(main, sub if main == 4 else 0)
        mode = int(p2)
        return mode if mode in ARDUPLANE_NAMES else None
