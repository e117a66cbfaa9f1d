"""Hostile and absurd input against a real fisra-companion process over UDP.

The test plays the autopilot: a UDP peer speaking MAVLink 2 with pymavlink."""

from __future__ import annotations

import json
import os
import signal
import struct
import time

import numpy as np
import pytest
from conftest import SCENARIOS
from mav import free_base_port, mav, mavutil, start, wait_bound

from fisra_companion.fasttime.metrics import NMAC, track_separation


class Autopilot:
    """A pymavlink peer that sends to the companion's port, like ArduPlane does."""

    def __init__(self, port: int):
        self.conn = mavutil.mavlink_connection(
            f"udpout:127.0.0.1:{port}", source_system=1, source_component=1
        )
        self.sock = self.conn.port

    def heartbeat(self, mode=10):
        self.conn.mav.heartbeat_send(mav.MAV_TYPE_FIXED_WING, mav.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                     mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mav.MAV_MODE_FLAG_SAFETY_ARMED, mode, 4)  # fmt: skip

    def position(self, t_ms, lat=-35.363262, lon=149.165237, rel_alt_m=300.0, vn=25.0):
        self.conn.mav.global_position_int_send(t_ms, int(lat * 1e7), int(lon * 1e7), int((584 + rel_alt_m) * 1000),
                                               int(rel_alt_m * 1000), int(vn * 100), 0, 0, 0)  # fmt: skip

    def messages(self, seconds: float) -> list:
        end, out = time.monotonic() + seconds, []
        while time.monotonic() < end:
            m = self.conn.recv_match(blocking=True, timeout=0.1)
            if m is not None:
                out.append(m)
        return out


def companion(port, log, *extra):
    return start("fisra-companion", "--udp", port, "--log", log, *extra)


def stop(p) -> tuple[int, float]:
    t0 = time.monotonic()
    p.send_signal(signal.SIGTERM)
    rc = p.wait(10)
    return rc, time.monotonic() - t0


def listening(tmp_path, *extra):
    """A companion on a free port, logging to c.jsonl, and an Autopilot peer for it."""
    port = free_base_port(1)
    log = tmp_path / "c.jsonl"
    p = companion(port, log, "--quiet", *extra)
    wait_bound(port, procs=(p,))
    return p, Autopilot(port), log, port


def events(log) -> list[dict]:
    return [json.loads(x) for x in log.read_text().splitlines()]


def stats(log) -> dict:
    return next(e for e in reversed(events(log)) if e["event"] == "stats")


def test_fuzz_100k_datagrams_then_still_alive_and_identical(tmp_path):
    p, ap, log, port = listening(tmp_path)
    rng = np.random.default_rng(1)
    dest = ("127.0.0.1", port)
    # Real frames to mutate: MAVLink 2 and MAVLink 1, several message ids.
    m2 = mav.MAVLink(None, srcSystem=1, srcComponent=1)
    frames = [
        m2.heartbeat_encode(1, 3, 0, 10, 4).pack(m2),
        m2.global_position_int_encode(
            1000, -353632620, 1491652370, 884000, 300000, 2500, 0, 0, 0
        ).pack(m2),
        m2.adsb_vehicle_encode(1, 0, 0, 0, 0, 0, 0, 0, b"x", 0, 0, 0, 0).pack(m2),
        m2.obstacle_distance_3d_encode(0, 3, 12, 1, 1.0, 2.0, 3.0, 1, 700).pack(m2),
    ]
    m1 = mav.MAVLink(None, srcSystem=1, srcComponent=1)
    m1.WIRE_PROTOCOL_VERSION = "1.0"
    sent = 0
    sock = ap.sock
    for k in range(100_000):
        kind = k % 5
        if kind == 0:
            data = rng.bytes(int(rng.integers(1, 300)))  # noise
        elif kind == 1:
            f = frames[k % len(frames)]
            data = f[: int(rng.integers(1, len(f)))]  # truncated
        elif kind == 2:
            f = bytearray(frames[k % len(frames)])
            f[-1] ^= 0xFF  # bad CRC
            data = bytes(f)
        elif kind == 3:  # MAVLink 1 framing of a heartbeat from a stranger
            data = bytes([0xFE, 9, k % 256, 77, 1, 0]) + rng.bytes(9) + rng.bytes(2)
        else:  # a well-formed v2 header with an unknown message id
            data = (
                bytes([0xFD, 4, 0, 0, k % 256, 1, 1])
                + struct.pack("<I", 0x7FFF00 + k % 200)[:3]
                + rng.bytes(6)
            )
        sock.sendto(data, dest)
        sent += 1
        if k % 2000 == 0:
            time.sleep(0.005)  # let it breathe: we test robustness, not the kernel's buffers
    assert p.poll() is None, p.stderr.read()
    # Still heartbeating, and it behaves as on a fresh link: it finds the autopilot
    # and asks for its streams.
    ap.heartbeat()
    time.sleep(0.5)
    ap.heartbeat()
    # Asked one at a time, each after 1 s without an answer (this autopilot never answers).
    msgs = ap.messages(7.0)
    kinds = {m.get_type() for m in msgs}
    assert "HEARTBEAT" in kinds
    hb = next(m for m in msgs if m.get_type() == "HEARTBEAT")
    assert hb.type == mav.MAV_TYPE_ONBOARD_CONTROLLER and hb.get_srcComponent() == 196
    asked = {
        m.param1
        for m in msgs
        if m.get_type() == "COMMAND_LONG" and m.command == mav.MAV_CMD_SET_MESSAGE_INTERVAL
    }
    assert {33, 30, 74, 62} <= asked, (
        p.stderr.read1(4000) if p.poll() is not None else stop(p) and p.stderr.read()[-3000:]
    )
    rc, _ = stop(p)
    assert rc == 0
    st = stats(log)["counters"]
    assert st["received"] > 0 and st["bad_data"] > 1000
    print(f"fuzzed {sent} datagrams; counters {st['bad_data']} bad, {st['received']} received")


