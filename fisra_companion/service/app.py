"""The service's asyncio shell: one pymavlink link, the message handlers, the
decision cycle driven by vehicle time, and the periodic tasks (heartbeat,
watchdogs). Shutdown is injectable: ``run(stop)`` returns when ``stop`` is set.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import math
import os
import resource
import select
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")

import numpy as np
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core.detection import RA, TA
from fisra_companion.core.dynamics import Command, Limits
from fisra_companion.core.geo import geodetic_to_ned
from fisra_companion.core.geometry import relative
from fisra_companion.decision.avoidance import Avoidance, AvoidanceConfig
from fisra_companion.fis import FIS
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.ownship import (
    POS_HORIZ_ABS,
    UNINITIALIZED,
    Ownship,
    PositionStatus,
)
from fisra_companion.service.profiles import Profile, Resolution
from fisra_companion.service.streams import MSG_IDS, Streams
from fisra_companion.service.tlog import Tlog
from fisra_companion.service.traffic import TrafficTable

log = logging.getLogger("fisra_companion.service")
log.addHandler(logging.NullHandler())

_AUTOPILOT_TYPES = {mav.MAV_TYPE_FIXED_WING, mav.MAV_TYPE_GENERIC, mav.MAV_TYPE_QUADROTOR}
_TRAFFIC_IDS = {MSG_IDS["ADSB_VEHICLE"], MSG_IDS["OBSTACLE_DISTANCE_3D"]}


_BACKLOG_MAX = 5000  # traffic datagrams held at most (10 s of 500 targets at 1 Hz)


def _is_traffic(data: bytes) -> bool:
    """Whether a datagram's first frame is a traffic report, from its header alone."""
    if len(data) >= 10 and data[0] == 0xFD:  # MAVLink 2: 24-bit id at bytes 7-9
        return (data[7] | data[8] << 8 | data[9] << 16) in _TRAFFIC_IDS
    return len(data) >= 6 and data[0] == 0xFE and data[5] in _TRAFFIC_IDS  # MAVLink 1


LOG_PERIOD_S = 10.0  # a rejection reason is logged at most this often
STATUSTEXT_CHARS = 50  # MAVLink's STATUSTEXT text field
STATUSTEXT_PREFIX = "FISRA: "


@dataclass
class Counters:
    received: int = 0
    bad_data: int = 0
    ignored_source: int = 0
    decisions: int = 0
    rejected: dict = field(default_factory=dict)
    _logged: dict = field(default_factory=dict)

    def reject(self, why: str, detail: str = "") -> None:
        """Count a rejected input under its reason ``why``, one of a few fixed strings
        (so the keys stay bounded); log each reason at most once per LOG_PERIOD_S,
        with the latest ``detail`` (the values that made it)."""
        self.rejected[why] = self.rejected.get(why, 0) + 1
        now = time.monotonic()
        if now - self._logged.get(why, -math.inf) >= LOG_PERIOD_S:
            self._logged[why] = now
            log.warning("rejected input: %s%s (%d so far)", why, f" ({detail})" if detail else "",
                        self.rejected[why])  # fmt: skip

    def as_dict(self) -> dict:
        return {"received": self.received, "bad_data": self.bad_data, "ignored_source": self.ignored_source,
                "decisions": self.decisions, "rejected": dict(self.rejected)}  # fmt: skip


def track_name(key: tuple[str, int]) -> str:
    """A traffic track as a pilot reads it: the ICAO address in hex, or radar:ID."""
    kind, ident = key
    return f"{int(ident):06X}" if kind.startswith("adsb") else f"radar:{ident}"


def threat_id(key: tuple[str, int]) -> str | int:
    """A track as the events name it (SPEC, ``fisra replay``): the ICAO address in
    hex, or the radar track id."""
    return track_name(key) if key[0].startswith("adsb") else int(key[1])


