"""PX4 (issue 19): DO_SET_MODE as PX4 reads it, a profile that verifies what it
asked for, the mission's direction from POSITION_TARGET_GLOBAL_INT, an altitude
floor with margin, STATUSTEXTs a pilot can read, and the SITL's PX4 personality
(shared/reference/px4, copied into tests/data/reference/px4)."""

from __future__ import annotations

import time

import pytest
from conftest import DATA, REFERENCE, SCENARIOS
from mav import Gcs, free_base_port, mav, start
from test_replay import FIS_
from test_service import fly, min_separation

from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.modes import PX4_MISSION, PX4_OFFBOARD, Modes, px4_mode
from fisra_companion.service.replay import replay

PX4 = REFERENCE / "px4"


def test_modes_encode_and_decode_as_each_autopilot_does():
    px4, apm = Modes("px4"), Modes("arduplane")
    assert px4.set_mode_params(PX4_OFFBOARD) == (1.0, 6.0, 0.0)
    assert px4.set_mode_params(67371008) == (1.0, 4.0, 4.0)  # AUTO.MISSION, as recorded
    assert px4.name(67371008) == "AUTO.MISSION" and px4.name(393216) == "OFFBOARD"
    assert px4.name(50593792) == "AUTO.LOITER" and px4.name(33816576) == "AUTO.TAKEOFF"
    assert px4.from_set_mode(1, 393216, 0) is None  # the packed value: Unsupported main mode
    assert px4.from_set_mode(1, 4, 4) == PX4_MISSION
    assert apm.set_mode_params(15) == (1.0, 15.0, 0.0) and apm.name(10) == "AUTO"


@pytest.mark.parametrize("name", ["px4-gps", "px4-gps-fixmode", "px4-boot-gpsdelay"])
def test_replay_of_the_px4_recordings_finds_the_ra(name):
    r = replay(PX4 / f"{name}.tlog", FIS_, ServiceConfig(profile="px4"))
    ra = [e for e in r.events if e["event"] == "ra"]
    assert ra and ra[0]["threat"] == "C0FFEE", [e["text"] for e in r.events]
    if name == "px4-boot-gpsdelay":  # GPS held without a fix for 30 s
        assert r.position_valid_at_boot_s > 25.0
    # PX4 sends no NAV_CONTROLLER_OUTPUT: the target is its mission setpoint, 3 km north.
    assert all(abs(e["command"]["heading_deg"] - 0.0) < 90 or e["command"]["heading_deg"] > 270
               for e in ra)  # fmt: skip


@pytest.fixture
def px4_sitl():
    procs = []

    def launch(scenario=SCENARIOS / "paper-head-on.yaml"):
        port = free_base_port()
        gcs = Gcs(port)
        p = start("fisra-sitl", scenario, "--port", port, "--speedup", 5, "--autopilot", "px4")
        procs.append((p, gcs))
        return gcs

    yield launch
    for p, gcs in procs:
        p.kill()
        p.wait(10)
        gcs.close()


def acks(gcs, cmd, n, timeout=3.0):
    out = []
    end = time.monotonic() + timeout
    while len(out) < n and time.monotonic() < end:
        m = gcs.wait("COMMAND_ACK", 0.5, cond=lambda a: a.command == cmd)
        if m is not None:
            out.append(m.result)
    return out


