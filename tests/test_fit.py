"""The aircraft response model fitted to a real ArduPlane's recorded GUIDED steps:
the measures, the fit, the profile file, and the SITL replaying the recording."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest
from conftest import DATA, run_cli
from mav import Gcs, free_base_port, mav, start

from fisra_companion.core.dynamics import Gains, Limits
from fisra_companion.core.units import DEG
from fisra_companion.formats import aircraft
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.formats.schema import FileFormatError
from fisra_companion.studies import fit

STEPS_TLOG = DATA / "reference" / "arduplane" / "arduplane-steps.tlog"
STEPS_SCENARIO = DATA / "scenarios" / "arduplane-steps.yaml"


@pytest.fixture(scope="module")
def rec() -> fit.Recording:
    return fit.read_tlog(STEPS_TLOG)


def test_the_recording_measures_as_its_readme_says(rec):
    """The measures, taken of the recording, are the ones published beside it
    (shared/reference/README.md), which were measured independently."""
    rows = {r["step"]: r for r in fit.measure(rec, fit.recorded(rec))}
    assert len(rows) == 11
    t90 = {k: rows[k]["heading_t90_s"] for k in (1, 2, 3, 4, 10, 11)}
    assert t90 == pytest.approx({1: 7.7, 2: 7.6, 3: 8.1, 4: 8.1, 10: 5.6, 11: 8.6}, abs=0.06)
    rates = {5: ("climb", 4.49), 6: ("sink", 4.44), 7: ("sink", 4.45), 8: ("climb", 3.69),
             10: ("climb", 3.62), 11: ("sink", 4.47)}  # fmt: skip
    for k, (kind, want) in rates.items():
        assert rows[k][f"{kind}_mps"] == pytest.approx(want, abs=0.01), k
    taus = {k: rows[k]["speed_tau_s"] for k in (8, 9, 10)}
    assert taus == pytest.approx({8: 5.5, 9: 9.0, 10: 6.7}, abs=0.11)
    rolls = [rows[k]["peak_roll_deg"] for k in (1, 2, 3, 4, 10, 11)]
    assert all(49.6 <= r <= 50.2 for r in rolls)


def test_the_shipped_profile_is_within_20_percent_on_every_step(rec):
    rep = fit.report(rec, aircraft.load_aircraft("arduplane"))
    judged = [row[k] for row in rep["steps"] for k in fit.JUDGED if k in row]
    assert len(judged) == 21  # 6 turns x (t90, peak roll), 6 climbs or sinks, 3 speed steps
    assert all(j["err"] is not None and abs(j["err"]) <= 0.2 for j in judged), rep["steps"]
    assert rep["worst_judged_error"] <= 0.2


def test_the_generic_model_is_not_like_the_arduplane(rec):
    """What makes the check able to fail: the default model turns and climbs far faster."""
    rep = fit.report(rec, aircraft.GENERIC)
    assert rep["worst_judged_error"] > 0.5


@pytest.mark.skipif(not os.environ.get("FISRA_LONG_TESTS"),
                    reason="a full fit, about a minute: FISRA_LONG_TESTS=1 runs it")  # fmt: skip
def test_fit_aircraft_reproduces_the_shipped_profile(tmp_path):
    """``fisra fit-aircraft`` on the recording gives the shipped file's limits and
    gains exactly: the fit is deterministic, and what ships is what it gives."""
    out = tmp_path / "arduplane.yaml"
    r = run_cli("fisra", "fit-aircraft", STEPS_TLOG, "--name", "arduplane", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "| 10 |" in r.stdout and "Worst judged error" in r.stdout
    got, shipped = aircraft.load_aircraft(out), aircraft.load_aircraft("arduplane")
    assert (got.limits, got.gains) == (shipped.limits, shipped.gains)
    assert got.fit == shipped.fit


def test_a_tlog_without_guided_steps_is_a_one_line_error():
    r = run_cli("fisra", "fit-aircraft", DATA / "reference" / "arduplane" / "arduplane-boot.tlog",
                "--out", "/dev/null")  # fmt: skip
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "arduplane-boot.tlog" in r.stderr
    assert "43000-43002" in r.stderr


@pytest.mark.parametrize(
    ("text", "where"),
    [
        ("format: fisra-aircraft/2\nname: x\n", "format"),
        ("format: fisra-aircraft/1\nname: x\ngains: {k_psi: -1}\n", "gains.k_psi"),
        ("format: fisra-aircraft/1\nname: x\ngains: {energy_share: 2}\n", "gains.energy_share"),
        ("format: fisra-aircraft/1\nname: x\nlimits: {bank_deg: 30}\n", "limits.bank_deg"),
        ("format: fisra-aircraft/1\nname: x\nlimits: {v_min_mps: 30, v_max_mps: 20}\n", "limits"),
    ],
)
def test_a_bad_profile_names_the_field(tmp_path, text, where):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(FileFormatError, match=rf"bad\.yaml: {where}\b"):
        aircraft.load_aircraft(p)
    r = run_cli("fisra", "eval", STEPS_SCENARIO, "--aircraft", p)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "--aircraft" in r.stderr


def test_a_scenario_names_a_profile_and_its_own_keys_still_win(tmp_path):
    doc = STEPS_SCENARIO.read_text()
    p = tmp_path / "s.yaml"
    p.write_text(doc.replace("sensors: [adsb]", "sensors: [adsb]\n    aircraft_profile: arduplane\n    bank_max_deg: 40"))  # fmt: skip
    a = load_scenario(p).aircraft[0]
    shipped = aircraft.load_aircraft("arduplane")
    assert a.profile == "arduplane" and a.gains == shipped.gains
    assert a.climb_max_mps == shipped.limits.climb_max_mps
    assert a.bank_max_rad == pytest.approx(40 * DEG)
    p.write_text(doc.replace("sensors: [adsb]", "sensors: [adsb]\n    aircraft_profile: nosuch"))
    with pytest.raises(FileFormatError, match=r"aircraft\[0\]\.aircraft_profile: .*'nosuch'"):
        load_scenario(p)


def test_the_profile_flies_the_uav_not_the_traffic():
    sc = load_scenario(DATA / "scenarios" / "short-head-on.yaml")
    traffic = sc.aircraft[1].__class__(**{**vars(sc.aircraft[1]), "avoidance": False})
    sc = sc.__class__(**{**vars(sc), "aircraft": (sc.aircraft[0], traffic)})
    flown = sc.with_aircraft(aircraft.load_aircraft("arduplane"))
    assert flown.aircraft[0].profile == "arduplane" and flown.aircraft[1].profile == ""
    assert (
        flown.aircraft[1].gains == Gains()
        and flown.aircraft[1].climb_max_mps == Limits.climb_max_mps
    )


# --- the SITL with a profile, replaying the recorded commands over MAVLink ---------------

# The bounds of the fidelity test: every judged measure within the 20 % of
# the recording's, and the traces within the fitted model's own largest differences
# from the recording plus a margin for the link (commands reach the SITL up to one
# 0.05 s step apart from the recording's times): see docs/dynamics.md.
TRACE_BOUNDS = {"heading_deg": 20.0, "height_m": 7.0, "airspeed_mps": 1.6}


def fly_recorded_commands(
    rec: fit.Recording, tlog, profile: str, speedup: float = 20
) -> fit.Recording:
    """Fly the recorded command sequence in the bundled SITL (GUIDED, at the
    recorded vehicle-time offsets) and read the link's tlog as the recording was read."""
    port = free_base_port()
    gcs = Gcs(port, sysid=1, compid=196)
    p = start("fisra-sitl", STEPS_SCENARIO, "--port", port, "--speedup", speedup,
              "--aircraft", profile)  # fmt: skip
    log = open(tlog, "wb")  # noqa: SIM115 (closed below)

    def record(msg) -> None:  # both ways, as the recording was made
        log.write(int(time.time() * 1e6).to_bytes(8, "big") + msg.get_msgbuf())

    def send(msg) -> None:
        gcs.conn.mav.send(msg)
        record(msg)

    def vehicle_time() -> float:
        end = time.monotonic() + 5
        while time.monotonic() < end:
            m = gcs.conn.recv_match(blocking=True, timeout=0.2)
            if m is not None:
                record(m)
                if m.get_type() in ("ATTITUDE", "GLOBAL_POSITION_INT"):
                    return m.time_boot_ms / 1000
        raise AssertionError("the SITL stopped streaming")

    try:
        gcs.connect()
        for msg_id in (mav.MAVLINK_MSG_ID_ATTITUDE, mav.MAVLINK_MSG_ID_GLOBAL_POSITION_INT):
            gcs.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, msg_id, 100000)
        gcs.command_long(mav.MAV_CMD_SET_MESSAGE_INTERVAL, mav.MAVLINK_MSG_ID_VFR_HUD, 250000)
        assert gcs.set_mode(15) == mav.MAV_RESULT_ACCEPTED
        # As the recording's companion: every 0.5 s the targets in force, and each
        # change at its recorded time.
        grid = np.arange(rec.cmd_t_s[0], rec.t_s[-1], 0.5)
        times = np.unique(np.r_[grid, rec.cmd_t_s])
        heading, height, speed = rec.targets_at(times)
        offsets = times - rec.cmd_t_s[0]
        t0 = None
        for k, dt in enumerate(offsets):
            while True:
                now = vehicle_time()
                t0 = now if t0 is None else t0
                if now >= t0 + dt:
                    break
            tgt = gcs.target
            send(gcs.conn.mav.command_int_encode(*tgt, 0, mav.MAV_CMD_GUIDED_CHANGE_HEADING, 0, 0,
                                                 1, float(np.degrees(heading[k]) % 360), 9.81, 0, 0, 0, 0))  # fmt: skip
            send(gcs.conn.mav.command_int_encode(*tgt, 3, mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE, 0, 0,
                                                 0, 0, 0, 0, 0, 0, float(height[k])))  # fmt: skip
            send(gcs.conn.mav.command_int_encode(*tgt, 0, mav.MAV_CMD_GUIDED_CHANGE_SPEED, 0, 0,
                                                 0, float(speed[k]), 0, 0, 0, 0, 0))  # fmt: skip
        while vehicle_time() < t0 + offsets[-1] + 0.4:
            pass
    finally:
        log.close()
        p.kill()
        p.wait(10)
        gcs.close()
    return fit.read_tlog(tlog)