class Service:
    def __init__(self, url: str, fis: FIS, cfg: ServiceConfig = ServiceConfig(), advisory: bool = False,
                 log_path: Path | None = None, tlog_path: Path | None = None, signing_key: bytes | None = None,
                 fis_name: str = "", conn=None):  # fmt: skip
        """``url``: a pymavlink connection string; or ``conn``, a connection made
        elsewhere (``fisra replay`` passes one that only sinks what is sent)."""
        self.cfg = cfg
        self.advisory = advisory
        self.fis_name = fis_name
        self.conn = conn or mavutil.mavlink_connection(url, source_system=1, source_component=cfg.component_id,
                                                       dialect="ardupilotmega", autoreconnect=True)  # fmt: skip
        self.boot_s = 0.0  # vehicle time [s]: the latest time_boot_ms from the autopilot
        self.listeners: list = []  # callables given every event dict (``fisra replay``)
        self.last_decision = None  # (track keys, their positions, Decision) of the latest cycle
        self.tlog = Tlog(tlog_path) if tlog_path else None
        if signing_key is not None:
            self.conn.setup_signing(signing_key, sign_outgoing=True, allow_unsigned_callback=None)
        self.events = open(log_path, "a", buffering=1) if log_path else None  # noqa: SIM115
        self.own = Ownship()
        self.position = PositionStatus()
        self.position_valid = False
        self.told_no_position = False
        self.home_amsl_m: float | None = None
        self.traffic = TrafficTable(cfg)
        self.counters = Counters()
        self.target: tuple[int, int] | None = (
            (cfg.target_system, cfg.target_component or 1) if cfg.target_system else None
        )
        acfg = AvoidanceConfig(thresholds=cfg.thresholds, decision_period_s=1.0 / cfg.decision_rate_hz,
                               clear_s=cfg.clear_s, smoothing_s=cfg.smoothing_s,
                               min_alt_m=cfg.min_alt_m + cfg.min_alt_margin_m,
                               track_timeout_s=cfg.track_timeout_s, escape=cfg.escape)  # fmt: skip
        self.avoidance = Avoidance(fis, 1, acfg)
        self.limits = Limits(
            v_min_mps=cfg.v_min_mps, v_max_mps=cfg.v_max_mps, climb_max_mps=cfg.climb_max_mps
        )
        self.profile = Profile(cfg, self.send, lambda: self.target or (1, 1), self.report, cfg.profile,
                               lambda: (self.own.origin, self.own.north_m, self.own.east_m))  # fmt: skip
        self.next_decision_s = -math.inf
        self.avoiding = False
        self.telemetry_lost = False
        self.streams = Streams(self.send, lambda: self.target)
        self.stream_seen: dict[str, float] = {}
        self.stream_warned: set[str] = set()
        self.last_collision_report: dict = {}
        self.last_levels: dict = {}
        self.stats_written_s = time.monotonic()
        self.candidates: dict = {}
        self.target_addrs: set = set()
        self.traffic_backlog: deque = deque()  # (datagram, address) of traffic not yet parsed

    # --- output ---------------------------------------------------------------------------

    def send(self, msg) -> None:
        try:
            self.conn.mav.send(msg)
        except OSError as exc:  # no peer yet (udpin before the first datagram)
            log.debug("send failed: %s", exc)
        if self.tlog:
            self.tlog.write(msg.get_msgbuf())

    def report(
        self,
        event: str,
        text: str,
        severity: int = mav.MAV_SEVERITY_WARNING,
        detail: str | None = None,
        **fields,
    ) -> None:
        """A state change: one log line, one JSON line (with ``fields``), one STATUSTEXT.
        ``text`` is what the pilot reads on the GCS, at most STATUSTEXT_CHARS with its
        prefix; ``detail``, the long form, goes to the log line and the JSON only."""
        log.warning("%s", detail or text)
        doc = {"t_wall": round(time.time(), 3), "t_vehicle": round(self.boot_s, 3),
               "event": event, "text": text, **({"detail": detail} if detail else {}), **fields}  # fmt: skip
        if self.events:
            self.events.write(json.dumps(doc) + "\n")
        for listener in self.listeners:
            listener(doc)
        line = f"{STATUSTEXT_PREFIX}{text}"
        if len(line) > STATUSTEXT_CHARS:  # a bug, not a pilot's problem: never cut silently
            log.error("STATUSTEXT over %d characters, cut: %r", STATUSTEXT_CHARS, line)
        self.send(mav.MAVLink_statustext_message(severity, line[:STATUSTEXT_CHARS].encode(), 0, 0))

    # --- input ----------------------------------------------------------------------------

    def handle(self, m, now: float) -> None:
        kind = m.get_type()
        self.counters.received += 1
        if kind == "BAD_DATA":
            self.counters.bad_data += 1
            return
        if self.tlog:
            self.tlog.write(m.get_msgbuf())
        src = (m.get_srcSystem(), m.get_srcComponent())
        if kind == "HEARTBEAT":
            self._heartbeat(m, src, now)
            return
        if self.target is None or src[0] != self.target[0]:
            self.counters.ignored_source += 1
            return
        self.stream_seen[kind] = now
        boot_ms = getattr(m, "time_boot_ms", None)
        if isinstance(boot_ms, int):
            self.boot_s = boot_ms / 1000.0
        handler = getattr(self, f"_on_{kind.lower()}", None)
        if handler is not None:
            try:
                handler(m, now)
            except (
                ValueError,
                OverflowError,
                ZeroDivisionError,
            ) as exc:  # absurd values: count, never crash
                self.counters.reject(f"{kind}: {type(exc).__name__}", str(exc))

    def _heartbeat(self, m, src, now: float) -> None:
        if (
            m.type in (mav.MAV_TYPE_GCS, mav.MAV_TYPE_ONBOARD_CONTROLLER)
            or m.autopilot == mav.MAV_AUTOPILOT_INVALID
        ):
            return
        if (
            self.target is None
            and m.type in _AUTOPILOT_TYPES
            and src[1] == mav.MAV_COMP_ID_AUTOPILOT1
        ):
            # Two heartbeats from the same source within 5 s: one stray or forged frame
            # must not decide whom we command.
            count, first = self.candidates.get(src, (0, now))
            count = count + 1 if now - first <= 5.0 else 1
            self.candidates[src] = (count, first if count > 1 else now)
            if count < 2:
                return
            self.target = src
            self.conn.mav.srcSystem = src[0]  # a companion shares its autopilot's system id
            log.warning("autopilot found: system %d component %d", *src)
        if self.target is None or src != self.target:
            self.counters.ignored_source += 1
            return
        mode_changed = self.own.mode is not None and m.custom_mode != self.own.mode
        self.own.mode = m.custom_mode
        self.own.armed = bool(m.base_mode & mav.MAV_MODE_FLAG_SAFETY_ARMED)
        if self.streams.started_at is None:
            self.streams.start(now)
        if mode_changed:
            log.info("mode %d", m.custom_mode)

    def _on_global_position_int(self, m, now: float) -> None:
        t = m.time_boot_ms / 1000.0
        if self.position.word() is False:
            self.counters.reject("GLOBAL_POSITION_INT: position not valid yet (autopilot)")
            return
        vel = (m.vx / 100.0, m.vy / 100.0, m.vz / 100.0)
        resets = self.own.resets
        why = self.own.accept_fix(
            m.lat / 1e7, m.lon / 1e7, m.relative_alt / 1000.0, vel, t, now, self.cfg.v_max_mps
        )
        if why:
            self.counters.reject(f"GLOBAL_POSITION_INT: {why[0]}", why[1])
            return
        if self.own.resets != resets:  # a new local frame: tracks in the old one are void
            self.traffic.tracks.clear()
            self.report("position", "position reset: new reference", mav.MAV_SEVERITY_WARNING)
        if not self.position_valid:
            if not self.position.valid(self.own.streak):
                return  # no word from the autopilot: FALLBACK_FIXES consistent fixes first
            self.position_valid = True
            self.report("position", "position valid", mav.MAV_SEVERITY_NOTICE)
        self.home_amsl_m = (m.alt - m.relative_alt) / 1000.0
        if self.telemetry_lost:
            self.telemetry_lost = False
            self.report("telemetry", "ownship telemetry back", mav.MAV_SEVERITY_NOTICE)
        if t >= self.next_decision_s - 1e-6:
            self.next_decision_s = max(self.next_decision_s + 1.0 / self.cfg.decision_rate_hz, t)
            self.decide(now)

    def _on_ekf_status_report(self, m, now: float) -> None:
        ok = bool(m.flags & POS_HORIZ_ABS) and not m.flags & UNINITIALIZED
        self._position_status(estimator_ok=ok)

    def _on_estimator_status(self, m, now: float) -> None:
        self._position_status(estimator_ok=bool(m.flags & POS_HORIZ_ABS))

    def _on_gps_raw_int(self, m, now: float) -> None:
        self._position_status(gps_fix_type=int(m.fix_type))

    def _on_home_position(self, m, now: float) -> None:
        self.position.home = True

    def _position_status(self, **word) -> None:
        """The autopilot's word on its position. When it withdraws validity, the
        reference goes: the next valid fix starts a new one."""
        for k, v in word.items():
            setattr(self.position, k, v)
        if self.position_valid and not self.position.valid(self.own.streak):
            self.position_valid = False
            self.own.forget()
            self.traffic.tracks.clear()
            # Blind now: a resolution in progress goes back to the autopilot's own mode.
            self.profile.release()
            self.report(
                "position", "no position: autopilot says invalid", mav.MAV_SEVERITY_CRITICAL
            )

    def _on_attitude(self, m, now: float) -> None:
        if not all(math.isfinite(x) for x in (m.roll, m.pitch, m.yaw, m.rollspeed)):
            raise ValueError("non-finite attitude")
        self.own.roll_rad, self.own.pitch_rad, self.own.yaw_rad, self.own.roll_rate = (
            m.roll,
            m.pitch,
            m.yaw,
            m.rollspeed,
        )

    def _on_vfr_hud(self, m, now: float) -> None:
        if math.isfinite(m.airspeed) and 0 < m.airspeed < 200:
            self.own.airspeed_mps = m.airspeed

    def _on_nav_controller_output(self, m, now: float) -> None:
        # The mission's waypoint, remembered while the autopilot flies it (not our GUIDED targets).
        if (
            self.own.mode != self.profile.control_mode
            and not self.profile.commanding
            and math.isfinite(m.alt_error)
        ):
            self.own.remember_target(m.target_bearing, m.wp_dist, m.alt_error)

    def _on_position_target_global_int(self, m, now: float) -> None:
        # PX4 sends no NAV_CONTROLLER_OUTPUT for a fixed-wing: its mission's current
        # position setpoint is the target, while it flies the mission (docs/px4.md).
        nav_seen = now - self.stream_seen.get("NAV_CONTROLLER_OUTPUT", -math.inf) < 5.0
        if nav_seen or self.profile.commanding or self.own.origin is None or m.type_mask & 0b111:
            return
        if m.coordinate_frame == mav.MAV_FRAME_GLOBAL_INT and self.home_amsl_m is not None:
            alt = m.alt - self.home_amsl_m
        elif m.coordinate_frame == mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT:
            alt = m.alt
        else:
            return  # terrain frames: no height above home to fly to
        if math.isfinite(alt) and abs(m.lat_int) <= 900_000_000 and abs(m.lon_int) <= 1_800_000_000:
            n, e, _ = geodetic_to_ned(self.own.origin, m.lat_int / 1e7, m.lon_int / 1e7, 0.0)
            self.own.target_ne, self.own.target_alt_m = (float(n), float(e)), float(alt)

    def _on_command_ack(self, m, now: float) -> None:
        if m.command == mav.MAV_CMD_SET_MESSAGE_INTERVAL:
            self.streams.on_ack(m.result, now)
        self.profile.on_ack(m, now)

    def _on_adsb_vehicle(self, m, now: float) -> None:
        why = self.traffic.adsb(m, self.own, self.home_amsl_m)
        if why:
            self.counters.reject(f"ADSB_VEHICLE: {why}")
        for note in self.traffic.notes:
            self.counters.reject(f"ADSB_VEHICLE: {note}")
        self.traffic.notes.clear()

    def _on_obstacle_distance_3d(self, m, now: float) -> None:
        why = self.traffic.radar(m, self.own)
        if why:
            self.counters.reject(f"OBSTACLE_DISTANCE_3D: {why}")

    # --- the decision ------------------------------------------------------------------------

    def decide(self, now: float) -> None:
        own, t = self.own, self.own.vehicle_time_s
        self.counters.decisions += 1
        self.traffic.expire(t, own)
        keys, pos, vel = self.traffic.arrays(t)
        state = own.state()
        h = own.alt_m
        if own.target_ne is not None:
            psi_d = math.atan2(own.target_ne[1] - own.east_m, own.target_ne[0] - own.north_m)
        else:
            psi_d = own.yaw_rad
        h_d = own.target_alt_m if own.target_alt_m is not None else h
        va_d = own.airspeed_mps or float(state.v_a[0])
        desired = Command(np.array([psi_d]), np.array([h_d]), np.array([va_d]))
        seen = np.ones((1, len(keys)), bool)
        d = self.avoidance.decide(
            state, desired, np.array([h_d - h]), self.limits, np.array([True]), pos, vel, seen,
        )  # fmt: skip
        self.last_decision = (keys, pos, d)
        avoiding = bool(d.avoiding[0])
        command = {"heading_deg": round(math.degrees(float(d.command.psi_c[0])) % 360, 1) % 360,
                   "alt_m": round(float(d.command.h_c[0]), 1),
                   "airspeed_mps": round(float(d.command.va_c[0]), 2)}  # fmt: skip
        if avoiding != self.avoiding:
            n = int((d.level[0] == RA).sum())
            if avoiding:
                k = int(d.threat[0])
                name = track_name(keys[k]) if k >= 0 else str(n)
                self.report("ra", f"RA: {name} ({n} threat(s))", mav.MAV_SEVERITY_ALERT,
                            threat=threat_id(keys[k]) if k >= 0 else None, command=command)  # fmt: skip
            else:
                self.report("clear", "clear of conflict", mav.MAV_SEVERITY_NOTICE, command=command)
            self.avoiding = avoiding
        self._report_threats(keys, pos, vel, d.level[0], now)
        res = Resolution(
            float(d.command.psi_c[0]), float(d.command.h_c[0]), float(d.command.va_c[0])
        )
        if not self.advisory and not self.telemetry_lost:
            self.profile.update(avoiding, res, own.mode, now)

    def _report_threats(self, keys, pos, vel, levels, now: float) -> None:
        if not keys:
            return
        own_pos, own_vel = self.own.position_ned(), np.array(self.own.vel_ned)
        rel = None
        # Only the live tracks' levels are kept, so churning addresses cannot grow memory.
        prev_levels, self.last_levels = self.last_levels, {}
        if len(self.last_collision_report) > 2 * len(keys) + 16:
            self.last_collision_report = {
                k: t for k, t in self.last_collision_report.items() if now - t < 1.0
            }
        for k, key in enumerate(keys):
            level = int(levels[k])
            prev = prev_levels.get(key, 0)
            self.last_levels[key] = level
            if level < TA:
                continue
            if level > prev:
                log.warning("%s %s: %s", "RA" if level == RA else "TA", *key)
                if level == TA:
                    self.report("ta", f"TA: {track_name(key)}", mav.MAV_SEVERITY_WARNING,
                                threat=threat_id(key))  # fmt: skip
            if now - self.last_collision_report.get(key, -math.inf) < 1.0:
                continue
            self.last_collision_report[key] = now
            if rel is None:
                rel = relative(own_pos[None], own_vel[None], pos[0], vel[0])
            src = (
                mav.MAV_COLLISION_SRC_ADSB
                if key[0].startswith("adsb")
                else mav.MAV_COLLISION_SRC_MAVLINK_GPS_GLOBAL_INT
            )
            action = (
                mav.MAV_COLLISION_ACTION_MOVE_HORIZONTALLY
                if level == RA and not self.advisory
                else mav.MAV_COLLISION_ACTION_REPORT
            )
            threat = (
                mav.MAV_COLLISION_THREAT_LEVEL_HIGH
                if level == RA
                else mav.MAV_COLLISION_THREAT_LEVEL_LOW
            )
            self.send(mav.MAVLink_collision_message(
                src, int(key[1]) & 0xFFFFFFFF, action, threat, float(max(rel.tcpa_s[k], 0.0)),
                float(abs(rel.d_v_m[k])), float(rel.dcpa_m[k])))  # fmt: skip

    # --- periodic -----------------------------------------------------------------------------

    def write_stats(self) -> None:
        """A ``stats`` event: the counters, the table's size and the peak memory."""
        if self.events:
            peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # Linux: KiB
            self.events.write(json.dumps({"t_wall": round(time.time(), 3), "event": "stats",
                                          "counters": self.counters.as_dict(),
                                          "commands_sent": self.profile.sent,
                                          "tracks": len(self.traffic.tracks),
                                          "peak_rss_mib": round(peak_mib, 1)}) + "\n")  # fmt: skip

    def tick(self, now: float) -> None:
        """1 Hz housekeeping: heartbeat, watchdogs."""
        self.send(mav.MAVLink_heartbeat_message(mav.MAV_TYPE_ONBOARD_CONTROLLER, mav.MAV_AUTOPILOT_INVALID,
                                                0, 0, mav.MAV_STATE_ACTIVE, 3))  # fmt: skip
        self.profile.check_timeouts(now)
        if now - self.stats_written_s >= self.cfg.stats_period_s:
            self.stats_written_s = now
            self.write_stats()
        if self.target is not None and not self.position_valid and not self.told_no_position:
            self.told_no_position = True
            self.report("position", "no position yet: not commanding", mav.MAV_SEVERITY_WARNING)
        fix = self.own.fix_wall_s
        if fix is not None and now - fix > self.cfg.telemetry_timeout_s and not self.telemetry_lost:
            self.telemetry_lost = True
            self.report("telemetry", f"telemetry silent {now - fix:.1f} s: not commanding",
                        mav.MAV_SEVERITY_CRITICAL)  # fmt: skip
        if self.streams.started_at is not None:
            self.streams.tick(now)
            for name in ("GLOBAL_POSITION_INT", "ATTITUDE", "VFR_HUD", "NAV_CONTROLLER_OUTPUT"):
                silent = now - self.stream_seen.get(name, self.streams.started_at)
                if silent > self.cfg.stream_silent_s and name not in self.stream_warned:
                    self.stream_warned.add(name)
                    log.warning("stream %s silent for %.0f s after it was requested", name, silent)

    async def run(self, stop: asyncio.Event) -> int:
        loop = asyncio.get_running_loop()
        ready = asyncio.Event()
        sock = getattr(self.conn, "port", None)
        fd = sock.fileno() if sock is not None and hasattr(sock, "fileno") else None
        if fd is not None:
            loop.add_reader(fd, ready.set)
        log.warning("fisra-companion running (FIS %s, %s profile%s)", self.fis_name, self.cfg.profile,
                    ", advisory only" if self.advisory else "")  # fmt: skip
        next_tick = 0.0
        try:
            while not stop.is_set():
                now = time.monotonic()
                self._drain(now)
                if now >= next_tick:
                    next_tick = now + 1.0
                    self.tick(now)
                ready.clear()
                self.streams.tick(now)  # an unanswered request moves on now, not at the next tick
                if self.traffic_backlog:  # more to do now: only yield to the event loop
                    await asyncio.sleep(0)
                    continue
                waiter = (
                    asyncio.ensure_future(ready.wait()) if fd is not None else asyncio.sleep(0.005)
                )
                stopper = asyncio.ensure_future(stop.wait())
                await asyncio.wait([asyncio.ensure_future(waiter), stopper], timeout=0.05,
                                   return_when=asyncio.FIRST_COMPLETED)  # fmt: skip
                stopper.cancel()
        finally:
            if fd is not None:
                loop.remove_reader(fd)
            self.profile.release()
            self.write_stats()
            with contextlib.suppress(OSError):
                self.conn.close()
            if self.events:
                self.events.close()
            if self.tlog:
                self.tlog.close()
        return 0

    def _drain(self, now: float) -> None:
        if isinstance(self.conn, mavutil.mavudp) and self.conn.udp_server:
            self._drain_udp(now)
            return
        for _ in range(1000):  # bounded: never starve the housekeeping
            try:
                m = self.conn.recv_msg()
            except Exception as exc:  # a malformed input must never stop the service
                self.counters.bad_data += 1
                log.debug("receive error: %s", exc)
                continue
            if m is None:
                return
            self.handle(m, now)

    def _drain_udp(self, now: float) -> None:
        """Datagrams one by one. A MAVLink frame never spans UDP datagrams, so the
        parser starts clean on each: a truncated or hostile datagram cannot swallow
        the next one. Replies go only to addresses that the autopilot spoke from."""
        sock = self.conn.port
        for _ in range(1000):  # bounded: never starve the housekeeping
            try:
                data, addr = sock.recvfrom(65535)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:
                log.debug("recvfrom: %s", exc)
                break
            if _is_traffic(data):
                if len(self.traffic_backlog) >= _BACKLOG_MAX:
                    self.traffic_backlog.popleft()
                    self.counters.reject("traffic backlog full: oldest report dropped")
                self.traffic_backlog.append((data, addr))
            else:
                self._parse(data, addr, now)
        # Traffic waits behind ownship and control messages: a burst of hundreds of
        # ADS-B reports (~90 us each) must not delay the decision on a fix that comes
        # just after it. A slice at a time, while no new datagram is waiting.
        for k in range(len(self.traffic_backlog)):
            if k and k % 16 == 0 and select.select([sock], [], [], 0)[0]:
                return
            self._parse(*self.traffic_backlog.popleft(), now)

    def _parse(self, data: bytes, addr, now: float) -> None:
        """One datagram, parsed on its own."""
        parser = self.conn.mav
        parser.buf, parser.buf_index = bytearray(), 0
        parser.expected_length = mav.HEADER_LEN_V1 + 2
        try:
            msgs = parser.parse_buffer(data) or []
        except Exception as exc:  # pymavlink raises on some malformed input
            self.counters.bad_data += 1
            log.debug("parse error: %s", exc)
            return
        for m in msgs:
            self.conn.post_message(m)
            self._reply_to(m, addr)
            self.handle(m, now)

    def _reply_to(self, m, addr) -> None:
        """Replies go to the autopilot's address(es) only; until it is known, to
        whoever sends an autopilot HEARTBEAT (we only send our heartbeat then)."""
        if m.get_type() == "BAD_DATA":
            return
        src = (m.get_srcSystem(), m.get_srcComponent())
        if self.target is None:
            ok = m.get_type() == "HEARTBEAT" and src[1] == mav.MAV_COMP_ID_AUTOPILOT1
        else:
            ok = src[0] == self.target[0]
            stale = [a for a in self.conn.clients if a not in self.target_addrs]
            for a in stale:  # the autopilot is known now: forget everybody else
                self.conn.clients.discard(a)
                self.conn.clients_last_alive.pop(a, None)
        if ok:
            if self.target is not None:
                self.target_addrs.add(addr)
            self.conn.clients.add(addr)
            self.conn.clients_last_alive[addr] = time.time()
