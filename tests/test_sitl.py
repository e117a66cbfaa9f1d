"""The bundled SITL over real UDP sockets: ArduPlane's rules, streams, truth, faults, signing, MAVSDK."""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest
from conftest import SCENARIOS, run_cli
from mav import Gcs, free_base_port, mav, start

from fisra_companion.formats import trajectory

PAPER = SCENARIOS / "paper-head-on.yaml"


@pytest.fixture
def sitl():
    procs = []

    def launch(*args, scenario=PAPER, speedup=10):
        port = free_base_port()
        gcs = Gcs(port)
        p = start("fisra-sitl", scenario, "--port", port, "--speedup", speedup, *args)
        procs.append((p, gcs))
        return p, gcs, port

    yield launch
    for p, gcs in procs:
        if p.poll() is None:
            p.kill()
        p.wait(10)
        gcs.close()


def test_guided_rules_like_arduplane(sitl):
    _p, gcs, _ = sitl(speedup=10)
    hb = gcs.connect()
    assert hb.type == mav.MAV_TYPE_FIXED_WING and hb.autopilot == mav.MAV_AUTOPILOT_ARDUPILOTMEGA
    assert hb.custom_mode == 10 and hb.base_mode & mav.MAV_MODE_FLAG_SAFETY_ARMED  # AUTO, armed
    gcs.request_streams(10)
    heading = mav.MAV_CMD_GUIDED_CHANGE_HEADING
    gcs.command_int(heading, 1, 90.0, 9.81)
    assert gcs.ack(heading) == mav.MAV_RESULT_FAILED  # not in GUIDED
    assert gcs.set_mode(15) == mav.MAV_RESULT_ACCEPTED
    assert gcs.wait("HEARTBEAT", cond=lambda m: m.custom_mode == 15) is not None
    gcs.command_int(heading, 1, 90.0, 9.81)
    assert gcs.ack(heading) == mav.MAV_RESULT_ACCEPTED
    gcs.command_int(mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE, z=340.0)
    assert gcs.ack(mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE) == mav.MAV_RESULT_ACCEPTED
    gcs.command_int(mav.MAV_CMD_GUIDED_CHANGE_SPEED, 0, 20.0)
    assert gcs.ack(mav.MAV_CMD_GUIDED_CHANGE_SPEED) == mav.MAV_RESULT_ACCEPTED
    gcs.command_long(31999)
    assert gcs.ack(31999) == mav.MAV_RESULT_UNSUPPORTED
    # Settle: 30 s of vehicle time (3 s of wall time at speedup 10).
    first = gcs.wait("GLOBAL_POSITION_INT").time_boot_ms
    pos = gcs.wait("GLOBAL_POSITION_INT", 20, cond=lambda m: m.time_boot_ms > first + 30000)
    hud = gcs.wait("VFR_HUD", 5)
    assert abs(pos.hdg / 100 - 90) <= 5
    assert abs(pos.relative_alt / 1000 - 340) <= 5
    assert abs(hud.airspeed - 20) <= 1


# ArduPlane's handle_command_int_guided_slew_commands, case by case: (command, params
# 1-3, z, frame, mode, result). COMMAND_LONG is converted to COMMAND_INT first.
HEADING, ALTITUDE, SPEED = (mav.MAV_CMD_GUIDED_CHANGE_HEADING, mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE,
                            mav.MAV_CMD_GUIDED_CHANGE_SPEED)  # fmt: skip