def test_absurd_values_are_rejected_per_field_and_never_tracked(tmp_path):
    p, ap, log, _ = listening(tmp_path)
    ap.heartbeat()
    ap.heartbeat()
    ap.messages(0.5)
    t = 1000
    for _ in range(12):  # an autopilot that reports no position status: 10 consistent fixes first
        ap.position(t)
        t += 100
    send = ap.conn.mav
    inf, nan = float("inf"), float("nan")
    # Radar tracks with NaN / inf, right ahead.
    send.obstacle_distance_3d_send(
        t, mav.MAV_DISTANCE_SENSOR_RADAR, mav.MAV_FRAME_BODY_FRD, 1, nan, 0.0, 0.0, 1, 741
    )
    send.obstacle_distance_3d_send(
        t, mav.MAV_DISTANCE_SENSOR_RADAR, mav.MAV_FRAME_BODY_FRD, 2, 100.0, inf, 0.0, 1, 741
    )
    ok = (
        mav.ADSB_FLAGS_VALID_COORDS
        | mav.ADSB_FLAGS_VALID_ALTITUDE
        | mav.ADSB_FLAGS_VALID_HEADING
        | mav.ADSB_FLAGS_VALID_VELOCITY
    )
    lat, lon = int(-35.362 * 1e7), int(149.165237 * 1e7)
    far = int(-35.30 * 1e7)  # 7 km north: no threat even where a field is only partly usable
    send.adsb_vehicle_send(
        11, 2**31 - 1, lon, 1, 884000, 18000, 2500, 0, b"BAD", 14, 0, ok, 0
    )  # lat out of range
    send.adsb_vehicle_send(
        12, lat, lon, 1, 884000, 18000, 2500, 0, b"OLD", 14, 255, ok, 0
    )  # tslc saturated
    send.adsb_vehicle_send(
        13, lat, lon, 1, 884000, 18000, 2500, 0, b"NOPOS", 14, 0, 0, 0
    )  # coords flagged invalid
    send.adsb_vehicle_send(
        14, far, lon, 1, 2**31 - 1, 18000, 65535, 0, b"FAST", 14, 0, ok, 0
    )  # alt and speed absurd
    # Ownship fixes: 0/0, and a jump of 50 km in 0.1 s.
    send.global_position_int_send(t + 100, 0, 0, 0, 0, 0, 0, 0, 0)
    ap.position(t + 200, lat=-35.8)
    for k in range(20):
        ap.position(t + 300 + 100 * k)
        time.sleep(0.01)
    ap.messages(1.0)
    assert p.poll() is None
    rc, _ = stop(p)
    assert rc == 0
    rejected = stats(log)["counters"]["rejected"]
    text = json.dumps(rejected)
    for expected in ("position not finite", "lat/lon out of range", "report too old", "coordinates flagged invalid",
                     "lat/lon out of range or 0/0", "position jumped", "altitude not plausible",
                     "velocity not plausible"):  # fmt: skip
        assert expected in text, (expected, sorted(rejected))
    assert "ra" not in {e["event"] for e in events(log)}  # nothing absurd became a threat


