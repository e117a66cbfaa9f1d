"""The SITL: every aircraft of a scenario stepped by the shared dynamics core,
each equipped aircraft a MAVLink 2 vehicle on its own UDP socket.

Aircraft k (0-based) is system id k+1 (or its ``sysid``) and sends to
127.0.0.1:BASE+k; whoever answers on that socket commands it. Aircraft with
``avoidance: false`` have no endpoint and fly AUTO. Sim time drives
everything, ``time_boot_ms`` included; wall-clock pacing is ``speedup`` x.
``autopilot: px4`` makes every vehicle speak PX4's MAVLink (vehicle.py), and
``gps_delay_s`` boots each as the recordings show (before the fix: ArduPlane
sends 0/0 and drift, PX4 no position at all).
"""

from __future__ import annotations

import contextlib
import math
import os
import signal
import time
from dataclasses import dataclass, replace
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")

import numpy as np
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core import dynamics, follower
from fisra_companion.core.angles import wrap_2pi, wrap_pi
from fisra_companion.core.dynamics import Command
from fisra_companion.core.geo import DEFAULT_ORIGIN, Origin, geodetic_to_ned, ned_to_geodetic
from fisra_companion.core.sensing import RadarConfig, ned_to_frd, radar_measure
from fisra_companion.core.units import G
from fisra_companion.core.wind import ground_velocity
from fisra_companion.fasttime import simulate
from fisra_companion.formats import trajectory
from fisra_companion.formats.scenario import Scenario
from fisra_sitl.vehicle import ONLY, STREAMS, Vehicle

LOITER_RADIUS_M = 80.0
# ArduPlane before and after the fix (shared/reference/arduplane/arduplane-boot.tlog).
GPS_FIX_TYPE = 6
EKF_FLAGS_BEFORE_FIX = 0x400  # EKF_UNINITIALIZED
EKF_FLAGS_FIXED = 0x33F  # attitude, velocities, positions (EKF_POS_HORIZ_ABS 0x10 among them)
PX4_ESTIMATOR_BEFORE_FIX = 0x0  # no ESTIMATOR_POS_HORIZ_ABS
PX4_ESTIMATOR_FIXED = 0x7FF & ~0x400  # attitude, velocities, positions (0x10 among them)
ZERO_FIX_S = 2.0  # lat/lon exactly 0/0 this long, then dead reckoning drifting near 0/0
ICAO_BASE = 0xF10000  # ICAO addresses of simulated aircraft: ICAO_BASE + index
# Keeping pace: the vehicle time [s] that may pass without the links being served,
# and that a companion's TIMESYNC answer may take beyond the injected latency. Three
# decision periods of the service (10 Hz); an idle 2-core machine stays under 0.05 s.
PACE_LIMIT_S = 0.3
TIMESYNC_PERIOD_S = 1.0  # vehicle seconds; ArduPlane sends one every 10 s
# 43002's param3 under which the recordings (and so the fitted profiles) flew [m/s^2].
REF_HEADING_ACCEL_MPS2 = 9.81


@dataclass(frozen=True)
class Faults:
    loss: float = 0.0  # probability that a datagram (either way) is lost
    latency_s: float = 0.0  # one-way delay added to every datagram
    adsb_dropout: float = 0.0  # probability that an ADS-B report is not sent
    gps_noise_m: float = 0.0  # 1-sigma noise on reported positions
    adsb_latency_s: float = 0.5  # age of ADS-B reports (as ArduPlane forwards them)


