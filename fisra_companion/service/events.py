"""What the service tells: state changes as a log line, a JSON line and a
STATUSTEXT (``Reporter``), COLLISION reports per threat (``ThreatReports``),
and the counters of what it received and rejected (``Counters``)."""

from __future__ import annotations

import json
import logging
import math
import resource
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.core.detection import RA, TA
from fisra_companion.core.geometry import relative
from fisra_companion.core.wellclear import PREVENTIVE
from fisra_companion.service.ownship import Ownship

log = logging.getLogger("fisra_companion.service")
log.addHandler(logging.NullHandler())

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


class Reporter:
    """State changes and stats, to the log, the JSON events file and the GCS.
    ``send`` sends a MAVLink message; ``vehicle_time`` gives the vehicle's time [s]."""

    def __init__(self, send: Callable, vehicle_time: Callable[[], float], log_path: Path | None):
        self.send = send
        self.vehicle_time = vehicle_time
        self.events = open(log_path, "a", buffering=1) if log_path else None  # noqa: SIM115
        self.listeners: list = []  # callables given every event dict (``fisra replay``)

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
        doc = {"t_wall": round(time.time(), 3), "t_vehicle": round(self.vehicle_time(), 3),
               "event": event, "text": text, **({"detail": detail} if detail else {}), **fields}  # fmt: skip
        if self.events:
            self.events.write(json.dumps(doc) + "\n")
        for listener in self.listeners:
            listener(doc)
        line = f"{STATUSTEXT_PREFIX}{text}"
        if len(line) > STATUSTEXT_CHARS:  # a bug, not a pilot's problem: never cut silently
            log.error("STATUSTEXT over %d characters, cut: %r", STATUSTEXT_CHARS, line)
        self.send(mav.MAVLink_statustext_message(severity, line[:STATUSTEXT_CHARS].encode(), 0, 0))

    def stats(self, counters: Counters, commands_sent, tracks: int) -> None:
        """A ``stats`` event: the counters, the table's size and the peak memory."""
        if self.events:
            peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # Linux: KiB
            self.events.write(json.dumps({"t_wall": round(time.time(), 3), "event": "stats",
                                          "counters": counters.as_dict(),
                                          "commands_sent": commands_sent,
                                          "tracks": tracks,
                                          "peak_rss_mib": round(peak_mib, 1)}) + "\n")  # fmt: skip

    def close(self) -> None:
        if self.events:
            self.events.close()


class ThreatReports:
    """A ``preventive`` event when a track first alerts for well clear, a TA event
    when it reaches TA level, and a COLLISION message per track at TA level or
    above, at most once a second each."""

    def __init__(self, report: Callable, send: Callable):
        self.report, self.send = report, send
        self.last_collision_report: dict = {}
        self.last_levels: dict = {}
        self.last_wc: dict = {}

    def update(self, keys, pos, vel, levels, own: Ownship, advisory: bool, now: float,
               wc_levels=None) -> None:  # fmt: skip
        """``keys`` (K,) track keys, ``pos``/``vel`` (1, K, 3) NED [m, m/s] and
        ``levels`` (K,) their alert levels, ``wc_levels`` (K,) their well-clear alert
        levels (``core.wellclear``), against the ownship ``own``."""
        if not keys:
            return
        if wc_levels is not None:
            prev_wc, self.last_wc = self.last_wc, {}
            for key, wc in zip(keys, wc_levels, strict=True):
                self.last_wc[key] = int(wc)
                if wc >= PREVENTIVE and prev_wc.get(key, 0) < PREVENTIVE:
                    self.report("preventive", f"WC: {track_name(key)} preventive",
                                mav.MAV_SEVERITY_WARNING, threat=threat_id(key))  # fmt: skip
        own_pos, own_vel = own.position_ned(), np.array(own.vel_ned)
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
                if level == RA and not advisory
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