GLOBAL, RELATIVE = mav.MAV_FRAME_GLOBAL, mav.MAV_FRAME_GLOBAL_RELATIVE_ALT
REFUSALS = {
    "heading outside GUIDED": (HEADING, (1, 90.0, 9.81), 0.0, GLOBAL, 10, mav.MAV_RESULT_FAILED),
    "altitude outside GUIDED": (ALTITUDE, (0, 0, 0), 340.0, RELATIVE, 10, mav.MAV_RESULT_FAILED),
    "speed outside GUIDED": (SPEED, (0, 20.0, 0), 0.0, GLOBAL, 10, mav.MAV_RESULT_FAILED),
    "heading type 3": (HEADING, (3, 90.0, 9.81), 0.0, GLOBAL, 15, mav.MAV_RESULT_DENIED),
    "heading 360": (HEADING, (1, 360.0, 9.81), 0.0, GLOBAL, 15, mav.MAV_RESULT_DENIED),
    "heading -1": (HEADING, (0, -1.0, 9.81), 0.0, GLOBAL, 15, mav.MAV_RESULT_DENIED),
    "altitude z 0": (ALTITUDE, (0, 0, 0), 0.0, RELATIVE, 15, mav.MAV_RESULT_DENIED),
    "altitude z -1": (ALTITUDE, (0, 0, 0), -1.0, RELATIVE, 15, mav.MAV_RESULT_DENIED),
    "altitude local frame": (ALTITUDE, (0, 0, 0), 340.0, mav.MAV_FRAME_LOCAL_NED, 15,
                             mav.MAV_RESULT_DENIED),
    "ground speed": (SPEED, (1, 20.0, 0), 0.0, GLOBAL, 15, mav.MAV_RESULT_DENIED),
    "airspeed above AIRSPEED_MAX": (SPEED, (0, 80.0, 0), 0.0, GLOBAL, 15, mav.MAV_RESULT_FAILED),
    "airspeed below AIRSPEED_MIN": (SPEED, (0, 10.0, 0), 0.0, GLOBAL, 15, mav.MAV_RESULT_FAILED),
    # ... and what it takes: each heading type, AMSL and terrain frames, a climb rate.
    "course over ground": (HEADING, (0, 90.0, 9.81), 0.0, GLOBAL, 15, mav.MAV_RESULT_ACCEPTED),
    "heading default": (HEADING, (2, 0.0, 0), 0.0, GLOBAL, 15, mav.MAV_RESULT_ACCEPTED),
    "altitude AMSL": (ALTITUDE, (0, 0, 0), 924.0, GLOBAL, 15, mav.MAV_RESULT_ACCEPTED),
    "altitude terrain": (ALTITUDE, (0, 0, 2.0), 340.0, mav.MAV_FRAME_GLOBAL_TERRAIN_ALT, 15,
                         mav.MAV_RESULT_ACCEPTED),
}  # fmt: skip


@pytest.fixture(scope="module")
def one_sitl():
    """One SITL for the refusal cases, at 1x: each case takes a fraction of a second."""
    port = free_base_port()
    gcs = Gcs(port)
    p = start("fisra-sitl", PAPER, "--port", port, "--speedup", 1)
    gcs.connect()
    yield gcs
    p.kill()
    p.wait(10)
    gcs.close()


@pytest.mark.parametrize("case", list(REFUSALS))
def test_each_guided_command_is_answered_as_arduplane_answers_it(one_sitl, case):
    cmd, params, z, frame, mode, result = REFUSALS[case]
    gcs = one_sitl
    assert gcs.set_mode(mode) == mav.MAV_RESULT_ACCEPTED
    assert gcs.wait("HEARTBEAT", cond=lambda m: m.custom_mode == mode) is not None
    gcs.command_int(cmd, *params, z=z, frame=frame)
    assert gcs.ack(cmd) == result, case
    # The same as COMMAND_LONG (z as param7, above home), where the frame does not decide.
    if frame in (GLOBAL, RELATIVE) and not (cmd == ALTITUDE and frame == GLOBAL):
        gcs.command_long(cmd, *params, 0, 0, 0, z)
        assert gcs.ack(cmd) == result, f"{case} (COMMAND_LONG)"