class Link:
    """One vehicle's UDP socket, with loss and latency injection both ways."""

    def __init__(
        self, url: str, sysid: int, faults: Faults, rng: np.random.Generator, key: bytes | None
    ):
        self.conn = mavutil.mavlink_connection(
            url, source_system=sysid, source_component=1, dialect="ardupilotmega"
        )
        self.faults, self.rng = faults, rng
        self.outbox: list[tuple[float, bytes]] = []
        self.inbox: list[tuple[float, object]] = []
        self.rejected = 0
        if key is not None:
            self.conn.setup_signing(
                key, sign_outgoing=True, allow_unsigned_callback=lambda m, msg_id: False
            )

    def send(self, msg, now: float) -> None:
        buf = msg.pack(self.conn.mav)
        self.conn.mav.seq = (self.conn.mav.seq + 1) % 256
        if self.rng.random() < self.faults.loss:
            return
        self.outbox.append((now + self.faults.latency_s, buf))

    def flush(self, now: float) -> None:
        due = [b for t, b in self.outbox if t <= now]
        self.outbox = [(t, b) for t, b in self.outbox if t > now]
        for buf in due:
            with contextlib.suppress(OSError):  # nobody listening yet: a radio with no receiver
                self.conn.write(buf)

    def receive(self, now: float) -> list:
        while True:
            try:
                m = self.conn.recv_msg()
            except (OSError, ConnectionError):
                m = None
            if m is None:
                break
            if m.get_type() == "BAD_DATA":
                if "signature" in str(getattr(m, "reason", "")).lower():
                    self.rejected += 1
                continue
            if self.rng.random() < self.faults.loss:
                continue
            self.inbox.append((now + self.faults.latency_s, m))
        ready = [m for t, m in self.inbox if t <= now]
        self.inbox = [(t, m) for t, m in self.inbox if t > now]
        return ready