def test_sigterm_mid_resolution_restores_the_mode_and_exits_within_2_s(tmp_path):
    base = free_base_port(2)
    logs = [tmp_path / f"c{k}.jsonl" for k in range(2)]
    procs = [companion(base + k, logs[k], "--quiet") for k in range(2)]
    wait_bound(base, base + 1, procs=procs)
    truth = tmp_path / "truth.csv"
    sitl = start(
        "fisra-sitl",
        SCENARIOS / "paper-head-on.yaml",
        "--port",
        base,
        "--speedup",
        5,
        "--truth",
        truth,
    )
    try:
        end = time.monotonic() + 60
        while time.monotonic() < end and not any(
            '"take"' in line for line in logs[0].read_text().splitlines() if logs[0].exists()
        ):
            time.sleep(0.05)
        time.sleep(0.5)  # now in GUIDED, resolving
        rc, took = stop(procs[0])
        assert rc == 0 and took < 2.0
        assert sitl.wait(120) == 0
    finally:
        for q in procs[1:]:
            q.send_signal(signal.SIGTERM)
            q.wait(10)
    from fisra_companion.formats import trajectory

    tr = trajectory.read(truth)["uav1"]
    guided = np.nonzero(tr["avoiding"] > 0)[0]
    assert guided.size > 0
    assert tr["avoiding"][-100:].max() == 0  # handed back: AUTO again to the end


@pytest.mark.skipif(os.environ.get("FISRA_SKIP_SIGNING") == "1", reason="opt-out")
def test_signing_refuses_unsigned_and_works_with_the_signed_sitl(tmp_path):
    key = tmp_path / "key"
    key.write_bytes(os.urandom(32))
    os.chmod(key, 0o644)
    port = free_base_port(1)
    bad = start("fisra-companion", "--udp", port, "--signing-key", key)
    assert bad.wait(10) == 2 and "readable by others" in bad.stderr.read()
    os.chmod(key, 0o600)
    base = free_base_port(2)
    logs = [tmp_path / f"c{k}.jsonl" for k in range(2)]
    procs = [companion(base + k, logs[k], "--quiet", "--signing-key", key) for k in range(2)]
    wait_bound(base, base + 1, procs=procs)
    truth = tmp_path / "truth.csv"
    sitl = start("fisra-sitl", SCENARIOS / "paper-head-on.yaml", "--port", base, "--speedup", 10, "--truth", truth,
                 "--signing-key", key)  # fmt: skip
    assert sitl.wait(120) == 0
    for q in procs:
        q.send_signal(signal.SIGTERM)
        assert q.wait(10) == 0
    from fisra_companion.formats import trajectory

    t = trajectory.read(truth)
    h, v = track_separation(t["uav1"], t["uav2"])
    assert not NMAC.contains(h, v).any()  # resolved, signed
    # An unsigned autopilot is not heard at all.
    port = free_base_port(1)
    log = tmp_path / "u.jsonl"
    p = start("fisra-companion", "--udp", port, "--signing-key", key, "--log", log)
    wait_bound(port, procs=(p,))
    ap = Autopilot(port)
    ap.heartbeat()
    ap.heartbeat()
    msgs = ap.messages(2.0)
    assert not any(m.get_type() == "COMMAND_LONG" for m in msgs)  # it never found an autopilot
    p.send_signal(signal.SIGTERM)
    assert p.wait(10) == 0
    assert stats(log)["counters"]["bad_data"] >= 1


