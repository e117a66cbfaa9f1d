"""Autopilot profiles: how a resolution becomes MAVLink commands.

ArduPlane (default): on an RA remember the mode and switch to GUIDED; stream
COMMAND_INT 43002 heading / 43001 altitude / 43000 airspeed when they change
enough (and as a keep-alive); check the ACKs, retry, report refusals; when
clear of conflict restore the remembered mode; if the pilot changes mode
during a resolution, stop and do not take control again in that conflict.

PX4: SET_POSITION_TARGET_GLOBAL_INT at 2 Hz or faster in OFFBOARD.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core.angles import wrap_2pi
from fisra_companion.geo import Origin, ned_to_geodetic
from fisra_companion.service.config import ServiceConfig

HEADING, ALTITUDE, SPEED = "heading", "altitude", "speed"
_CMD = {HEADING: mav.MAV_CMD_GUIDED_CHANGE_HEADING, ALTITUDE: mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE,
        SPEED: mav.MAV_CMD_GUIDED_CHANGE_SPEED}  # fmt: skip
_KIND = {v: k for k, v in _CMD.items()}
_BACKOFF_S = 5.0


@dataclass
class Resolution:
    """A command the core asks for: heading [rad], height above home [m], airspeed [m/s]."""

    psi_rad: float
    alt_m: float
    airspeed_mps: float


def heading_deg(psi_rad: float) -> float:
    """[0, 360) as ArduPlane demands (360.0 after rounding would be DENIED)."""
    d = round(math.degrees(float(wrap_2pi(psi_rad))), 2)
    return 0.0 if d >= 360.0 else d


@dataclass
class ArduPlaneProfile:
    cfg: ServiceConfig
    send: Callable  # send(pymavlink message)
    target: Callable[[], tuple[int, int]]
    report: Callable[[str, str], None]  # report(event, text)
    state: str = "idle"  # idle | taking | active | restoring | overridden
    remembered_mode: int | None = None
    last: dict = field(default_factory=dict)  # kind -> (value, wall time)
    pending: dict = field(default_factory=dict)  # kind -> wall time sent
    failures: dict = field(default_factory=dict)
    backoff_until: dict = field(default_factory=dict)
    sent: int = 0

    @property
    def commanding(self) -> bool:
        return self.state in ("taking", "active")

    def _set_mode(self, mode: int) -> None:
        self.send(mav.MAVLink_command_long_message(*self.target(), mav.MAV_CMD_DO_SET_MODE, 0,
                                                   mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, mode, 0, 0, 0, 0, 0))  # fmt: skip

    def update(self, avoiding: bool, res: Resolution, mode: int | None, now: float) -> None:
        guided = self.cfg.guided_mode
        if self.state == "overridden":
            # Hands off until the pilot gives the aircraft back to its mission mode.
            if not avoiding and mode == self.remembered_mode:
                self.state = "idle"
                self.report(
                    "handback", f"mode {mode} again: the companion may act on the next conflict"
                )
            return
        if self.state == "idle":
            if avoiding and mode is not None:
                self.remembered_mode = mode
                self.state = "taking"
                self.last.clear()
                self._set_mode(guided)
                self.report("take", f"RA: switching to GUIDED (was mode {mode})")
            return
        if self.state == "taking":
            if mode == guided:
                self.state = "active"
                self.last.clear()  # ArduPlane loiters on entry: send everything now
            elif not avoiding:
                self._restore()
                return
            else:
                self._set_mode(guided)
                return
        if self.state == "restoring":
            if mode == self.remembered_mode:
                self.state = "idle"
                self.report("restored", f"clear of conflict: mode {mode} restored")
            elif avoiding and mode == guided:
                self.state = "active"
            else:
                self._set_mode(self.remembered_mode)
            return
        # active
        if mode != guided:
            self.state = "overridden" if not self.cfg.retake_after_override else "idle"
            self.report("override", f"pilot changed mode to {mode}: stopped commanding")
            return
        if not avoiding:
            self._restore()
            return
        self._stream(res, now)

    def _restore(self) -> None:
        self.state = "restoring"
        self._set_mode(self.remembered_mode)

    def _stream(self, res: Resolution, now: float) -> None:
        values = {HEADING: heading_deg(res.psi_rad), ALTITUDE: max(res.alt_m, self.cfg.min_alt_m),
                  SPEED: min(max(res.airspeed_mps, self.cfg.v_min_mps), self.cfg.v_max_mps)}  # fmt: skip
        thresholds = {HEADING: self.cfg.min_heading_change_deg, ALTITUDE: self.cfg.min_altitude_change_m,
                      SPEED: self.cfg.min_speed_change_mps}  # fmt: skip
        for kind, value in values.items():
            if now < self.backoff_until.get(kind, 0.0):
                continue
            prev = self.last.get(kind)
            if prev is not None:
                change = (
                    abs((value - prev[0] + 180) % 360 - 180)
                    if kind == HEADING
                    else abs(value - prev[0])
                )
                age = now - prev[1]
                if age < 1.0 / self.cfg.command_rate_hz:
                    continue
                if change < thresholds[kind] and age < self.cfg.resend_s:
                    continue
            self._command(kind, value)
            self.last[kind] = (value, now)
            self.pending[kind] = now

    def _command(self, kind: str, value: float) -> None:
        ts, tc = self.target()
        if kind == HEADING:
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL, _CMD[kind], 0, 0,
                                                  mav.HEADING_TYPE_HEADING, value, 9.81, 0, 0, 0, 0)  # fmt: skip
        elif kind == ALTITUDE:
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT, _CMD[kind], 0, 0,
                                                  0, 0, 0, 0, 0, 0, value)  # fmt: skip
        else:
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL, _CMD[kind], 0, 0,
                                                  mav.SPEED_TYPE_AIRSPEED, value, 0, 0, 0, 0, 0)  # fmt: skip
        self.send(msg)
        self.sent += 1

    def on_ack(self, m, now: float) -> None:
        kind = _KIND.get(m.command)
        if kind is None:
            return
        self.pending.pop(kind, None)
        if m.result == mav.MAV_RESULT_ACCEPTED:
            self.failures[kind] = 0
            return
        self.failures[kind] = self.failures.get(kind, 0) + 1
        self.last.pop(kind, None)  # resend at the next cycle
        if self.failures[kind] >= self.cfg.command_retries:
            self.backoff_until[kind] = now + _BACKOFF_S
            self.failures[kind] = 0
            self.report(
                "refused",
                f"autopilot refuses {kind} commands (result {m.result}); retrying in {_BACKOFF_S:.0f} s",
            )

    def check_timeouts(self, now: float) -> None:
        for kind, t in list(self.pending.items()):
            if now - t > self.cfg.ack_timeout_s:
                del self.pending[kind]
                self.last.pop(kind, None)
                self.failures[kind] = self.failures.get(kind, 0) + 1
                if self.failures[kind] >= self.cfg.command_retries:
                    self.backoff_until[kind] = now + _BACKOFF_S
                    self.failures[kind] = 0
                    self.report(
                        "no-ack", f"no COMMAND_ACK for {kind}; retrying in {_BACKOFF_S:.0f} s"
                    )

    def release(self) -> None:
        """Hand control back now (shutdown): restore the remembered mode."""
        if self.state in ("taking", "active", "restoring") and self.remembered_mode is not None:
            self._set_mode(self.remembered_mode)
            self.state = "idle"


@dataclass
class Px4Profile(ArduPlaneProfile):
    """OFFBOARD with a position setpoint 200 m ahead on the commanded heading."""

    origin: Callable[[], tuple[Origin | None, float, float]] = lambda: (None, 0.0, 0.0)

    def update(self, avoiding: bool, res: Resolution, mode: int | None, now: float) -> None:
        offboard = self.cfg.px4_offboard_mode
        if avoiding and self.state != "overridden":
            self._setpoint(res)
        if self.state == "idle" and avoiding and mode is not None:
            self.remembered_mode, self.state = mode, "taking"
            self._set_mode(offboard)
            self.report("take", f"RA: switching to OFFBOARD (was mode {mode})")
        elif self.state == "taking" and mode == offboard:
            self.state = "active"
        elif self.state == "active" and mode != offboard:
            self.state = "overridden"
            self.report("override", f"pilot changed mode to {mode}: stopped commanding")
        elif self.state in ("taking", "active") and not avoiding:
            self._restore()
        elif self.state == "restoring" and mode == self.remembered_mode:
            self.state = "idle"
            self.report("restored", f"clear of conflict: mode {mode} restored")
        elif self.state == "overridden" and not avoiding and mode == self.remembered_mode:
            self.state = "idle"

    def _setpoint(self, res: Resolution) -> None:
        origin, n, e = self.origin()
        if origin is None:
            return
        lat, lon, _ = ned_to_geodetic(
            origin, n + 200 * math.cos(res.psi_rad), e + 200 * math.sin(res.psi_rad), 0.0
        )
        ts, tc = self.target()
        mask = 0b0000_1111_1111_1000  # position only
        self.send(mav.MAVLink_set_position_target_global_int_message(
            0, ts, tc, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, mask, round(float(lat) * 1e7),
            round(float(lon) * 1e7), max(res.alt_m, self.cfg.min_alt_m), 0, 0, 0, 0, 0, 0, 0, 0))  # fmt: skip
        self.sent += 1
