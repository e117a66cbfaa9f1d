"""A real ArduPlane from power-on (issue 17): position validity from the
autopilot's word, bounded rejection counters, per-message stream negotiation,
the two-way tlog, the ArduPlane-like boot of the SITL, and ``fisra replay`` on
the real recordings (tests/data/reference/arduplane, provenance in its README)."""

from __future__ import annotations

import json
import logging
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import DATA, HANG_GUARD_S, REFERENCE, SCENARIOS, run_cli
from mav import Gcs, free_base_port, mav, mavutil, start
from test_figure import assert_nontrivial_png
from test_service import fly, min_separation

from fisra_companion.fis import FIS, load_model
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.service.app import Service
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.ownship import JUMP_CONFIRM
from fisra_companion.service.replay import _Offline, replay
from fisra_companion.service.streams import MSG_IDS, Streams

ARDUPLANE = REFERENCE / "arduplane"
FIS_ = FIS(load_model(shipped_fis()))


@pytest.fixture(scope="module")
def replays():
    return {n: replay(ARDUPLANE / f"{n}.tlog", FIS_) for n in ("arduplane-boot", "arduplane-gps")}


def events(r, kind):
    return [e for e in r.events if e["event"] == kind]


def test_boot_recording_position_valid_at_the_fix_and_ra_against_c0ffee(replays):
    """ArduPlane before its origin: 0/0, then drift near 0/0, EKF uninitialised. The
    GPS has a 3D fix at 9.26 s and home at 10.06 s: the position is valid then, and
    not one pre-fix position is taken (the shipped service took one and went deaf)."""
    r = replays["arduplane-boot"]
    assert 9.0 <= r.position_valid_at_boot_s <= 11.0
    texts = [e["text"] for e in events(r, "position")]
    assert texts[0].startswith("no position yet") and "position valid" in texts
    assert not any("reset" in t for t in texts)
    ra = events(r, "ra")
    assert ra and ra[0]["threat"] == "C0FFEE" and ra[0]["t_boot_s"] > r.position_valid_at_boot_s
    assert set(ra[0]["command"]) == {"heading_deg", "alt_m", "airspeed_mps"}
    rejected = r.counters["rejected"]
    assert not any("jump" in k for k in rejected), rejected


def test_gps_recording_raises_the_ra_and_the_clear(replays):
    r = replays["arduplane-gps"]
    kinds = [e["event"] for e in r.events]
    assert "ra" in kinds and "clear" in kinds[kinds.index("ra") :]
    assert events(r, "ra")[0]["threat"] == "C0FFEE"


def test_replay_cli_writes_json_and_plot(tmp_path):
    out, png = tmp_path / "r.json", tmp_path / "r.png"
    res = run_cli(
        "fisra", "replay", ARDUPLANE / "arduplane-boot.tlog", "--json", out, "--plot", png
    )
    assert res.returncode == 0, res.stderr
    doc = json.loads(out.read_text())
    assert doc["position_valid_at_boot_s"] is not None
    assert {"t_boot_s", "event", "text"} <= set(doc["events"][0])
    assert "C0FFEE" in res.stdout
    assert_nontrivial_png(png)
    bad = run_cli("fisra", "replay", tmp_path / "missing.tlog")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "missing.tlog" in bad.stderr


def offline_service() -> Service:
    svc = Service("", FIS_, ServiceConfig(), advisory=True, conn=_Offline(196))
    hb = mav.MAVLink_heartbeat_message(mav.MAV_TYPE_FIXED_WING, mav.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                       0, 10, mav.MAV_STATE_ACTIVE, 3)  # fmt: skip
    hb._header = mav.MAVLink_header(0, srcSystem=1, srcComponent=1)
    for t in (0.0, 0.5):
        svc.handle(hb, t)
    assert svc.target == (1, 1)
    return svc


def fix(lat_deg, lon_deg, t_s, alt_m=100.0):
    m = mav.MAVLink_global_position_int_message(int(t_s * 1000), round(lat_deg * 1e7), round(lon_deg * 1e7),
                                                int(alt_m * 1000), int(alt_m * 1000), 2300, 0, 0, 0)  # fmt: skip
    m._header = mav.MAVLink_header(0, srcSystem=1, srcComponent=1)
    return m