def test_ownship_telemetry_silence_stops_commanding_and_recovers(tmp_path):
    p, ap, log, _ = listening(tmp_path)
    ok = (
        mav.ADSB_FLAGS_VALID_COORDS
        | mav.ADSB_FLAGS_VALID_ALTITUDE
        | mav.ADSB_FLAGS_VALID_HEADING
        | mav.ADSB_FLAGS_VALID_VELOCITY
    )
    threat_lat = int((-35.363262 + 400 / 111_320) * 1e7)
    mode, t = 10, 1000
    commands = {"before": 0, "silent": 0, "after": 0}

    def phase(name, seconds, positions=True):
        nonlocal mode, t
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            ap.heartbeat(mode)
            if positions:
                for _ in range(10):
                    t += 100
                    ap.position(t)
                    ap.conn.mav.adsb_vehicle_send(
                        7,
                        threat_lat,
                        int(149.165237e7),
                        1,
                        884000,
                        18000,
                        2500,
                        0,
                        b"T",
                        14,
                        0,
                        ok,
                        0,
                    )
                    for m in ap.messages(0.1):
                        if m.get_type() == "COMMAND_LONG" and m.command == mav.MAV_CMD_DO_SET_MODE:
                            mode = int(m.param2)
                        if m.get_type() == "COMMAND_INT":
                            commands[name] += 1
            else:
                for m in ap.messages(1.0):
                    if m.get_type() == "COMMAND_INT":
                        commands[name] += 1

    phase("before", 3)
    phase("silent", 4, positions=False)
    phase("after", 3)
    rc, _ = stop(p)
    assert rc == 0
    texts = [e["text"] for e in events(log) if e["event"] == "telemetry"]
    assert any("silent" in x for x in texts) and any("back" in x for x in texts), texts
    assert commands["before"] > 0 and commands["after"] > 0
    assert commands["silent"] <= 3  # at most what was in flight when the fix went stale


_ADSB_OK = (
    mav.ADSB_FLAGS_VALID_COORDS
    | mav.ADSB_FLAGS_VALID_ALTITUDE
    | mav.ADSB_FLAGS_VALID_HEADING
    | mav.ADSB_FLAGS_VALID_VELOCITY
)
_LAT0, _LON0 = -35.363262, 149.165237  # the ownship's fixed position (Autopilot.position)


def adsb(ap, icao, north_m=0.0, east_m=0.0, vn=-25.0, alt_m=300.0):
    """An ADS-B report north_m / east_m of the ownship, flying north at ``vn`` m/s."""
    lat = _LAT0 + north_m / 111_320
    lon = _LON0 + east_m / (111_320 * np.cos(np.radians(_LAT0)))
    heading = 0 if vn >= 0 else 18000
    ap.conn.mav.adsb_vehicle_send(icao, int(lat * 1e7), int(lon * 1e7), 1, int((584 + alt_m) * 1000),
                                  heading, int(abs(vn) * 100), 0, b"T", 14, 0, _ADSB_OK, 0)  # fmt: skip


def feed(tmp_path, seconds: float, traffic, *extra) -> tuple[list, dict, str, float]:
    """A companion fed an ownship fix (flying north at 25 m/s, 300 m above a 584 m
    home) and ``traffic(ap, t_s)`` every 0.1 s; returns its events, its last stats
    event, its stderr and the wall time the feed began."""
    p, ap, log, _ = listening(tmp_path, *extra)
    t_ms, t0 = 1000, time.time()
    for k in range(round(seconds * 10)):
        if k % 10 == 0:
            ap.heartbeat()
        t_ms += 100
        ap.position(t_ms)
        traffic(ap, k / 10)
        ap.messages(0.1)
    assert p.poll() is None
    assert stop(p)[0] == 0
    return events(log), stats(log), p.stderr.read(), t0


def fly_traffic(tmp_path, seconds: float, traffic, *extra) -> tuple[dict, float | None]:
    """``feed``'s rejection counters, and when its first RA came [s of traffic]."""
    evs, st, _, t0 = feed(tmp_path, seconds, traffic, *extra)
    ras = [e["t_wall"] - t0 for e in evs if e["event"] == "ra"]
    return st["counters"]["rejected"], (ras[0] if ras else None)


def test_own_adsb_reports_are_not_traffic(tmp_path):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text("own_icao: 777\n")

    def traffic(ap, t):
        adsb(ap, 777, north_m=400.0)  # our own address, even where a threat would be
        adsb(ap, 778, vn=25.0)  # our own position and velocity under another address

    counts, first_ra = fly_traffic(tmp_path, 3.0, traffic, "--config", cfg)
    assert counts["ADSB_VEHICLE: the ownship's own ICAO address"] >= 5
    assert counts["ADSB_VEHICLE: a report of the ownship itself"] >= 5
    assert first_ra is None


