"""A load run against a real fisra-companion process: this peer plays an
autopilot that forwards 500 ADS-B targets at 2 Hz and radar tracks at 10 Hz,
with a head-on threat appearing every ``threat_every_s``. Shared by
``test_hardening.py`` (a short run) and ``benchmarks/soak_service.py`` (10 min).
"""

from __future__ import annotations

import itertools
import json
import math
import os
import time
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")

import numpy as np
import psutil
from mav import free_base_port, start, wait_bound
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

LAT, LON = -35.363262, 149.165237
M_PER_DEG = 111_320.0
ADSB_OK = (mav.ADSB_FLAGS_VALID_COORDS | mav.ADSB_FLAGS_VALID_ALTITUDE | mav.ADSB_FLAGS_VALID_HEADING
           | mav.ADSB_FLAGS_VALID_VELOCITY)  # fmt: skip
THREAT_ICAO = 0xB00000


def soak(log: Path, duration_s: float, n_adsb: int = 500, n_radar: int = 16,
         threat_every_s: float = 60.0, threat_first_s: float = 5.0, seed: int = 0) -> dict:  # fmt: skip
    """Run the load; return per-threat alert delays, RSS samples and the counters."""
    rng = np.random.default_rng(seed)
    # Background traffic 2-20 km away, flying in random directions at 15-60 m/s.
    rng_m, bearing = rng.uniform(2000, 20000, n_adsb), rng.uniform(0, 2 * math.pi, n_adsb)
    pos = np.stack([rng_m * np.cos(bearing), rng_m * np.sin(bearing)], -1)
    hdg = rng.uniform(0, 2 * math.pi, n_adsb)
    spd = rng.uniform(15, 60, n_adsb)
    vel = np.stack([spd * np.cos(hdg), spd * np.sin(hdg)], -1)
    alt = rng.uniform(100, 900, n_adsb)

    port = free_base_port(1)
    proc = start("fisra-companion", "--udp", port, "--quiet", "--log", log)
    ps = psutil.Process(proc.pid)
    wait_bound(port, procs=(proc,))
    ap = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=1, source_component=1)
    send = ap.mav
    mode, t0 = 10, time.monotonic()
    threats: list[dict] = []
    rss, cpu = [], []
    tick = 0
    while (now := time.monotonic() - t0) < duration_s:
        if tick % 10 == 0:
            send.heartbeat_send(mav.MAV_TYPE_FIXED_WING, mav.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mav.MAV_MODE_FLAG_SAFETY_ARMED, mode, 4)  # fmt: skip
            rss.append((round(now, 1), ps.memory_info().rss / 2**20))
            cpu.append(ps.cpu_times())
        t_ms = 1000 + 100 * tick
        # The ownship holds a fix (flying north at 25 m/s, as the position says nothing else).
        send.global_position_int_send(
            t_ms, int(LAT * 1e7), int(LON * 1e7), 884000, 300000, 2500, 0, 0, 0
        )
        send.attitude_send(t_ms, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # body-frame radar needs it
        # A fifth of the targets each tick: every target twice a second.
        cur = pos + vel * now
        for k in range(tick % 5, n_adsb, 5):
            lat, lon = (
                LAT + cur[k, 0] / M_PER_DEG,
                LON + cur[k, 1] / (M_PER_DEG * math.cos(math.radians(LAT))),
            )
            h = int(math.degrees(hdg[k]) * 100) % 36000
            send.adsb_vehicle_send(0xA00000 + k, int(lat * 1e7), int(lon * 1e7), 1, int((584 + alt[k]) * 1000),
                                   h, int(spd[k] * 100), 0, b"BG", 14, 0, ADSB_OK, 0)  # fmt: skip
        for j in range(n_radar):  # radar tracks 600-700 m out, 90-150 deg off the nose
            ang = math.radians(90 + 4 * j)
            r = 600 + 6 * j
            send.obstacle_distance_3d_send(t_ms, mav.MAV_DISTANCE_SENSOR_RADAR, mav.MAV_FRAME_BODY_FRD, j + 1,
                                           r * math.cos(ang), r * math.sin(ang), 0.0, 1, 741)  # fmt: skip
        # A head-on threat appears 500 m ahead, closing at 50 m/s, for 12 s.
        k = int((now - threat_first_s) // threat_every_s) if now >= threat_first_s else -1
        since = now - threat_first_s - k * threat_every_s
        if k >= 0 and since < 12.0:
            if len(threats) <= k:
                threats.append({"appeared_s": round(now, 2), "alert_s": None})
            north = 500.0 - 25.0 * since
            send.adsb_vehicle_send(THREAT_ICAO + k, int((LAT + north / M_PER_DEG) * 1e7), int(LON * 1e7), 1,
                                   884000, 18000, 2500, 0, b"THREAT", 14, 0, ADSB_OK, 0)  # fmt: skip
        end = t0 + (tick + 1) * 0.1
        while (left := end - time.monotonic()) > 0:
            m = ap.recv_match(blocking=True, timeout=left)
            if m is None:
                continue
            if m.get_type() == "COMMAND_LONG" and m.command == mav.MAV_CMD_DO_SET_MODE:
                mode = int(m.param2)
            elif (m.get_type() == "COLLISION" and m.threat_level == mav.MAV_COLLISION_THREAT_LEVEL_HIGH
                  and m.id >= THREAT_ICAO):  # fmt: skip
                i = m.id - THREAT_ICAO
                if i < len(threats) and threats[i]["alert_s"] is None:
                    threats[i]["alert_s"] = round(
                        time.monotonic() - t0 - threats[i]["appeared_s"], 2
                    )
        tick += 1
    alive = proc.poll() is None
    proc.terminate()
    rc = proc.wait(10)
    wall = time.monotonic() - t0
    events = [json.loads(x) for x in log.read_text().splitlines()]
    stats = [e for e in events if e["event"] == "stats"][-1]
    busy = [(b.user + b.system - a.user - a.system) for a, b in itertools.pairwise(cpu)]
    return {
        "alive": alive,
        "exit": rc,
        "wall_s": wall,
        "decisions_per_s": stats["counters"]["decisions"] / wall,
        "received_per_s": stats["counters"]["received"] / wall,
        "tracks_at_end": stats["tracks"],
        "threats": threats,
        "rss_mib": rss,
        "cpu_pct": 100 * float(np.mean(busy)) if busy else math.nan,
        "rejected": stats["counters"]["rejected"],
    }