def judge_flight(rec: fit.Recording, flown: fit.Recording) -> tuple[float, dict[str, float]]:
    """The worst judged error of the flown steps against the recording's, and the
    largest trace differences (both aligned on their first command)."""
    got = fit.measure(flown, fit.recorded(flown))
    want = fit.measure(rec, fit.recorded(rec))
    assert [r["channels"] for r in got] == [r["channels"] for r in want]
    worst = max(abs(g[k] - w[k]) / w[k] for g, w in zip(got, want, strict=True)
                for k in fit.JUDGED if k in w)  # fmt: skip
    t = rec.t_s - rec.cmd_t_s[0]
    tf = flown.t_s - flown.cmd_t_s[0]
    on = lambda x: np.interp(t, tf, x)  # noqa: E731
    diffs = fit.residuals(
        rec, fit.Trace(on(flown.heading), on(flown.roll), on(flown.height), on(flown.airspeed))
    )
    return worst, diffs


def guided_acks(tlog) -> dict[int, set[int]]:
    """The results a tlog's autopilot (component 1) gave to 43000-43002, per command."""
    from pymavlink import mavutil

    conn = mavutil.mavlink_connection(str(tlog), robust_parsing=True)
    out: dict[int, set[int]] = {}
    while (m := conn.recv_match(type="COMMAND_ACK")) is not None:
        if m.get_srcComponent() == 1 and 43000 <= m.command <= 43002:
            out.setdefault(m.command, set()).add(m.result)
    return out


def test_the_sitl_with_the_arduplane_profile_flies_like_the_recording(rec, tmp_path):
    worst, diffs = judge_flight(
        rec, fly_recorded_commands(rec, tmp_path / "sitl.tlog", "arduplane")
    )
    assert worst <= 0.2, worst
    assert all(diffs[k] <= TRACE_BOUNDS[k] for k in TRACE_BOUNDS), diffs
    # The recorded ArduPlane ACCEPTED every one of these commands; so does the SITL.
    want = {c: {mav.MAV_RESULT_ACCEPTED} for c in (43000, 43001, 43002)}
    assert guided_acks(STEPS_TLOG) == want
    assert guided_acks(tmp_path / "sitl.tlog") == want


def test_the_sitl_with_a_wrong_profile_fails_the_same_check(rec, tmp_path):
    worst, diffs = judge_flight(rec, fly_recorded_commands(rec, tmp_path / "sitl.tlog", "generic"))
    assert worst > 0.2 or any(diffs[k] > TRACE_BOUNDS[k] for k in TRACE_BOUNDS)
    assert worst > 0.5  # the generic model turns in half the recorded time
