"""Autopilot profiles: how a resolution becomes MAVLink commands.

One state machine for both autopilots (docs/service.md):

    idle --RA--> taking --HEARTBEAT shows the mode--> active --clear--> restoring
      ^                                                                    |
      +------------------HEARTBEAT shows the remembered mode---------------+

A mode is asked for with DO_SET_MODE encoded as the autopilot reads it
(``modes.Modes``) and counts only once the HEARTBEAT shows it. Not shown within
``mode_timeout_s``, it is asked again, up to ``command_retries`` times; then
the pilot is told ("could not take control: ..." or "could not restore ...")
and it is retried after a back-off. Nothing is reported that did not happen.
If the pilot changes the mode during a resolution, the profile stops and does
not take control again in that conflict. A new RA while its own restore is in
flight takes control again; the restore shown late is not the pilot's.

- ArduPlane: GUIDED, then COMMAND_INT 43002 course over the ground / 43001
  altitude / 43000 airspeed when they change enough (and as a keep-alive), with their ACKs
  checked, retried and refusals reported.
- PX4: OFFBOARD, fed SET_POSITION_TARGET_GLOBAL_INT from the RA on (PX4
  enters OFFBOARD only with a live setpoint stream, and leaves it when the
  stream stops), a position 200 m ahead on the commanded heading.

Altitudes are commanded at least ``min_alt_margin_m`` above ``min_alt_m``:
the floor is a height not to cross, and an aircraft sent to it sinks below
it (PX4 held 15 m by sinking to 10 m).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core.angles import wrap_2pi
from fisra_companion.core.geo import Origin, ned_to_geodetic
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.modes import Modes

HEADING, ALTITUDE, SPEED = "heading", "altitude", "speed"
_CMD = {HEADING: mav.MAV_CMD_GUIDED_CHANGE_HEADING, ALTITUDE: mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE,
        SPEED: mav.MAV_CMD_GUIDED_CHANGE_SPEED}  # fmt: skip
_KIND = {v: k for k, v in _CMD.items()}
_BACKOFF_S = 5.0
SETPOINT_AHEAD_M = 200.0  # PX4: how far ahead on the commanded heading the setpoint lies


@dataclass
class Resolution:
    """A command the core asks for: course over the ground [rad], height above home [m],
    airspeed [m/s]."""

    psi_rad: float
    alt_m: float
    airspeed_mps: float


def heading_deg(psi_rad: float) -> float:
    """[0, 360) as ArduPlane demands (360.0 after rounding would be DENIED)."""
    d = round(math.degrees(float(wrap_2pi(psi_rad))), 2)
    return 0.0 if d >= 360.0 else d


@dataclass
class _ModeRequest:
    """A mode asked for and not yet shown by the HEARTBEAT."""

    mode: int
    asked_s: float
    tries: int = 1
    told: bool = False  # the pilot has been told it did not come
    backoff_until: float = 0.0


@dataclass
class Profile:
    cfg: ServiceConfig
    send: Callable  # send(pymavlink message)
    target: Callable[[], tuple[int, int]]
    report: Callable  # report(event, text, ..., detail=...)
    autopilot: str = "arduplane"  # arduplane | px4
    # PX4's setpoints need the local frame: () -> (origin, north, east).
    origin: Callable[[], tuple[Origin | None, float, float]] = lambda: (None, 0.0, 0.0)
    state: str = "idle"  # idle | taking | active | restoring | overridden
    remembered_mode: int | None = None
    request: _ModeRequest | None = None
    restore_asked_s: float | None = None  # our DO_SET_MODE back, not yet shown
    last: dict = field(default_factory=dict)  # kind -> (value, wall time)
    pending: dict = field(default_factory=dict)  # kind -> wall time sent
    failures: dict = field(default_factory=dict)
    backoff_until: dict = field(default_factory=dict)
    sent: int = 0

    @property
    def modes(self) -> Modes:
        return Modes(self.autopilot)

    @property
    def control_mode(self) -> int:
        return self.cfg.px4_offboard_mode if self.autopilot == "px4" else self.cfg.guided_mode

    @property
    def commanding(self) -> bool:
        return self.state in ("taking", "active")

    def floor_m(self, alt_m: float) -> float:
        """The altitude to command: at least the margin above the floor."""
        return max(alt_m, self.cfg.min_alt_m + self.cfg.min_alt_margin_m)

    # --- modes ---------------------------------------------------------------------

    def _ask(self, mode: int, now: float) -> None:
        self.request = _ModeRequest(mode, now)
        self._set_mode(mode)

    def _restore(self, now: float) -> None:
        self.state, self.restore_asked_s = "restoring", now
        self._ask(self.remembered_mode, now)

    def _own_restore(self, mode: int | None, now: float) -> bool:
        """Whether ``mode`` is the restore this profile asked for, shown only now: a
        new RA came between the ask and the HEARTBEAT (the restore took effect after it)."""
        r = self.restore_asked_s
        window = self.cfg.mode_timeout_s * self.cfg.command_retries
        return r is not None and mode == self.remembered_mode and now - r <= window

    def _set_mode(self, mode: int) -> None:
        p1, p2, p3 = self.modes.set_mode_params(mode)
        self.send(mav.MAVLink_command_long_message(*self.target(), mav.MAV_CMD_DO_SET_MODE, 0,
                                                   p1, p2, p3, 0, 0, 0, 0))  # fmt: skip

    def _insist(self, now: float, what: str) -> None:
        """The requested mode has not come yet: ask again when it is due, and tell the
        pilot once the retries are spent (``what``: the short text)."""
        r = self.request
        if r is None or now < r.backoff_until or now - r.asked_s < self.cfg.mode_timeout_s:
            return
        if r.tries >= self.cfg.command_retries:
            if not r.told:
                r.told = True
                name = self.modes.name(r.mode)
                self.report("mode-failed", what.format(name), mav.MAV_SEVERITY_CRITICAL,
                            detail=f"{name} not shown by HEARTBEAT after {r.tries} DO_SET_MODE "
                                   f"({self.cfg.mode_timeout_s:.1f} s each); retrying in {_BACKOFF_S:.0f} s")  # fmt: skip
            r.tries, r.backoff_until = 0, now + _BACKOFF_S
            return
        r.tries += 1
        r.asked_s = now
        self._set_mode(r.mode)

    def update(self, avoiding: bool, res: Resolution, mode: int | None, now: float) -> None:
        control, name = self.control_mode, self.modes.name
        if self.state == "overridden":
            # Hands off until the pilot gives the aircraft back to its mission mode.
            if not avoiding and mode == self.remembered_mode:
                self.state = "idle"
                self.report("handback", f"{name(mode)} again: armed for next RA")
            return
        if self.state == "idle":
            if avoiding and mode is not None:
                self.remembered_mode, self.state = mode, "taking"
                self.last.clear()
                self._feed_setpoint(res)
                self._ask(control, now)
                self.report("take", f"RA: {name(mode)} -> {name(control)}",
                            detail=f"RA: switching from {name(mode)} to {name(control)}")  # fmt: skip
            return
        if self.state == "taking":
            self._feed_setpoint(res)
            if mode == self.remembered_mode:
                self.restore_asked_s = None  # shown: a later change to it is the pilot's
            if mode == control:
                self.state, self.request = "active", None
                self.last.clear()  # ArduPlane loiters on entry: send everything now
                self.report("control", f"in control: {name(control)}", mav.MAV_SEVERITY_NOTICE)
            elif not avoiding:  # over before the mode came: make sure it is not left ours
                self.request = None
                if mode == self.remembered_mode:
                    self.state = "idle"
                else:
                    self._restore(now)
            else:
                self._insist(now, "could not take control: {}")
            return
        if self.state == "restoring":
            if mode == self.remembered_mode:
                self.state, self.request, self.restore_asked_s = "idle", None, None
                self.report("restored", f"clear: {name(mode)} restored", mav.MAV_SEVERITY_NOTICE)
            elif avoiding and mode == control:
                # Still ours, but the restore may yet take effect: ask for control again.
                self.state = "taking"
                self._ask(control, now)
            elif mode != control:
                self._overridden(mode)
            else:
                self._insist(now, "could not restore {}")
            return
        # active
        if mode != control:
            if self._own_restore(mode, now):
                self.state, self.restore_asked_s = "taking", None
                self._ask(control, now)
                self.report("take", f"RA: {name(mode)} -> {name(control)}",
                            detail=f"RA: our restore of {name(mode)} came after a new RA: "
                                   f"switching to {name(control)} again")  # fmt: skip
            else:
                self._overridden(mode)
            return
        if not avoiding:
            self._restore(now)
            return
        self._feed(res, now)

    def _overridden(self, mode: int | None) -> None:
        self.state = "overridden" if not self.cfg.retake_after_override else "idle"
        self.request = None
        self.report("override", f"pilot: {self.modes.name(mode)}, hands off",
                    detail=f"the mode changed to {self.modes.name(mode)} during a resolution: "
                           "stopped commanding")  # fmt: skip

    def _feed(self, res: Resolution, now: float) -> None:
        if self.autopilot == "px4":
            self._feed_setpoint(res)
        else:
            self._stream(res, now)

    # --- ArduPlane: GUIDED commands ----------------------------------------------------

    def _stream(self, res: Resolution, now: float) -> None:
        values = {HEADING: heading_deg(res.psi_rad), ALTITUDE: self.floor_m(res.alt_m),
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
            # A course over the ground, which the decision means (core/wind.py): ArduPlane
            # holds it against its own wind estimate. param3 is the lateral acceleration
            # that bounds the bank (atan(a / g)); 0 would be 0.05 m/s^2, no turn at all.
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL, _CMD[kind], 0, 0,
                                                  mav.HEADING_TYPE_COURSE_OVER_GROUND, value,
                                                  self.cfg.lateral_accel_mps2, 0, 0, 0, 0)  # fmt: skip
        elif kind == ALTITUDE:
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT, _CMD[kind], 0, 0,
                                                  0, 0, 0, 0, 0, 0, value)  # fmt: skip
        else:
            msg = mav.MAVLink_command_int_message(ts, tc, mav.MAV_FRAME_GLOBAL, _CMD[kind], 0, 0,
                                                  mav.SPEED_TYPE_AIRSPEED, value, 0, 0, 0, 0, 0)  # fmt: skip
        self.send(msg)
        self.sent += 1

    def on_ack(self, m, now: float) -> None:
        if m.command == mav.MAV_CMD_DO_SET_MODE and m.result != mav.MAV_RESULT_ACCEPTED:
            # The HEARTBEAT decides; a refusal only says why it may not come.
            self.report("mode-refused", f"mode refused (result {m.result})", detail=(
                f"DO_SET_MODE for {self.modes.name(self.request.mode) if self.request else '?'}: "
                f"COMMAND_ACK result {m.result}"))  # fmt: skip
            return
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
            self.report("refused", f"{kind} refused: retry in {_BACKOFF_S:.0f} s",
                        detail=f"autopilot refuses {kind} commands (result {m.result})")  # fmt: skip

    def check_timeouts(self, now: float) -> None:
        for kind, t in list(self.pending.items()):
            if now - t > self.cfg.ack_timeout_s:
                del self.pending[kind]
                self.last.pop(kind, None)
                self.failures[kind] = self.failures.get(kind, 0) + 1
                if self.failures[kind] >= self.cfg.command_retries:
                    self.backoff_until[kind] = now + _BACKOFF_S
                    self.failures[kind] = 0
                    self.report("no-ack", f"no ACK for {kind}: retry in {_BACKOFF_S:.0f} s")

    def release(self) -> None:
        """Hand control back now (shutdown): restore the remembered mode."""
        if self.state in ("taking", "active", "restoring") and self.remembered_mode is not None:
            self._set_mode(self.remembered_mode)
            self.state = "idle"

    # --- PX4: OFFBOARD setpoints ---------------------------------------------------------

    def _feed_setpoint(self, res: Resolution) -> None:
        if self.autopilot != "px4":
            return
        origin, n, e = self.origin()
        if origin is None:
            return
        ahead = SETPOINT_AHEAD_M
        lat, lon, _ = ned_to_geodetic(
            origin, n + ahead * math.cos(res.psi_rad), e + ahead * math.sin(res.psi_rad), 0.0
        )
        ts, tc = self.target()
        mask = 0b0000_1111_1111_1000  # position only
        self.send(mav.MAVLink_set_position_target_global_int_message(
            0, ts, tc, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, mask, round(float(lat) * 1e7),
            round(float(lon) * 1e7), self.floor_m(res.alt_m), 0, 0, 0, 0, 0, 0, 0, 0))  # fmt: skip
        self.sent += 1
