"""The traffic table: ADS-B reports and radar tracks, in the ownship's local NED
frame, with validity checks, velocity estimation and expiry.

Radar (OBSTACLE_DISTANCE_3D, sensor RADAR, frame BODY_FRD): positions are
rotated to NED with the ownship's attitude; velocity comes from an alpha-beta
filter on successive positions (the paper: "determined based on the change of
its position"). ADS-B: position, altitude and velocity as reported when their
``flags`` say valid, extrapolated by ``tslc``; without valid velocity the
same filter estimates it; without valid altitude the intruder is taken as
co-altitude (the conservative choice).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core.geo import geodetic_to_ned
from fisra_companion.core.sensing import alpha_beta, frd_to_ned, radar_track_kept
from fisra_companion.core.turns import coast, turn_rate
from fisra_companion.formats.adsb import Report
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.ownship import POSE_HISTORY_S, Ownship

_MAX_SPEED_MPS = 150.0  # no small-UAS encounter involves faster traffic
# An ADS-B report farther than this from its track's prediction is not that track:
# another aircraft with the same ICAO address (or a spoofer), or a jump. [m]
ADSB_GATE_M = 300.0
ADSB_SLOTS = 3  # tracks kept per ICAO address (the others are dropped, oldest first)


@dataclass
class Track:
    key: tuple[str, int]  # ("adsb", ICAO), ("adsb#1", ICAO)... or ("radar", obstacle_id)
    pos: np.ndarray  # NED [m] at time t
    vel: np.ndarray  # NED [m/s]
    t_s: float  # vehicle time of the position
    updates: int = 1
    velocity_reported: bool = False
    turn_rate: float = 0.0  # [rad/s], right positive (``core.turns``)

    def at(self, t_s: float) -> np.ndarray:
        """The predicted position (NED [m]) at ``t_s`` (``turns.coast``)."""
        return coast(self.pos, self.vel, np.asarray(self.turn_rate), t_s - self.t_s)[0]


@dataclass
class TrafficTable:
    cfg: ServiceConfig
    tracks: dict[tuple[str, int], Track] = field(default_factory=dict)
    notes: list = field(default_factory=list)  # field-level rejections; the service counts them
    jumps: int = 0  # tracks restarted because their estimated speed was impossible
    duplicates: int = 0  # ADS-B reports that did not fit their address's track
    dropped: int = 0  # tracks dropped because the table was full

    def _filter(self, key, z: np.ndarray, t_s: float, reported_vel: np.ndarray | None) -> Track:
        tr = self.tracks.get(key)
        if tr is None or t_s - tr.t_s > self.cfg.track_timeout_s or t_s <= tr.t_s - 1.0:
            tr = Track(key, z, reported_vel if reported_vel is not None else np.zeros(3), t_s)
            tr.velocity_reported = reported_vel is not None
            self.tracks[key] = tr
            return tr
        dt = t_s - tr.t_s
        if dt <= 1e-3:  # the same instant again: take the newer position
            tr.pos = z
            return tr
        prev_vel = tr.vel
        if reported_vel is not None:
            tr.pos, tr.vel, tr.velocity_reported = z, reported_vel, True
        else:
            radar = self.cfg.radar
            tr.pos, tr.vel = alpha_beta(
                tr.pos, tr.vel, z, dt, tr.updates == 1, radar.alpha, radar.beta
            )
            speed = float(np.linalg.norm(tr.vel))
            if speed > _MAX_SPEED_MPS:  # a teleport: restart the track here
                tr.vel = np.zeros(3)
                tr.pos, tr.updates = z, 0
                self.jumps += 1
        # From the third point on, a radar track's velocity is its filter's, not a first guess.
        if reported_vel is not None or tr.updates >= 2:
            tr.turn_rate = float(turn_rate(prev_vel, tr.vel, dt, tr.turn_rate))
        tr.t_s = t_s
        tr.updates += 1
        return tr

    def radar(self, m, own: Ownship) -> str | None:
        """OBSTACLE_DISTANCE_3D; returns why it was rejected, or None."""
        if m.sensor_type != mav.MAV_DISTANCE_SENSOR_RADAR or m.frame != mav.MAV_FRAME_BODY_FRD:
            return "not a RADAR track in BODY_FRD"
        xyz = np.array([m.x, m.y, m.z], dtype=float)
        if not np.isfinite(xyz).all() or np.abs(xyz).max() > 20000:
            return "position not finite or beyond 20 km"
        if own.origin is None:
            return "no ownship fix yet"
        t = m.time_boot_ms / 1000.0
        pose = own.pose_at(t)
        if pose is None:
            return f"time_boot_ms not within the last {POSE_HISTORY_S:.0f} s of fixes and ATTITUDE"
        pos, yaw, pitch, roll = pose
        self._filter(
            ("radar", int(m.obstacle_id)), pos + frd_to_ned(xyz, yaw, pitch, roll), t, None
        )
        self._bound(own)
        return None

    def adsb(self, m, own: Ownship, home_amsl_m: float | None) -> str | None:
        """ADSB_VEHICLE; returns why it was rejected, or None."""
        flags = m.flags
        if not flags & mav.ADSB_FLAGS_VALID_COORDS:
            return "coordinates flagged invalid"
        if m.tslc > self.cfg.adsb_max_age_s:
            return "report too old (tslc)"
        alt = m.altitude / 1000.0 if flags & mav.ADSB_FLAGS_VALID_ALTITUDE else None
        vel = None
        if flags & mav.ADSB_FLAGS_VALID_VELOCITY and flags & mav.ADSB_FLAGS_VALID_HEADING:
            spd, hdg = m.hor_velocity / 100.0, math.radians(m.heading / 100.0)
            if abs(m.ver_velocity) < 32767 and m.heading < 36000:
                vel = (spd * math.cos(hdg), spd * math.sin(hdg), -m.ver_velocity / 100.0)
            else:
                self.notes.append("velocity not plausible: estimated from positions")
        rep = Report(int(m.ICAO_address), m.lat / 1e7, m.lon / 1e7, alt, vel, 0.0, "mavlink")
        return self.report(rep, own, home_amsl_m, age_s=float(m.tslc))

    def report(self, rep: Report, own: Ownship, home_amsl_m: float | None,
               age_s: float = 0.0) -> str | None:  # fmt: skip
        """One ADS-B position, from ADSB_VEHICLE or a local receiver, ``age_s`` old;
        returns why it was rejected, or None. One address is one track whatever
        source reports it (``_adsb_key``)."""
        lat, lon = rep.lat_deg, rep.lon_deg
        if not (-90 <= lat <= 90 and -180 <= lon <= 180) or (lat == 0 and lon == 0):
            return "lat/lon out of range"  # (NaN fails every comparison)
        if own.origin is None:
            return "no ownship fix yet"
        if rep.icao == self.cfg.own_icao:
            return "the ownship's own ICAO address"
        n, e, _ = geodetic_to_ned(own.origin, lat, lon, 0.0)
        alt = own.alt_m  # unknown height: the conservative assumption
        if rep.alt_amsl_m is not None and home_amsl_m is not None:
            alt = rep.alt_amsl_m - home_amsl_m
            if not abs(alt) <= 20000:
                self.notes.append("altitude not plausible: taken as co-altitude")
                alt = own.alt_m
        vel = None
        if rep.vel_ned is not None:
            vel = np.array(rep.vel_ned, dtype=float)
            if not (math.hypot(vel[0], vel[1]) <= _MAX_SPEED_MPS and abs(vel[2]) < 327.67):
                self.notes.append("velocity not plausible: estimated from positions")
                vel = None
        pos = np.array([float(n), float(e), -alt])
        if vel is not None:
            pos = pos + vel * age_s  # the report is age_s seconds old
        rel = pos - own.position_ned()
        if (
            math.hypot(rel[0], rel[1]) < 20
            and abs(rel[2]) < 10
            and (vel is None or np.linalg.norm(vel - np.array(own.vel_ned)) < 3)
        ):
            return "a report of the ownship itself"
        t = own.vehicle_time_s
        self._filter(self._adsb_key(rep.icao, pos, t), pos, t, vel)
        self._bound(own)
        return None

    def _adsb_key(self, icao: int, pos: np.ndarray, t_s: float) -> tuple[str, int]:
        """The track a report belongs to. Reports of one address that are
        ADSB_GATE_M apart are kept as separate tracks (up to ADSB_SLOTS): two
        aircraft sharing an address, a spoofer or a jump. Either may be real, so
        both are avoided until one goes stale (track_timeout_s)."""
        keys = [(f"adsb#{k}" if k else "adsb", icao) for k in range(ADSB_SLOTS)]
        live = [k for k in keys if k in self.tracks]
        if not live:
            return keys[0]
        dist = {k: float(np.linalg.norm(self.tracks[k].at(t_s) - pos)) for k in live}
        nearest = min(live, key=dist.__getitem__)
        if dist[nearest] <= ADSB_GATE_M:
            return nearest
        self.duplicates += 1
        self.notes.append("report does not fit its ICAO address's track: tracked separately")
        free = [k for k in keys if k not in self.tracks]
        if free:
            return free[0]
        oldest = min(live, key=lambda k: self.tracks[k].t_s)
        del self.tracks[oldest]
        return oldest

    def _bound(self, own: Ownship) -> None:
        """Over ``max_tracks``, drop the farthest tracks down to 90 % of it: in bulk,
        so that a flood of addresses costs one sort per many reports, not a scan each."""
        if len(self.tracks) <= self.cfg.max_tracks:
            return
        here = own.position_ned()
        by_distance = sorted(
            self.tracks, key=lambda k: float(np.linalg.norm(self.tracks[k].pos - here))
        )
        for key in by_distance[int(0.9 * self.cfg.max_tracks) :]:
            del self.tracks[key]
            self.dropped += 1

    def expire(self, t_s: float, own: Ownship) -> None:
        """Drop the tracks not updated for ``track_timeout_s``, except radar tracks
        predicted outside the radar's view (``sensing.radar_track_kept``)."""
        timeout = self.cfg.track_timeout_s
        stale = [k for k, tr in self.tracks.items() if t_s - tr.t_s > timeout]
        if not stale:
            return
        radar = [k for k in stale if k[0] == "radar"]
        if radar and own.origin is not None:
            tracks = [self.tracks[k] for k in radar]
            age = np.array([t_s - tr.t_s for tr in tracks])
            rel = np.array([tr.at(t_s) for tr in tracks]) - own.position_ned()
            keep = radar_track_kept(age, rel, own.yaw_rad, own.pitch_rad, own.roll_rad,
                                    self.cfg.radar, timeout)  # fmt: skip
            kept = {k for k, kk in zip(radar, keep, strict=True) if kk}
            stale = [k for k in stale if k not in kept]
        for key in stale:
            del self.tracks[key]

    def arrays(self, t_s: float) -> tuple[list, np.ndarray, np.ndarray, np.ndarray]:
        """(keys, positions (1, K, 3) at t_s, velocities (1, K, 3), turn rates (1, K))."""
        keys = list(self.tracks)
        if not keys:
            return keys, np.zeros((1, 0, 3)), np.zeros((1, 0, 3)), np.zeros((1, 0))
        tracks = list(self.tracks.values())
        rate = np.array([tr.turn_rate for tr in tracks])
        age = t_s - np.array([tr.t_s for tr in tracks])
        pos0, vel0 = np.array([tr.pos for tr in tracks]), np.array([tr.vel for tr in tracks])
        pos, vel = coast(pos0, vel0, rate, age)  # Track.at, for all
        return keys, pos[None], vel[None], rate[None]
