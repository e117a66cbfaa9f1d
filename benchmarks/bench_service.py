"""Latency of fisra-companion from the arrival of an ownship GLOBAL_POSITION_INT
to the command datagram on the wire (p50, p99), with 1, 50 and 200 tracked
intruders; its CPU at 10 Hz and its resident memory. A real process over UDP;
this script plays the autopilot. A count suffixed ``r`` (``200r``) makes the
threat a radar track instead of an ADS-B report: the FIS's vertical escape and
the radar-ADS-B association then run every cycle.

    python benchmarks/bench_service.py            # 1 50 200 1r 200r
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MAVLINK20", "1")

import numpy as np
import psutil
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

LAT, LON = -35.363262, 149.165237
CONFIG = "min_heading_change_deg: 0\nmin_altitude_change_m: 0\nmin_speed_change_mps: 0\ncommand_rate_hz: 1000\nresend_s: 0\n"


def free_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def run(n_intruders: int, radar: bool = False, samples: int = 300) -> dict:
    port = free_port()
    cfg = Path(tempfile.mkdtemp()) / "bench.yaml"
    cfg.write_text(CONFIG)
    exe = str(Path(sys.executable).parent / "fisra-companion")
    proc = subprocess.Popen(
        [exe, "--udp", str(port), "--quiet", "--config", str(cfg)], stderr=subprocess.DEVNULL
    )
    ps = psutil.Process(proc.pid)
    time.sleep(1.5)
    ap = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=1, source_component=1)
    mode = 10
    t_ms = 1000

    def heartbeat():
        ap.mav.heartbeat_send(mav.MAV_TYPE_FIXED_WING, mav.MAV_AUTOPILOT_ARDUPILOTMEGA,
                              mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mav.MAV_MODE_FLAG_SAFETY_ARMED, mode, 4)  # fmt: skip

    def position():
        ap.mav.global_position_int_send(
            t_ms, int(LAT * 1e7), int(LON * 1e7), 884000, 300000, 2500, 0, 0, 0
        )

    def traffic():
        ok = (mav.ADSB_FLAGS_VALID_COORDS | mav.ADSB_FLAGS_VALID_ALTITUDE | mav.ADSB_FLAGS_VALID_HEADING
              | mav.ADSB_FLAGS_VALID_VELOCITY)  # fmt: skip
        if radar:  # the threat, 400 m ahead on the nose, seen by radar (body FRD)
            ap.mav.obstacle_distance_3d_send(t_ms, mav.MAV_DISTANCE_SENSOR_RADAR, mav.MAV_FRAME_BODY_FRD,
                                             1, 400.0, 0.0, 0.0, 1.0, 741.0)  # fmt: skip
        for k in range(int(radar), n_intruders):
            # The first is a head-on threat 400 m ahead; the others are 3-8 km away.
            north = 400.0 if k == 0 else 3000.0 + 25.0 * k
            lat = LAT + north / 111_320.0
            ap.mav.adsb_vehicle_send(0xA00000 + k, int(lat * 1e7), int(LON * 1e7), 1, 884000, 18000, 2500, 0,
                                     f"T{k}".encode(), 14, 0, ok, 0)  # fmt: skip

    heartbeat()
    heartbeat()
    position()
    traffic()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:  # wait for the switch to GUIDED, then report it
        m = ap.recv_match(blocking=True, timeout=0.1)
        if (
            m is not None
            and m.get_type() == "COMMAND_LONG"
            and m.command == mav.MAV_CMD_DO_SET_MODE
        ):
            mode = int(m.param2)
            break
        t_ms += 100
        position()
    heartbeat()
    lat_ms = []
    cpu0, wall0 = ps.cpu_times(), time.monotonic()
    for k in range(samples):
        if k % 10 == 0:
            heartbeat()
            traffic()
        t_ms += 100
        while ap.recv_match(blocking=False) is not None:  # drop stale replies
            pass
        sent = time.perf_counter()
        position()
        end = sent + 0.09
        while time.perf_counter() < end:
            m = ap.recv_match(blocking=True, timeout=0.01)
            if m is not None and m.get_type() == "COMMAND_INT":
                lat_ms.append((time.perf_counter() - sent) * 1000)
                break
        time.sleep(max(0.0, sent + 0.1 - time.perf_counter()))  # 10 Hz
    cpu1, wall1 = ps.cpu_times(), time.monotonic()
    rss = ps.memory_info().rss / 2**20
    proc.terminate()
    proc.wait(10)
    busy = (cpu1.user + cpu1.system - cpu0.user - cpu0.system) / (wall1 - wall0)
    a = np.array(lat_ms) if lat_ms else np.array([np.nan])
    return {"n": f"{n_intruders}{'r' if radar else ''}", "answered": len(lat_ms), "p50": np.percentile(a, 50), "p99": np.percentile(a, 99),
            "cpu": 100 * busy, "rss": rss}  # fmt: skip


def main() -> None:
    print(
        f"{'intruders':>9} {'answered':>9} {'p50 ms':>8} {'p99 ms':>8} {'CPU % of a core':>16} {'RSS MiB':>8}"
    )
    for arg in sys.argv[1:] or ("1", "50", "200", "1r", "200r"):
        r = run(int(arg.rstrip("r")), radar=arg.endswith("r"))
        print(
            f"{r['n']:>9} {r['answered']:>9} {r['p50']:>8.2f} {r['p99']:>8.2f} {r['cpu']:>16.1f} {r['rss']:>8.1f}"
        )


if __name__ == "__main__":
    main()