def _heading_after(gcs, seconds: float, cmd_params) -> float:
    """GUIDED, one 43002, then the ATTITUDE yaw [deg] ``seconds`` of vehicle time later."""
    assert gcs.set_mode(15) == mav.MAV_RESULT_ACCEPTED
    gcs.command_int(HEADING, *cmd_params)
    assert gcs.ack(HEADING) == mav.MAV_RESULT_ACCEPTED
    first = gcs.wait("ATTITUDE").time_boot_ms
    att = gcs.wait("ATTITUDE", 30, cond=lambda m: m.time_boot_ms > first + seconds * 1000)
    return math.degrees(att.yaw) % 360


@pytest.mark.parametrize("accel,turns", [(0.0, False), (9.81, True)])
def test_a_heading_with_no_lateral_acceleration_does_not_turn(sitl, accel, turns):
    """ArduPlane bounds the bank by atan(max(param3, 0.05) / g): 0 is 0.05 m/s^2, a
    bank of 0.3 deg. A companion that sends 0 turns nowhere."""
    _p, gcs, _ = sitl(speedup=10)
    gcs.connect()
    gcs.request_streams(10)
    yaw = _heading_after(gcs, 20.0, (1, 90.0, accel))
    assert (abs(yaw - 90.0) < 5.0) if turns else (yaw < 5.0 or yaw > 355.0), yaw


def test_in_wind_a_course_is_flown_over_the_ground_and_a_heading_in_the_air(sitl):
    """In the crosswind scenario (10 m/s from the west), HEADING_TYPE_COURSE_OVER_GROUND
    0 deg tracks north with the nose into the wind; HEADING_TYPE_HEADING 0 deg points
    the nose north and drifts east. GLOBAL_POSITION_INT and VFR_HUD report ground velocity."""
    _p, gcs, _ = sitl(speedup=10, scenario=SCENARIOS / "crosswind-head-on.yaml")
    gcs.connect()
    gcs.request_streams(10)
    for kind, nose, track in ((0, -23.6, 0.0), (1, 0.0, 23.6)):
        yaw = _heading_after(gcs, 25.0, (kind, 0.0, 9.81))
        pos = gcs.wait("GLOBAL_POSITION_INT")
        course = math.degrees(math.atan2(pos.vy, pos.vx))
        hud = gcs.wait("VFR_HUD")
        assert abs((yaw - nose + 180) % 360 - 180) < 3.0, (kind, yaw)
        assert abs(course - track) < 3.0, (kind, course)
        assert abs(hud.groundspeed - math.hypot(pos.vx, pos.vy) / 100) < 0.5
        assert abs(hud.groundspeed - hud.airspeed) > 1.0  # the wind, not the airspeed


def test_fresh_link_streams_at_1hz_until_asked(sitl):
    _p, gcs, _ = sitl(speedup=5)
    gcs.connect()

    def rate(seconds=4.0):  # messages per second of *vehicle* time
        msgs = []
        m0 = gcs.wait("GLOBAL_POSITION_INT")
        while True:
            m = gcs.wait("GLOBAL_POSITION_INT")
            msgs.append(m)
            if m.time_boot_ms - m0.time_boot_ms >= seconds * 1000:
                return len(msgs) / ((m.time_boot_ms - m0.time_boot_ms) / 1000)

    assert rate() == pytest.approx(1.0, abs=0.3)
    gcs.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, 33, 100000)
    assert gcs.ack(mav.MAV_CMD_SET_MESSAGE_INTERVAL) == mav.MAV_RESULT_ACCEPTED
    assert rate() == pytest.approx(10.0, abs=1.5)


def test_truth_matches_fast_time_evaluator(sitl, tmp_path):
    truth = tmp_path / "truth.csv"
    p, _gcs, _ = sitl("--truth", truth, speedup=50)
    assert p.wait(60) == 0, p.stderr.read()
    assert (
        run_cli(
            "fisra", "eval", PAPER, "--no-avoidance", "--trajectories", tmp_path / "eval"
        ).returncode
        == 0
    )
    a, b = trajectory.read(truth), trajectory.read(tmp_path / "eval" / "paper-head-on.csv")
    for ident in ("uav1", "uav2"):
        ta, tb = a[ident]["t_s"], b[ident]["t_s"]
        assert np.diff(ta).max() <= 0.1 + 1e-6  # 10 Hz
        common, ia, ib = np.intersect1d(np.round(ta, 3), np.round(tb, 3), return_indices=True)
        assert common.size > 1400
        for col in ("north_m", "east_m", "alt_m"):
            assert np.abs(a[ident][col][ia] - b[ident][col][ib]).max() < 1.0
        assert a[ident]["avoiding"].max() == 0


