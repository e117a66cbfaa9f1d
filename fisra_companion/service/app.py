"""The service's asyncio shell: the message handlers, the decision cycle driven
by vehicle time, and the periodic tasks (heartbeat, watchdogs). What arrives is
drained by ``link.Link``; what it tells goes through ``events``. Shutdown is
injectable: ``run(stop)`` returns when ``stop`` is set.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import math
import os
import time
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")

import numpy as np
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core import wellclear
from fisra_companion.core.detection import RA
from fisra_companion.core.dynamics import Command, Limits
from fisra_companion.core.geo import geodetic_to_ned
from fisra_companion.decision.avoidance import Avoidance
from fisra_companion.decision.config import DECIDERS, LAYERS, AvoidanceConfig
from fisra_companion.fis import FIS
from fisra_companion.formats.adsb import Report
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.events import Counters, Reporter, ThreatReports, threat_id, track_name
from fisra_companion.service.link import Link
from fisra_companion.service.ownship import (
    POS_HORIZ_ABS,
    UNINITIALIZED,
    Ownship,
    PositionStatus,
)
from fisra_companion.service.profiles import Profile, Resolution
from fisra_companion.service.receivers import Receiver, Source
from fisra_companion.service.streams import Streams
from fisra_companion.service.tlog import Tlog
from fisra_companion.service.traffic import TrafficTable

log = logging.getLogger("fisra_companion.service")

_AUTOPILOT_TYPES = {mav.MAV_TYPE_FIXED_WING, mav.MAV_TYPE_GENERIC, mav.MAV_TYPE_QUADROTOR}


class Service:
    def __init__(self, url: str, fis: FIS, cfg: ServiceConfig = ServiceConfig(), advisory: bool = False,
                 log_path: Path | None = None, tlog_path: Path | None = None, signing_key: bytes | None = None,
                 fis_name: str = "", conn=None, receivers: tuple[Source, ...] = ()):  # fmt: skip
        """``url``: a pymavlink connection string; or ``conn``, a connection made
        elsewhere (``fisra replay`` passes one that only sinks what is sent).
        ``receivers``: local traffic sources besides ADSB_VEHICLE (``service.receivers``)."""
        self.cfg = cfg
        self.advisory = advisory
        self.fis_name = fis_name
        self.conn = conn or mavutil.mavlink_connection(url, source_system=1, source_component=cfg.component_id,
                                                       dialect="ardupilotmega", autoreconnect=True)  # fmt: skip
        self.boot_s = 0.0  # vehicle time [s]: the latest time_boot_ms from the autopilot
        self.last_decision = None  # (track keys, their positions, Decision) of the latest cycle
        self.tlog = Tlog(tlog_path) if tlog_path else None
        if signing_key is not None:
            self.conn.setup_signing(signing_key, sign_outgoing=True, allow_unsigned_callback=None)
        # Through ``self.send``, looked up at each call: ``fisra replay`` and tests replace it.
        self.reporter = Reporter(lambda msg: self.send(msg), lambda: self.boot_s, log_path)
        self.report = self.reporter.report
        self.listeners = self.reporter.listeners
        self.own = Ownship()
        self.position = PositionStatus()
        self.position_valid = False
        self.told_no_position = False
        self.home_amsl_m: float | None = None
        self.traffic = TrafficTable(cfg)
        self.counters = Counters()
        self.link = Link(self.conn, self.counters, self.handle, lambda: self.target)
        self.target: tuple[int, int] | None = (
            (cfg.target_system, cfg.target_component or 1) if cfg.target_system else None
        )
        acfg = AvoidanceConfig(thresholds=cfg.thresholds, decision_period_s=1.0 / cfg.decision_rate_hz,
                               clear_s=cfg.clear_s, smoothing_s=cfg.smoothing_s,
                               min_alt_m=cfg.min_alt_m + cfg.min_alt_margin_m,
                               track_timeout_s=cfg.track_timeout_s, escape=cfg.escape,
                               well_clear=cfg.well_clear_config, fis_first=cfg.fis_first,
                               fis_reference=cfg.fis_reference)  # fmt: skip
        self.avoidance = Avoidance(fis, 1, acfg)
        self.limits = Limits(
            v_min_mps=cfg.v_min_mps, v_max_mps=cfg.v_max_mps, climb_max_mps=cfg.climb_max_mps
        )
        self.profile = Profile(cfg, self.send, lambda: self.target or (1, 1), self.report, cfg.profile,
                               lambda: (self.own.origin, self.own.north_m, self.own.east_m))  # fmt: skip
        self.next_decision_s = -math.inf
        self.avoiding = False
        self.deciders: list[str] = []  # what set the command during this RA, in turn (DECIDERS)
        self.layer: str | None = None  # what this RA answers (LAYERS), None not avoiding
        self.telemetry_lost = False
        self.streams = Streams(self.send, lambda: self.target)
        self.stream_seen: dict[str, float] = {}
        self.stream_warned: set[str] = set()
        self.threat_reports = ThreatReports(self.report, lambda msg: self.send(msg))
        self.stats_written_s = time.monotonic()
        self.candidates: dict = {}
        self.receivers = [Receiver(src, self.on_report, self.counters.reject, self.own.lat_lon)
                          for src in receivers]  # fmt: skip

    # --- output ---------------------------------------------------------------------------

    def send(self, msg) -> None:
        try:
            self.conn.mav.send(msg)
        except OSError as exc:  # no peer yet (udpin before the first datagram)
            log.debug("send failed: %s", exc)
        if self.tlog:
            self.tlog.write(msg.get_msgbuf())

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
        self.own.set_attitude(m.time_boot_ms / 1000.0, m.roll, m.pitch, m.yaw, m.rollspeed)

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

    def _on_timesync(self, m, now: float) -> None:
        # MAVLink's time synchronisation: a request (tc1 0) is answered with our clock
        # and its own ts1. ArduPlane asks every 10 s; the SITL measures its pace by it.
        if m.tc1 == 0:
            self.send(mav.MAVLink_timesync_message(time.monotonic_ns(), m.ts1))

    def _on_adsb_vehicle(self, m, now: float) -> None:
        self._tally("ADSB_VEHICLE", self.traffic.adsb(m, self.own, self.home_amsl_m))

    def on_report(self, rep: Report) -> None:
        """A report from a local receiver: validated as ADSB_VEHICLE is."""
        try:
            why = self.traffic.report(rep, self.own, self.home_amsl_m)
        except (ValueError, OverflowError) as exc:  # absurd values: count, never crash
            why = type(exc).__name__
        self._tally(rep.source, why)

    def _tally(self, source: str, why: str | None) -> None:
        """Count a rejected traffic report and the table's field-level notes."""
        if why:
            self.counters.reject(f"{source}: {why}")
        for note in self.traffic.notes:
            self.counters.reject(f"{source}: {note}")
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
        keys, pos, vel, rate = self.traffic.arrays(t)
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
        # Its own motion over the ground, as GLOBAL_POSITION_INT measures it: in wind it
        # differs from the airspeed along the heading, and the commanded psi is a course.
        d = self.avoidance.decide(
            state, desired, np.array([h_d - h]), self.limits, np.array([True]), pos, vel, seen,
            int_rate=rate, ground_vel=np.array([own.vel_ned]),
        )  # fmt: skip
        self.last_decision = (keys, pos, d)
        avoiding = bool(d.avoiding[0])
        command = {"heading_deg": round(math.degrees(float(d.command.psi_c[0])) % 360, 1) % 360,
                   "alt_m": round(float(d.command.h_c[0]), 1),
                   "airspeed_mps": round(float(d.command.va_c[0]), 2)}  # fmt: skip
        decider = DECIDERS[d.decider[0] - 1] if avoiding else None
        layer = LAYERS[d.layer[0] - 1] if avoiding else None
        k = int(d.threat[0])
        threat = threat_id(keys[k]) if k >= 0 else None
        if avoiding != self.avoiding:
            n = int(((d.level[0] == RA) | (d.well_clear[0] == wellclear.CORRECTIVE)).sum())
            if avoiding:
                name = track_name(keys[k]) if k >= 0 else str(n)
                self.deciders = [decider]
                why = "well clear" if layer == "well-clear" else f"{n} threat(s)"
                self.report("ra", f"RA: {name} ({why})", mav.MAV_SEVERITY_ALERT, threat=threat,
                            command=command, decider=decider, layer=layer)  # fmt: skip
            else:
                self.report("clear", "clear of conflict", mav.MAV_SEVERITY_NOTICE, command=command,
                            deciders=self.deciders, layer=self.layer)  # fmt: skip
            self.avoiding = avoiding
        elif avoiding and layer != self.layer:
            # The well-clear resolution could not keep well clear: the RA takes over.
            name = track_name(keys[k]) if k >= 0 else "?"
            self.report("collision", f"RA: {name} (collision avoidance)", mav.MAV_SEVERITY_ALERT,
                        threat=threat, command=command, decider=decider)  # fmt: skip
        if avoiding and decider != self.deciders[-1]:
            # The log, not the GCS: the pilot needs the RA and its clear, not each hand-over.
            log.warning("RA: now decided by %s (%s)", decider, command)
            self.deciders.append(decider)
        self.layer = layer
        self.threat_reports.update(keys, pos, vel, d.level[0], own, self.advisory, now,
                                   d.well_clear[0])  # fmt: skip
        res = Resolution(
            float(d.command.psi_c[0]), float(d.command.h_c[0]), float(d.command.va_c[0])
        )
        if not self.advisory and not self.telemetry_lost:
            self.profile.update(avoiding, res, own.mode, now)

    # --- periodic -----------------------------------------------------------------------------

    def write_stats(self) -> None:
        """A ``stats`` event: the counters, the table's size and the peak memory."""
        self.reporter.stats(self.counters, self.profile.sent, len(self.traffic.tracks))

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
        tasks = [asyncio.ensure_future(r.run()) for r in self.receivers]
        try:
            while not stop.is_set():
                now = time.monotonic()
                self.link.drain(now)
                if now >= next_tick:
                    next_tick = now + 1.0
                    self.tick(now)
                ready.clear()
                self.streams.tick(now)  # an unanswered request moves on now, not at the next tick
                if self.link.backlog:  # more to do now: only yield to the event loop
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
            for task in tasks:
                task.cancel()
            if fd is not None:
                loop.remove_reader(fd)
            self.profile.release()
            self.write_stats()
            with contextlib.suppress(OSError):
                self.conn.close()
            self.reporter.close()
            if self.tlog:
                self.tlog.close()
        return 0