def test_duplicate_icao_with_conflicting_positions_keeps_both(tmp_path):
    """Address 7 is a head-on threat 400 m ahead *and*, reported just after it each
    cycle, a harmless aircraft 7 km east. A table keyed by address alone sees only
    the latter; both must be avoided until one goes stale."""

    def traffic(ap, t):
        adsb(ap, 7, north_m=400.0 - 25.0 * t)
        adsb(ap, 7, east_m=7000.0, vn=0.0)

    counts, first_ra = fly_traffic(tmp_path, 3.0, traffic)
    assert first_ra is not None and first_ra < 2.0
    assert (
        counts["ADSB_VEHICLE: report does not fit its ICAO address's track: tracked separately"]
        >= 1
    )


def test_intruder_that_teleports_is_tracked_where_it_now_is(tmp_path):
    """Address 9 flies 7 km away, then is suddenly reported 400 m ahead, head-on."""

    def traffic(ap, t):
        if t < 2.0:
            adsb(ap, 9, north_m=7000.0)
        else:
            adsb(ap, 9, north_m=400.0 - 25.0 * (t - 2.0))

    counts, first_ra = fly_traffic(tmp_path, 4.0, traffic)
    assert first_ra is not None and 2.0 < first_ra < 3.5
    assert sum(v for k, v in counts.items() if "does not fit" in k) == 1


def test_500_adsb_targets_and_radar_tracks_keep_the_rate_and_the_threat_is_resolved(tmp_path):
    """A 30 s cut of the load run (benchmarks/soak_service.py runs it for 10 min)."""
    from load import soak

    r = soak(tmp_path / "c.jsonl", 30.0, threat_every_s=12.0)
    assert r["alive"] and r["exit"] == 0
    assert r["decisions_per_s"] >= 9.0, r  # one decision per 10 Hz ownship fix
    assert r["tracks_at_end"] >= 500 + 16
    due = [th for th in r["threats"] if th["appeared_s"] < r["wall_s"] - 5]
    assert len(due) >= 2 and all(th["alert_s"] is not None and th["alert_s"] < 2.0 for th in due), (
        r["threats"]
    )
    rss = [m for t, m in r["rss_mib"] if t >= 10]
    assert max(rss) - min(rss) < 15, r["rss_mib"]


def test_other_system_ids_are_ignored_for_control(tmp_path):
    """Once the autopilot (system 1) is adopted and a real threat is being resolved,
    an impostor (system 2, component 1) that heartbeats LOITER, as a pilot override
    would look, and claims another ownship fix changes nothing: the resolution goes
    on, and the impostor's messages are counted."""
    p, ap, log, port = listening(tmp_path)
    impostor = mavutil.mavlink_connection(
        f"udpout:127.0.0.1:{port}", source_system=2, source_component=1
    )
    ap.heartbeat()
    ap.heartbeat()
    ap.messages(0.3)
    mode, t_ms, commands = 10, 1000, 0
    for k in range(40):
        t_ms += 100
        if k % 5 == 0:
            ap.heartbeat(mode)
            impostor.mav.heartbeat_send(mav.MAV_TYPE_FIXED_WING, mav.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                        mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 12, 4)  # fmt: skip
        ap.position(t_ms)
        impostor.mav.global_position_int_send(t_ms, int((_LAT0 + 0.05) * 1e7), int(_LON0 * 1e7), 884000,
                                              300000, 2500, 0, 0, 0)  # fmt: skip
        adsb(ap, 5, north_m=500.0 - 50.0 * k / 10)  # a head-on threat for the real ownship
        for m in ap.messages(0.1):
            if m.get_type() == "COMMAND_LONG" and m.command == mav.MAV_CMD_DO_SET_MODE:
                mode = int(m.param2)
            commands += m.get_type() == "COMMAND_INT"
    assert p.poll() is None and stop(p)[0] == 0
    kinds = {e["event"] for e in events(log)}
    assert {"ra", "take"} <= kinds and "override" not in kinds, kinds
    assert mode == 15 and commands > 5  # still in GUIDED, still commanding
    counters = stats(log)["counters"]
    assert counters["ignored_source"] >= 40
    assert not any(
        "jumped" in k for k in counters["rejected"]
    )  # its fixes never reached the estimator