def test_ten_thousand_rejections_make_one_key_and_one_log_line(caplog):
    svc = offline_service()
    with caplog.at_level(logging.WARNING, logger="fisra_companion.service"):
        for k in range(10_000):
            svc.handle(fix(95.0 + k * 1e-4, 10.0, 1.0 + k * 0.01), 1.0 + k * 1e-4)  # 1 s of wall
    rejected = svc.counters.rejected
    assert rejected == {"GLOBAL_POSITION_INT: lat/lon out of range or 0/0": 10_000}
    lines = [r for r in caplog.records if "rejected input" in r.getMessage()]
    assert len(lines) == 1


def test_jump_check_rejects_one_bogus_fix_and_never_latches():
    svc = offline_service()
    sent = []
    svc.listeners.append(sent.append)
    t = 1.0
    for _ in range(12):  # an autopilot that reports no status: 10 consistent fixes first
        t += 0.1
        svc.handle(fix(-35.0 + (t - 1) * 2e-4, 149.0, t), t)
    assert svc.position_valid
    t += 0.1
    svc.handle(fix(10.0, 10.0, t), t)  # one bogus fix, 5000 km away: rejected
    assert svc.counters.rejected == {"GLOBAL_POSITION_INT: position jumped": 1}
    t += 0.1
    svc.handle(fix(-35.0 + (t - 1) * 2e-4, 149.0, t), t)  # and the next good one is taken
    assert svc.own.resets == 0 and svc.own.streak == 1
    for _ in range(JUMP_CONFIRM):  # the reference was wrong: fixes agree on somewhere else
        t += 0.1
        svc.handle(fix(-34.0 + (t - 1) * 2e-4, 149.0, t), t)
    assert svc.own.resets == 1 and abs(svc.own.north_m) < 1.0
    assert any("position reset" in e["text"] for e in sent)


def test_withdrawn_validity_hands_control_back():
    """The EKF loses its absolute position mid-resolution: the service, blind now,
    restores the remembered mode at once and stops deciding."""
    svc = offline_service()
    sent = []
    svc.send = sent.append
    svc.profile.send = sent.append
    ekf = lambda flags: mav.MAVLink_ekf_status_report_message(flags, 0, 0, 0, 0, 0)  # noqa: E731
    for m in (ekf(0x33F), fix(-35.0, 149.0, 1.0)):
        m._header = mav.MAVLink_header(0, srcSystem=1, srcComponent=1)
        svc.handle(m, 1.0)
    assert svc.position_valid
    svc.profile.state, svc.profile.remembered_mode = "active", 10
    m = ekf(0x400)
    m._header = mav.MAVLink_header(0, srcSystem=1, srcComponent=1)
    svc.handle(m, 2.0)
    assert not svc.position_valid and svc.profile.state == "idle"
    modes = [x.param2 for x in sent if x.get_type() == "COMMAND_LONG" and x.command == 176]
    assert modes == [10.0]  # DO_SET_MODE back to AUTO
    decisions = svc.counters.decisions
    svc.handle(fix(-35.0, 149.0, 2.1), 2.1)
    assert svc.counters.decisions == decisions


def test_streams_fall_back_only_for_what_was_refused():
    sent = []
    s = Streams(sent.append, lambda: (1, 1))
    s.start(0.0)
    while not s.done:
        name = s.current[0]
        s.on_ack(mav.MAV_RESULT_DENIED if name in ("OBSTACLE_DISTANCE_3D", "ATTITUDE")
                 else mav.MAV_RESULT_ACCEPTED, 0.1)  # fmt: skip
    asked = [m.param1 for m in sent if m.get_type() == "COMMAND_LONG"]
    assert asked == [float(i) for i in MSG_IDS.values()]  # each once, one at a time
    groups = [m.req_stream_id for m in sent if m.get_type() == "REQUEST_DATA_STREAM"]
    assert groups == [mav.MAV_DATA_STREAM_EXTRA1]  # ATTITUDE's group; 11037 changes nothing
    assert s.result["OBSTACLE_DISTANCE_3D"] == "refused" and s.result["VFR_HUD"] == "accepted"
    silent = Streams(sent.clear() or sent.append, lambda: (1, 1))
    silent.start(0.0)
    for k in range(1, 20):
        silent.tick(1.1 * k)  # nobody answers
    assert silent.done and set(silent.result.values()) == {"no answer"}
    assert len([m for m in sent if m.get_type() == "REQUEST_DATA_STREAM"]) == 4


