"""``fisra replay``: the service, in shadow mode, on a recorded flight.

Every frame the autopilot sent in a tlog (Mission Planner, QGroundControl,
MAVProxy, or the service's own ``--tlog``) goes, in order and with its
recorded wall time as the service's clock, through the live service's input
path and decision cycle (``Service.handle`` and ``Service.tick``); vehicle
time comes from ``time_boot_ms`` as on the aircraft. Nothing is sent
anywhere: the service runs advisory-only, so what it reports is what it
would have alerted and commanded. Frames from the companion's own component
(a recording of a flight it flew) are skipped: they are its output, not its
input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.fis import FIS
from fisra_companion.service.app import Service
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.events import track_name


class _Sink:
    """A file that swallows what the service sends."""

    def write(self, data: bytes) -> int:
        return len(data)


class _Offline:
    """The part of a pymavlink connection that the service uses to send."""

    def __init__(self, component: int):
        self.mav = mav.MAVLink(_Sink(), srcSystem=1, srcComponent=component)

    def close(self) -> None:
        pass


@dataclass
class Replay:
    """What the replayed service saw and did. Samples are per decision cycle."""

    events: list[dict] = field(default_factory=list)
    frames: int = 0
    t_boot_s: list[float] = field(default_factory=list)
    own: list[tuple] = field(
        default_factory=list
    )  # (north, east, alt, airspeed, heading_deg, avoiding, psi_c, h_c, va_c)
    traffic: dict[str, list[tuple]] = field(default_factory=dict)  # name -> (t, north, east, alt)
    counters: dict = field(default_factory=dict)

    @property
    def position_valid_at_boot_s(self) -> float | None:
        return next((e["t_boot_s"] for e in self.events if e["text"] == "position valid"), None)

    def as_json(self, source: str) -> dict:
        return {
            "tlog": source,
            "frames": self.frames,
            "position_valid_at_boot_s": self.position_valid_at_boot_s,
            "decisions": len(self.t_boot_s),
            "events": self.events,
            "counters": self.counters,
        }

    def tracks(self) -> dict[str, dict[str, np.ndarray]]:
        """The ownship and each traffic track as ``figure.draw`` takes them, over
        the span in which every one of them was tracked (traffic interpolated onto
        the ownship's decision times)."""
        t = np.array(self.t_boot_s)
        own = np.array(self.own, dtype=float).reshape(-1, 9)
        span = np.ones(t.shape, bool)
        for samples in self.traffic.values():
            ts = np.array([s[0] for s in samples])
            span &= (t >= ts.min()) & (t <= ts.max())
        out = {"ownship": {
            "t_s": t[span], "north_m": own[span, 0], "east_m": own[span, 1], "alt_m": own[span, 2],
            "airspeed_mps": own[span, 3], "heading_deg": own[span, 4], "avoiding": own[span, 5],
            "cmd_heading_deg": np.where(own[span, 5] > 0, own[span, 6], np.nan),
            "cmd_alt_m": np.where(own[span, 5] > 0, own[span, 7], np.nan),
            "cmd_airspeed_mps": np.where(own[span, 5] > 0, own[span, 8], np.nan),
        }}  # fmt: skip
        for name, samples in self.traffic.items():
            s = np.array(samples, dtype=float)
            cols = {c: np.interp(t[span], s[:, 0], s[:, k + 1])
                    for k, c in enumerate(("north_m", "east_m", "alt_m"))}  # fmt: skip
            nothing = np.full(int(span.sum()), np.nan)
            out[name] = {"t_s": t[span], **cols, "airspeed_mps": nothing, "heading_deg": nothing,
                         "avoiding": np.zeros(int(span.sum()))}  # fmt: skip
        return out


def replay(
    tlog: str | Path, fis: FIS, cfg: ServiceConfig = ServiceConfig(), fis_name: str = ""
) -> Replay:
    """Feed ``tlog`` through the service offline, as fast as it goes."""
    path = Path(tlog)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file")
    source = mavutil.mavlink_connection(str(path), dialect="ardupilotmega", notimestamps=False)
    svc = Service("", fis, cfg, advisory=True, fis_name=fis_name, conn=_Offline(cfg.component_id))
    out = Replay()
    svc.listeners.append(lambda e: out.events.append(_event(e)))
    decisions = 0
    next_tick = -math.inf
    try:
        while True:
            m = source.recv_match()
            if m is None:
                break
            out.frames += 1
            if m.get_type() != "BAD_DATA" and m.get_srcComponent() == cfg.component_id:
                continue  # the recorded companion's own output
            now = float(getattr(m, "_timestamp", 0.0))
            if now >= next_tick:  # the service's 1 Hz housekeeping, on the recorded clock
                next_tick = now + 1.0
                svc.tick(now)
            svc.handle(m, now)
            if svc.counters.decisions != decisions:
                decisions = svc.counters.decisions
                _sample(svc, out)
    finally:
        source.close()
    out.counters = svc.counters.as_dict()
    return out


def _event(doc: dict) -> dict:
    """A service event as the replay reports it (SPEC): vehicle time, the event, its
    threat (ICAO hex or radar track id) and command, null where it has none."""
    return {"t_boot_s": doc["t_vehicle"], "event": doc["event"], "text": doc["text"],
            "threat": doc.get("threat"), "command": doc.get("command")}  # fmt: skip


def _sample(svc: Service, out: Replay) -> None:
    own = svc.own
    keys, pos, d = svc.last_decision
    cmd = d.command
    out.t_boot_s.append(own.vehicle_time_s)
    out.own.append((own.north_m, own.east_m, own.alt_m, own.airspeed_mps or own.ground_speed(),
                    math.degrees(own.yaw_rad) % 360, float(d.avoiding[0]),
                    math.degrees(float(cmd.psi_c[0])) % 360, float(cmd.h_c[0]), float(cmd.va_c[0])))  # fmt: skip
    for k, key in enumerate(keys):
        p = pos[0, k]
        out.traffic.setdefault(track_name(key), []).append(
            (own.vehicle_time_s, float(p[0]), float(p[1]), -float(p[2]))
        )