def test_sitl_speaks_px4(px4_sitl):
    gcs = px4_sitl()
    hb = gcs.connect()
    assert hb.autopilot == mav.MAV_AUTOPILOT_PX4 and hb.custom_mode == PX4_MISSION
    gcs.request_streams(10)
    set_mode = mav.MAV_CMD_DO_SET_MODE
    gcs.command_long(set_mode, 1, 393216)  # the packed custom_mode in param2
    assert acks(gcs, set_mode, 2) == [mav.MAV_RESULT_ACCEPTED, mav.MAV_RESULT_TEMPORARILY_REJECTED]
    assert gcs.wait("STATUSTEXT", 3, cond=lambda m: "Unsupported main mode" in m.text)
    gcs.command_long(set_mode, 1, 6, 0)  # OFFBOARD without a setpoint stream
    assert acks(gcs, set_mode, 2)[-1] == mav.MAV_RESULT_TEMPORARILY_REJECTED
    assert gcs.wait("HEARTBEAT", 2).custom_mode == PX4_MISSION
    nav = gcs.wait("POSITION_TARGET_GLOBAL_INT", 3)
    assert nav is not None and nav.coordinate_frame == mav.MAV_FRAME_GLOBAL_INT

    def setpoints(seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            gcs.conn.mav.set_position_target_global_int_send(
                0, *gcs.target, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, 0b0000_1111_1111_1000,
                nav.lat_int, nav.lon_int, 300.0, 0, 0, 0, 0, 0, 0, 0, 0)  # fmt: skip
            time.sleep(0.05)

    setpoints(0.5)
    gcs.command_long(set_mode, 1, 6, 0)
    assert acks(gcs, set_mode, 1) == [mav.MAV_RESULT_ACCEPTED]
    setpoints(0.5)
    assert gcs.wait("HEARTBEAT", 2, cond=lambda m: m.custom_mode == PX4_OFFBOARD) is not None
    # The stream stops: PX4 leaves OFFBOARD (within COM_OF_LOSS_T, 1 vehicle second).
    assert gcs.wait("STATUSTEXT", 3, cond=lambda m: "Offboard signal lost" in m.text)
    assert gcs.wait("HEARTBEAT", 2, cond=lambda m: m.custom_mode != PX4_OFFBOARD) is not None


def texts(events) -> list[str]:
    return [e["text"] for e in events if "text" in e]


def test_px4_profile_takes_offboard_and_restores_the_mission(tmp_path):
    """The paper's head-on in the PX4 personality with ``profile: px4``."""
    cfg = tmp_path / "px4.yaml"
    cfg.write_text("profile: px4\n")

    def check(truth, ev):
        sep, nmac = min_separation(truth)
        assert not nmac, f"NMAC, minimum separation {sep:.1f} m"
        for ident, events in ev.items():
            kinds = [e["event"] for e in events if "text" in e]
            seq = [k for k in kinds if k in ("take", "control", "clear", "restored")]
            assert seq[:4] == ["take", "control", "clear", "restored"], (ident, kinds)
            assert "RA: AUTO.MISSION -> OFFBOARD" in texts(events)
            assert "clear: AUTO.MISSION restored" in texts(events)
            assert truth[ident]["avoiding"].max() == 1  # the SITL flew OFFBOARD
            assert all(len("FISRA: " + t) <= 50 for t in texts(events))

    fly(SCENARIOS / "paper-head-on.yaml", tmp_path, speedup=10,
        extra=("--config", cfg), sitl_args=("--autopilot", "px4"), check=check)  # fmt: skip


def test_a_mode_that_never_comes_is_reported_and_no_restore_is_claimed(tmp_path):
    """A control mode PX4 does not have (main 9): PX4 says Unsupported main mode,
    the HEARTBEAT never shows it, the profile says so, retries boundedly, and never
    reports a restore (the shipped profile reported 'mode 67371008 restored')."""
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(f"profile: px4\npx4_offboard_mode: {px4_mode(9)}\nmode_timeout_s: 0.3\n")
    _truth, ev = fly(DATA / "scenarios" / "short-head-on.yaml", tmp_path, speedup=5,
                     extra=("--config", cfg), sitl_args=("--autopilot", "px4"))  # fmt: skip
    events = ev["uav1"]
    kinds = [e["event"] for e in events if "text" in e]
    assert "take" in kinds and "mode-failed" in kinds, kinds
    failed = next(e for e in events if e.get("event") == "mode-failed")
    assert failed["text"].startswith("could not take control") and "detail" in failed
    assert "restored" not in kinds and "control" not in kinds