def test_sitl_boots_like_arduplane():
    """``--gps-delay``: 0/0, then drift near 0/0, GPS fix 0 then 1, EKF uninitialised;
    at the fix the true position, HOME_POSITION and EKF 0x33f. DENIED for an interval
    of a message it does not stream (no radar: OBSTACLE_DISTANCE_3D)."""
    port = free_base_port()
    gcs = Gcs(port)
    scenario = DATA / "scenarios" / "adsb-only-head-on.yaml"  # only uav1 has an endpoint
    p = start("fisra-sitl", scenario, "--port", port, "--speedup", 5, "--gps-delay", 6)
    try:
        gcs.connect()
        gcs.request_streams(10)
        seen: dict[str, list] = {}
        while True:
            m = gcs.wait(
                ["GLOBAL_POSITION_INT", "GPS_RAW_INT", "EKF_STATUS_REPORT", "HOME_POSITION"], 5
            )
            assert m is not None
            seen.setdefault(m.get_type(), []).append(m)
            if m.get_type() == "HOME_POSITION":
                break
        pre = [g for g in seen["GLOBAL_POSITION_INT"] if g.time_boot_ms < 6000]
        assert pre and (pre[0].lat, pre[0].lon) == (0, 0)
        assert max(abs(g.lat) + abs(g.lon) for g in pre) < 10_000  # near 0/0 (1e-7 deg)
        fixes = [g.fix_type for g in seen["GPS_RAW_INT"]]
        assert fixes[0] == 0 and 1 in fixes
        assert gcs.wait("GPS_RAW_INT", 5, cond=lambda g: g.fix_type >= 3) is not None
        assert seen["EKF_STATUS_REPORT"][0].flags == 0x400
        m = gcs.wait("EKF_STATUS_REPORT", 5, cond=lambda e: e.flags == 0x33F)
        assert m is not None
        g = gcs.wait("GLOBAL_POSITION_INT", 5)
        assert abs(g.lat / 1e7) > 1.0  # the true position (the default origin)
        gcs.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, 11037, 100000)
        assert gcs.ack(mav.MAV_CMD_SET_MESSAGE_INTERVAL) == mav.MAV_RESULT_DENIED
    finally:
        p.kill()
        p.wait(10)
        gcs.close()


def test_companions_started_before_the_fix_fly_the_paper_head_on(tmp_path):
    """The normal order on an aircraft: the companion is up long before the GPS fix.
    The paper's head-on with ``--gps-delay 20``: no NMAC, and the tlog of both
    directions reads back with pymavlink and mavlogdump.py."""

    def check(truth, ev):
        sep, nmac = min_separation(truth)
        assert not nmac, f"NMAC, minimum separation {sep:.1f} m"
        for all_events in ev.values():
            events_ = [e for e in all_events if "text" in e]  # not the periodic stats
            texts = [e["text"] for e in events_]
            first_valid = texts.index("position valid")
            assert texts[0].startswith("no position yet") and first_valid > 0
            assert events_[first_valid]["t_vehicle"] >= 19.9
            assert "ra" in [e["event"] for e in events_[first_valid:]]

    fly(SCENARIOS / "paper-head-on.yaml", tmp_path, speedup=10, check=check,
        extra=("--tlog", tmp_path / "c.tlog"), sitl_args=("--gps-delay", "20"))  # fmt: skip
    tlog = tmp_path / "c.tlog"  # every companion of every run appended to it: fine for a tlog
    log = mavutil.mavlink_connection(str(tlog), dialect="ardupilotmega")
    sources = set()
    while (m := log.recv_match()) is not None:
        sources.add((m.get_srcComponent(), m.get_type()))
    assert (1, "GLOBAL_POSITION_INT") in sources and (1, "EKF_STATUS_REPORT") in sources
    assert (196, "HEARTBEAT") in sources and (196, "STATUSTEXT") in sources
    dump = Path(sys.executable).parent / "mavlogdump.py"
    res = subprocess.run([sys.executable, str(dump), "--types", "STATUSTEXT", str(tlog)],
                         capture_output=True, text=True, timeout=HANG_GUARD_S)  # fmt: skip
    assert res.returncode == 0 and "position valid" in res.stdout, res.stderr[-500:]