def test_packet_loss_degrades_but_nothing_crashes(sitl):
    p, gcs, _ = sitl("--loss", "0.2", "--duration", "40", speedup=10)
    gcs.connect()
    # A fifth of the datagrams are lost, requests too: ask three times, as a GCS
    # that repeats its stream requests does (one lost request left 1 Hz).
    for _ in range(3):
        gcs.request_streams(10)
    got = 0
    first = gcs.wait("GLOBAL_POSITION_INT")
    last = first
    while last is not None and last.time_boot_ms - first.time_boot_ms < 20000:
        last = gcs.wait("GLOBAL_POSITION_INT", 5)
        got += 1
    assert last is not None
    assert 100 < got < 200  # 10 Hz for 20 s, less about 20 % lost
    assert p.wait(30) == 0


def test_signing_ignores_unsigned_commands(sitl, tmp_path):
    key = bytes(range(32))
    kf = tmp_path / "key"
    kf.write_bytes(key)
    _p, unsigned, port = sitl("--signing-key", kf, speedup=5)
    unsigned.connect()
    unsigned.set_mode(15)
    hb = unsigned.wait("HEARTBEAT", 3)
    assert hb.custom_mode == 10  # still AUTO: the unsigned SET_MODE was ignored
    assert hb.get_header().incompat_flags & mav.MAVLINK_IFLAG_SIGNED  # and the vehicle signs
    unsigned.close()
    signed = Gcs(port, key=key)
    signed.connect()
    assert signed.set_mode(15) == mav.MAV_RESULT_ACCEPTED
    assert signed.wait("HEARTBEAT", 3, cond=lambda m: m.custom_mode == 15) is not None
    signed.close()


def test_mavsdk_reads_the_vehicle(sitl):
    pytest.importorskip("mavsdk")
    from mavsdk import System

    port = free_base_port()
    p = start("fisra-sitl", PAPER, "--port", port, "--speedup", 2)

    async def read():
        drone = System(port=50000 + port % 10000)
        await drone.connect(system_address=f"udpin://0.0.0.0:{port}")
        async for state in drone.core.connection_state():
            if state.is_connected:
                break
        pos = await anext(aiter(drone.telemetry.position()))
        hdg = await anext(aiter(drone.telemetry.heading()))
        att = await anext(aiter(drone.telemetry.attitude_euler()))
        return pos, hdg, att

    try:
        pos, hdg, att = asyncio.run(asyncio.wait_for(read(), 60))
    finally:
        p.kill()
        p.wait(10)
    # uav1 starts at the scenario origin, 300 m up, heading north.
    assert pos.latitude_deg == pytest.approx(-35.363262, abs=0.002)
    assert pos.longitude_deg == pytest.approx(149.165237, abs=0.002)
    assert pos.relative_altitude_m == pytest.approx(300, abs=5)
    assert min(hdg.heading_deg, 360 - hdg.heading_deg) < 5
    assert abs(att.roll_deg) < 5 and math.isfinite(att.pitch_deg)


def test_adsb_in_only_for_aircraft_with_an_adsb_sensor(sitl):
    """ADS-B In is a sensor like the radar (scenario ``sensors``), in the SITL as in
    fast time: the paper's head-on is radar only, crossing-90 has both."""
    for scenario, expected in ((SCENARIOS / "crossing-90.yaml", True), (PAPER, False)):
        _p, gcs, _ = sitl(scenario=scenario)
        gcs.connect()
        gcs.request_streams(10)
        assert (gcs.wait("ADSB_VEHICLE", timeout=4.0) is not None) == expected, scenario.name