class Sitl:
    def __init__(
        self,
        scenario: Scenario,
        speedup: float = 1.0,
        base_port: int = 14550,
        truth: Path | None = None,
        out_url: str | None = None,
        duration_s: float | None = None,
        seed: int = 0,
        faults: Faults = Faults(),
        signing_key: bytes | None = None,
        log=print,
        gps_delay_s: float = 0.0,
        autopilot: str = "arduplane",
        radar: RadarConfig = RadarConfig(),
    ):
        self.sc = scenario
        self.speedup = speedup
        self.truth = truth
        self.log = log
        self.duration_s = duration_s if duration_s is not None else scenario.duration_s
        self.faults = faults
        self.gps_delay_s = gps_delay_s
        self.rng = np.random.default_rng(seed)
        o = scenario.origin
        self.origin = Origin(o.lat_deg, o.lon_deg, o.alt_m) if o else DEFAULT_ORIGIN
        self.batch = simulate.pack([scenario])
        self.state = simulate.on_tracks(self.batch.state0, self.batch, 0)
        self.radar = radar
        self.vehicles: dict[int, tuple[Vehicle, Link]] = {}
        for k, a in enumerate(scenario.aircraft):
            if not a.avoidance:
                continue
            url = out_url if (k == 0 and out_url) else f"udpout:127.0.0.1:{base_port + k}"
            # ArduPlane streams no OBSTACLE_DISTANCE_3D: only an aircraft with radar does here.
            other = set().union(*(o for name, o in ONLY.items() if name != autopilot))
            streams = frozenset(n for n in STREAMS if n not in other
                                and (n != "OBSTACLE_DISTANCE_3D" or "radar" in a.sensors))  # fmt: skip
            v = Vehicle(k, a.sysid or k + 1, a.v_min_mps, a.v_max_mps, streams, autopilot)
            if radar.update_period_s > 0:  # the radar's own scan rate
                v.interval_s["OBSTACLE_DISTANCE_3D"] = radar.update_period_s
            self.vehicles[k] = (v, Link(url, v.sysid, faults, self.rng, signing_key))
        self.t_s = 0.0
        self.rows: list[tuple] = []
        self.next_truth_s = 0.0
        self.next_adsb_s = 0.0
        self.next_timesync_s = 0.0
        self.worst_gap_s = 0.0  # vehicle time stepped at most between two servings of the links
        self.worst_round_trip_s: dict[int, float] = {}  # per vehicle, beyond the injected latency
        self.stop = False

    # --- geometry helpers ----------------------------------------------------------------

    def _here(self, k: int) -> tuple[float, float]:
        return float(self.state.p_n[0, k]), float(self.state.p_e[0, k])

    def _to_ne(self, lat: float, lon: float) -> tuple[float, float]:
        n, e, _ = geodetic_to_ned(self.origin, lat, lon, self.origin.alt_m)
        return float(n), float(e)

    def _loiter(self, k: int, centre) -> float:
        n, e = self._here(k)
        dn, de = n - centre[0], e - centre[1]
        d = math.hypot(dn, de)
        theta = math.atan2(de, dn)
        # Clockwise circle: tangent, plus a correction toward the circle.
        return (
            theta
            + math.pi / 2
            + max(-1.0, min(1.0, (d - LOITER_RADIUS_M) / LOITER_RADIUS_M)) * math.pi / 4
        )

    # --- the physics step ----------------------------------------------------------------

    def _commands(self, desired: Command) -> tuple[Command, np.ndarray, dynamics.Limits]:
        """What every aircraft flies this step: the command, whether its psi is a course
        over the ground (the mission, loiter and a COG heading: ArduPlane navigates over
        the ground) or a heading (HEADING_TYPE_HEADING, wings level), and its limits
        under the GUIDED commands' rates (43000-43002's param3)."""
        psi, h, v = (np.array(getattr(desired, f), dtype=float) for f in ("psi_c", "h_c", "va_c"))
        course = np.ones(psi.shape, bool)
        lim = self.batch.limits
        bank, climb, accel, decel = (np.array(np.broadcast_to(x, psi.shape), dtype=float) for x in (
            lim.bank_max_rad, lim.climb_max_mps, lim.accel_max_mps2, lim.decel_max_mps2))  # fmt: skip
        for k, (veh, _) in self.vehicles.items():
            here_h, here_v = float(self.state.h[0, k]), float(self.state.v_a[0, k])
            g = veh.guided
            if veh.behaviour == "mission":
                continue
            if veh.behaviour == "guided" and veh.autopilot == "arduplane":
                if g.heading_rad is not None and g.position_ne is None:
                    course[0, k] = g.course
                    bank[0, k] = guided_bank_limit(bank[0, k], g.heading_accel_mps2)
                if g.alt_rate_mps is not None:
                    climb[0, k] = min(climb[0, k], g.alt_rate_mps)
                if g.accel_mps2 is not None:
                    accel[0, k] = min(accel[0, k], g.accel_mps2)
                    decel[0, k] = min(decel[0, k], g.accel_mps2)
            if veh.behaviour == "guided":
                if g.alt_m is None:
                    g.alt_m = here_h
                if g.airspeed_mps is None:
                    g.airspeed_mps = here_v
                if g.position_ne is not None:
                    n, e = self._here(k)
                    far = math.hypot(g.position_ne[0] - n, g.position_ne[1] - e) > LOITER_RADIUS_M
                    heading = (
                        math.atan2(g.position_ne[1] - e, g.position_ne[0] - n)
                        if far
                        else self._loiter(k, g.position_ne)
                    )
                else:
                    heading = (
                        g.heading_rad
                        if g.heading_rad is not None
                        else self._loiter(k, veh.loiter_centre)
                    )
                psi[0, k], h[0, k], v[0, k] = heading, g.alt_m, g.airspeed_mps
            elif veh.behaviour == "loiter":
                psi[0, k], h[0, k], v[0, k] = self._loiter(k, veh.loiter_centre), here_h, here_v
            elif veh.behaviour == "rtl":
                n, e = self._here(k)
                psi[0, k] = (
                    math.atan2(-e, -n)
                    if math.hypot(n, e) > LOITER_RADIUS_M
                    else self._loiter(k, (0.0, 0.0))
                )
                h[0, k], v[0, k] = here_h, here_v
            else:  # MANUAL, FBWA, ...: wings level, hold what it has
                psi[0, k], h[0, k], v[0, k] = float(self.state.psi[0, k]), here_h, here_v
                course[0, k] = False
        limits = replace(lim, bank_max_rad=bank, climb_max_mps=climb, accel_max_mps2=accel,
                         decel_max_mps2=decel)  # fmt: skip
        return Command(psi, h, v), course, limits

    def step(self) -> None:
        b = self.batch
        desired = follower.desired(self.state, b.targets_ned, b.k_vad, b.limits)
        cmd, course, limits = self._commands(desired)
        self.state = dynamics.step(self.state, cmd, limits, b.gains, b.dt_s, b.wind, course)
        self.t_s += b.dt_s
        self.state = simulate.on_tracks(self.state, b, round(self.t_s / b.dt_s))
        for k, (veh, _) in self.vehicles.items():
            if veh.autopilot == "px4":
                veh.px4_watch_offboard(self.t_s, self._here(k))

    def record_truth(self) -> None:
        if self.t_s + 1e-9 < self.next_truth_s:
            return
        self.next_truth_s += 0.1
        s = self.state
        guided = [
            k in self.vehicles and self.vehicles[k][0].behaviour == "guided"
            for k in range(self.sc.n_aircraft)
        ]
        self.rows.append((self.t_s, s.p_n[0].copy(), s.p_e[0].copy(), s.p_d[0].copy(), s.v_a[0].copy(),
                          s.psi[0].copy(), s.gamma[0].copy(), s.phi[0].copy(), np.array(guided)))  # fmt: skip

    def write_truth(self) -> None:
        if self.truth is None or not self.rows:
            return
        cols = list(zip(*self.rows, strict=True))
        t = np.array(cols[0])
        arrays = [np.stack(c) for c in cols[1:]]
        ids = [a.id for a in self.sc.aircraft]
        trajectory.write(self.truth, trajectory.rows(t, ids, *arrays))

    # --- MAVLink out -------------------------------------------------------------------

    def _send_streams(self, now_wall: float) -> None:
        t = self.t_s
        boot_ms = round(t * 1000) & 0xFFFFFFFF  # t is a multiple of dt, up to float error
        s = self.state
        send_adsb = t + 1e-9 >= self.next_adsb_s
        if send_adsb:
            self.next_adsb_s += 1.0
        send_timesync = t + 1e-9 >= self.next_timesync_s
        if send_timesync:
            self.next_timesync_s += TIMESYNC_PERIOD_S
        fixed = t + 1e-9 >= self.gps_delay_s
        ground = ground_velocity(s, self.batch.wind)  # what GPS, the EKF and ADS-B report
        for k, (veh, link) in self.vehicles.items():
            n, e, d = s.p_n[0, k], s.p_e[0, k], s.p_d[0, k]
            if self.faults.gps_noise_m > 0:
                n, e = (
                    n + self.rng.normal(0, self.faults.gps_noise_m),
                    e + self.rng.normal(0, self.faults.gps_noise_m),
                )
            lat, lon, alt = ned_to_geodetic(self.origin, n, e, d) if fixed else _before_fix(t)
            vel = ground[0, k]
            hdg = math.degrees(wrap_2pi(float(s.psi[0, k])))
            base_mode = mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mav.MAV_MODE_FLAG_SAFETY_ARMED
            if veh.behaviour == "guided":
                base_mode |= mav.MAV_MODE_FLAG_GUIDED_ENABLED
            elif veh.behaviour == "mission":
                base_mode |= mav.MAV_MODE_FLAG_AUTO_ENABLED
            px4 = veh.autopilot == "px4"
            out = [
                mav.MAVLink_statustext_message(mav.MAV_SEVERITY_CRITICAL, n.encode())
                for n in veh.notices
            ]
            veh.notices.clear()
            if veh.due("HEARTBEAT", t):
                autopilot = mav.MAV_AUTOPILOT_PX4 if px4 else mav.MAV_AUTOPILOT_ARDUPILOTMEGA
                status = mav.MAV_STATE_UNINIT if px4 and not fixed else mav.MAV_STATE_ACTIVE
                out.append(mav.MAVLink_heartbeat_message(mav.MAV_TYPE_FIXED_WING, autopilot,
                                                         base_mode, veh.mode, status, 3))  # fmt: skip
            if veh.due("SYS_STATUS", t):
                out.append(
                    mav.MAVLink_sys_status_message(0, 0, 0, 500, 12600, -1, 90, 0, 0, 0, 0, 0, 0)
                )
            if veh.due("GLOBAL_POSITION_INT", t) and (fixed or not px4):  # PX4: none before the fix
                out.append(mav.MAVLink_global_position_int_message(
                    boot_ms, round(float(lat) * 1e7), round(float(lon) * 1e7), round(float(alt) * 1000),
                    round(-float(d) * 1000), round(vel[0] * 100), round(vel[1] * 100),
                    round(vel[2] * 100), round(hdg * 100) % 36000))  # fmt: skip
            if veh.due("ATTITUDE", t):
                yaw_rate = 9.80665 * math.tan(float(s.phi[0, k])) / float(s.v_a[0, k])
                out.append(mav.MAVLink_attitude_message(boot_ms, float(s.phi[0, k]), float(s.gamma[0, k]),
                                                        float(wrap_pi(s.psi[0, k])), float(s.phi_dot[0, k]), 0.0, yaw_rate))  # fmt: skip
            if veh.due("VFR_HUD", t):
                out.append(mav.MAVLink_vfr_hud_message(float(s.v_a[0, k]), float(math.hypot(vel[0], vel[1])),
                                                       int(hdg) % 360, 50, float(alt), float(-vel[2])))  # fmt: skip
            if "NAV_CONTROLLER_OUTPUT" in veh.streams and veh.due("NAV_CONTROLLER_OUTPUT", t):
                out.append(self._nav_output(k, veh))
            setpoint = "POSITION_TARGET_GLOBAL_INT"
            flying_mission = veh.behaviour == "mission" and fixed
            if setpoint in veh.streams and veh.due(setpoint, t) and flying_mission:
                out.append(self._mission_setpoint(k, boot_ms))
            out += self._position_status(veh, t, fixed, lat, lon, alt, vel)
            if send_timesync:  # a request: tc1 0, ts1 our (vehicle) time [ns]
                out.append(mav.MAVLink_timesync_message(0, round(t * 1e9)))
            for m in out:
                link.send(m, now_wall)
            # ADS-B In only for an aircraft that has it (its scenario ``sensors``), as in fast time.
            adsb_in = "adsb" in self.sc.aircraft[k].sensors
            if send_adsb and adsb_in and veh.interval_s["ADSB_VEHICLE"] < math.inf:
                for m in self._adsb_reports(k):
                    link.send(m, now_wall)
            if veh.due("OBSTACLE_DISTANCE_3D", t) and "radar" in self.sc.aircraft[k].sensors:
                for m in self._radar_tracks(k, boot_ms):
                    link.send(m, now_wall)

    def _position_status(self, veh: Vehicle, t: float, fixed: bool, lat, lon, alt, vel) -> list:
        """GPS_RAW_INT, EKF_STATUS_REPORT and HOME_POSITION as ArduPlane sends them:
        before the fix, fix type 0 then 1 and the EKF uninitialised; at the fix, type 6
        (as ArduPlane's SITL reports), the EKF's absolute position, and home."""
        out = []
        usec = int(t * 1e6)
        if veh.due("GPS_RAW_INT", t):
            fix_type = GPS_FIX_TYPE if fixed else (0 if t < self.gps_delay_s / 2 else 1)
            out.append(mav.MAVLink_gps_raw_int_message(
                usec, fix_type, round(float(lat) * 1e7), round(float(lon) * 1e7),
                round(float(alt) * 1000), 121, 200, round(math.hypot(vel[0], vel[1]) * 100),
                round(math.degrees(wrap_2pi(math.atan2(vel[1], vel[0]))) * 100) % 36000,
                10 if fixed else 0))  # fmt: skip
        if "EKF_STATUS_REPORT" in veh.streams and veh.due("EKF_STATUS_REPORT", t):
            flags = EKF_FLAGS_FIXED if fixed else EKF_FLAGS_BEFORE_FIX
            out.append(mav.MAVLink_ekf_status_report_message(flags, 0.01, 0.01, 0.01, 0.01, 0.0))
        if "ESTIMATOR_STATUS" in veh.streams and veh.due("ESTIMATOR_STATUS", t):
            flags = PX4_ESTIMATOR_FIXED if fixed else PX4_ESTIMATOR_BEFORE_FIX
            out.append(
                mav.MAVLink_estimator_status_message(
                    usec, flags, 0.1, 0.1, 0.1, 0.1, 0.0, 0.0, 1.0, 1.0
                )
            )
        if fixed and veh.due("HOME_POSITION", t):
            o = self.origin
            out.append(mav.MAVLink_home_position_message(
                round(o.lat_deg * 1e7), round(o.lon_deg * 1e7), round(o.alt_m * 1000),
                0.0, 0.0, 0.0, [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0, usec))  # fmt: skip
        return out

    def _mission_setpoint(self, k: int, boot_ms: int):
        """PX4's current mission setpoint: the aircraft's target, AMSL (frame GLOBAL_INT)."""
        tgt = self.batch.targets_ned[0, k]
        lat, lon, alt = ned_to_geodetic(self.origin, tgt[0], tgt[1], tgt[2])
        nan = float("nan")
        return mav.MAVLink_position_target_global_int_message(
            boot_ms, mav.MAV_FRAME_GLOBAL_INT, 0, round(float(lat) * 1e7), round(float(lon) * 1e7),
            float(alt), nan, nan, nan, nan, nan, nan, nan, nan)  # fmt: skip

    def _nav_output(self, k: int, veh: Vehicle):
        s, tgt = self.state, self.batch.targets_ned[0, k]
        n, e, h = (*self._here(k), float(s.h[0, k]))
        guided = veh.behaviour == "guided"
        if guided and veh.guided.position_ne is None:
            bearing = math.degrees(
                veh.guided.heading_rad if veh.guided.heading_rad is not None else float(s.psi[0, k])
            )
            dist, alt_err = 0.0, (veh.guided.alt_m or h) - h
        else:
            to = veh.guided.position_ne if guided else (tgt[0], tgt[1])
            bearing = math.degrees(math.atan2(to[1] - e, to[0] - n))
            dist = math.hypot(to[0] - n, to[1] - e)
            alt_err = (veh.guided.alt_m if guided and veh.guided.alt_m is not None else -tgt[2]) - h
        b = round(math.degrees(wrap_pi(math.radians(bearing))))
        return mav.MAVLink_nav_controller_output_message(
            math.degrees(float(s.phi[0, k])), math.degrees(float(s.gamma[0, k])), b, b,
            int(min(dist, 65535)), float(alt_err), 0.0, 0.0)  # fmt: skip

    def _adsb_reports(self, k: int) -> list:
        s = self.state
        out = []
        for j, a in enumerate(self.sc.aircraft):
            if j == k or not a.adsb_out or self.rng.random() < self.faults.adsb_dropout:
                continue
            lat, lon, alt = ned_to_geodetic(self.origin, s.p_n[0, j], s.p_e[0, j], s.p_d[0, j])
            vel = ground_velocity(s, self.batch.wind)[0, j]
            flags = (mav.ADSB_FLAGS_VALID_COORDS | mav.ADSB_FLAGS_VALID_ALTITUDE | mav.ADSB_FLAGS_VALID_HEADING
                     | mav.ADSB_FLAGS_VALID_VELOCITY | mav.ADSB_FLAGS_VALID_CALLSIGN)  # fmt: skip
            out.append(mav.MAVLink_adsb_vehicle_message(
                ICAO_BASE + j, round(float(lat) * 1e7), round(float(lon) * 1e7),
                mav.ADSB_ALTITUDE_TYPE_GEOMETRIC, round(float(alt) * 1000),
                round(math.degrees(wrap_2pi(math.atan2(vel[1], vel[0]))) * 100) % 36000,
                round(math.hypot(vel[0], vel[1]) * 100), round(-vel[2] * 100),
                a.id[:8].encode(), mav.ADSB_EMITTER_TYPE_UAV, math.ceil(self.faults.adsb_latency_s), flags, 0))  # fmt: skip
        return out

    def _radar_tracks(self, k: int, boot_ms: int) -> list:
        s = self.state
        out = []
        for j in range(self.sc.n_aircraft):
            if j == k:
                continue
            rel = np.array(
                [s.p_n[0, j] - s.p_n[0, k], s.p_e[0, j] - s.p_e[0, k], s.p_d[0, j] - s.p_d[0, k]]
            )
            psi, th, ph = s.psi[0, k], s.gamma[0, k], s.phi[0, k]
            measured, seen = radar_measure(rel, psi, th, ph, self.radar, self.rng)
            if not seen:
                continue
            x, y, z = ned_to_frd(measured, psi, th, ph)
            out.append(mav.MAVLink_obstacle_distance_3d_message(
                boot_ms, mav.MAV_DISTANCE_SENSOR_RADAR, mav.MAV_FRAME_BODY_FRD, j + 1,
                float(x), float(y), float(z), 1.0, float(self.radar.range_m)))  # fmt: skip
        return out

    # --- MAVLink in ----------------------------------------------------------------------

    def _handle(self, k: int, veh: Vehicle, link: Link, m, now_wall: float) -> None:
        kind = m.get_type()
        target = getattr(m, "target_system", None)
        if target not in (None, 0, veh.sysid):
            return
        here = self._here(k)
        if kind in ("COMMAND_LONG", "COMMAND_INT"):
            frame = None
            if kind == "COMMAND_LONG":
                p = [m.param1, m.param2, m.param3, m.param4, m.param5, m.param6, m.param7]
            else:
                p = [m.param1, m.param2, m.param3, m.param4, m.x / 1e7, m.y / 1e7, m.z]
                frame = m.frame
            if veh.autopilot == "px4" and m.command == mav.MAV_CMD_DO_SET_MODE:
                results = veh.px4_set_mode(p, here, self.t_s)
            else:
                results = [veh.command(m.command, p, here, self._to_ne, frame, self.origin.alt_m)]
            for result in results:
                veh.count(f"cmd:{m.command}:{result}")
                link.send(mav.MAVLink_command_ack_message(m.command, result, 0, 0, m.get_srcSystem(),
                                                          m.get_srcComponent()), now_wall)  # fmt: skip
        elif kind == "SET_MODE":
            veh.set_mode(int(m.custom_mode), here)
        elif kind == "TIMESYNC" and m.tc1 != 0 and 0 <= m.ts1 <= round(self.t_s * 1e9):
            # An answer to our request: its round trip in vehicle time, less the latency
            # injected both ways, is how far the companion fell behind.
            trip = self.t_s - m.ts1 / 1e9 - 2 * self.faults.latency_s * self.speedup
            self.worst_round_trip_s[k] = max(self.worst_round_trip_s.get(k, 0.0), trip)
        elif kind == "REQUEST_DATA_STREAM":
            veh.request_data_stream(m.req_stream_id, m.req_message_rate, m.start_stop)
        elif kind == "SET_POSITION_TARGET_GLOBAL_INT" and (
            veh.behaviour == "guided" or veh.autopilot == "px4"  # PX4 takes them in any mode
        ):
            veh.setpoint_s = self.t_s
            mask = m.type_mask
            if not mask & 0b111:  # position given
                veh.guided.position_ne = self._to_ne(m.lat_int / 1e7, m.lon_int / 1e7)
                veh.guided.heading_rad = None
                if math.isfinite(m.alt):
                    veh.guided.alt_m = (
                        m.alt
                        if m.coordinate_frame != mav.MAV_FRAME_GLOBAL_INT
                        else m.alt - self.origin.alt_m
                    )
            elif not mask & 0b111000:  # velocity only: fly its direction and speed
                veh.guided.position_ne = None
                veh.guided.heading_rad = math.atan2(m.vy, m.vx)
                speed = math.hypot(m.vx, m.vy)
                if veh.v_min_mps <= speed <= veh.v_max_mps:
                    veh.guided.airspeed_mps = speed
            veh.count("set_position_target")

    # --- the loop ------------------------------------------------------------------------

    def run(self) -> int:
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, lambda *_: setattr(self, "stop", True))
        dt = self.batch.dt_s
        wall0 = time.monotonic()
        self.record_truth()
        late_steps = 0
        while self.t_s < self.duration_s - 1e-9 and not self.stop:
            now = time.monotonic()
            target_t = (now - wall0) * self.speedup
            steps = 0
            while (
                self.t_s + dt <= target_t + 1e-9
                and self.t_s < self.duration_s - 1e-9
                and steps < 200
            ):
                self.step()
                self.record_truth()
                self._send_streams(now)
                steps += 1
            late_steps += steps >= 200
            self.worst_gap_s = max(self.worst_gap_s, steps * dt)
            for k, (veh, link) in self.vehicles.items():
                for m in link.receive(now):
                    self._handle(k, veh, link, m, now)
                link.flush(now)
            time.sleep(0.001)
        for _, link in self.vehicles.values():
            link.flush(math.inf)
        self.write_truth()
        wall = time.monotonic() - wall0
        self.log(f"fisra-sitl: {self.t_s:.1f} s simulated in {wall:.1f} s wall ({self.t_s / max(wall, 1e-9):.1f}x)"
                 + (" - could not keep pace" if late_steps else ""))  # fmt: skip
        self.log(self.pace_line())
        return 0

    @property
    def kept_pace(self) -> bool:
        """Whether the run is what it would have been at any speed-up: the links were
        served every PACE_LIMIT_S of vehicle time, and every companion answered its
        TIMESYNC requests within PACE_LIMIT_S (beyond the injected latency)."""
        trips = self.worst_round_trip_s.values()
        return self.worst_gap_s <= PACE_LIMIT_S and all(r <= PACE_LIMIT_S for r in trips)

    def pace_line(self) -> str:
        """One line for the log, and for tests to read: ``fisra-sitl: pace: kept|lost ...``."""
        trips = ", ".join(
            f"{self.sc.aircraft[k].id} {r:.2f} s"
            for k, r in sorted(self.worst_round_trip_s.items())
        )
        return (f"fisra-sitl: pace: {'kept' if self.kept_pace else 'lost'} (vehicle time: worst step gap "
                f"{self.worst_gap_s:.2f} s, worst companion round trip {trips or 'none answered'}; limit {PACE_LIMIT_S} s)")  # fmt: skip


def guided_bank_limit(bank_max_rad: float, accel_mps2: float) -> float:
    """The bank an aircraft reaches under 43002's lateral-acceleration limit [rad].
    ArduPlane bounds its bank demand by atan(a / g); an aircraft profile's bank limit
    is the peak roll it reached under the reference REF_HEADING_ACCEL_MPS2 (the fitted
    ArduPlane: 50 degrees for a 45-degree demand), so a smaller limit scales it down
    in proportion, and a larger one does not raise it."""
    share = math.atan(accel_mps2 / G) / math.atan(REF_HEADING_ACCEL_MPS2 / G)
    return bank_max_rad * min(share, 1.0)


def _before_fix(t_s: float) -> tuple[float, float, float]:
    """(lat, lon [deg], alt [m]) that ArduPlane reports before its EKF has an origin:
    exactly 0/0, then a few centimetres of drift per second from 0/0."""
    drift = max(t_s - ZERO_FIX_S, 0.0)
    return 1.0e-5 * drift, -2.2e-6 * drift, 0.0
