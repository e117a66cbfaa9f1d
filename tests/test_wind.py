"""Wind (SPEC §3): the point mass moves with the air, fast time and the generator
fly it, sensors report ground velocity, and the fitted ArduPlane profile follows a
real ArduPlane's course and ground speed in an 8 m/s wind."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import DATA, SCENARIOS

from fisra_companion.core import dynamics
from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, Gains, Limits, State
from fisra_companion.core.resolution import command_velocity
from fisra_companion.core.sensing import AdsbConfig, RadarConfig
from fisra_companion.core.units import DEG
from fisra_companion.core.wind import ground_velocity, over_ground, wind_ne
from fisra_companion.fasttime import simulate
from fisra_companion.fasttime.evaluate import fis_controller, run_scenarios
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.fis import load_fis
from fisra_companion.formats.aircraft import load_aircraft
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.formats.scenario import load_scenario, parse_scenario
from fisra_companion.formats.schema import FileFormatError, Node
from fisra_companion.studies import fit, generate

CROSSWIND = SCENARIOS / "crosswind-head-on.yaml"
WEST_8 = wind_ne(8.0, 270.0)  # the wind recording's SIM_WIND_SPD 8, SIM_WIND_DIR 270


def straight(v=25.0) -> State:
    return State.from_arrays(p_n=[0.0], p_e=0.0, p_d=-300.0, v_a=v, psi=0.0, gamma=0.0, phi=0.0,
                             phi_dot=0.0)  # fmt: skip


def fly(state, psi_c, seconds, wind, track_course):
    cmd = Command(np.array([psi_c]), np.array([300.0]), np.array([25.0]))
    for _ in range(round(seconds / 0.05)):
        state = dynamics.step(state, cmd, Limits(), Gains(), 0.05, wind, track_course)
    return state


def test_a_wind_from_the_west_blows_east():
    np.testing.assert_allclose(WEST_8, [0.0, 8.0], atol=1e-12)
    np.testing.assert_allclose(wind_ne(10.0, 0.0), [-10.0, 0.0], atol=1e-12)
    assert load_scenario(CROSSWIND).wind.speed_mps == 10.0


def test_a_heading_drifts_downwind_and_a_course_is_held_with_a_crab():
    wind = wind_ne(10.0, 270.0)
    held = fly(straight(), 0.0, 60.0, wind, track_course=False)
    np.testing.assert_allclose(held.p_e, 600.0, rtol=1e-9)  # 60 s of 10 m/s drift
    np.testing.assert_allclose(held.psi, 0.0, atol=1e-12)
    course = fly(straight(), 0.0, 60.0, wind, track_course=True)
    crab = np.arcsin(10.0 / 25.0)  # into the wind, so that the ground track is north
    np.testing.assert_allclose(course.psi, -crab, atol=0.2 * DEG)
    vel = ground_velocity(course, wind)[0]
    assert abs(np.degrees(np.arctan2(vel[1], vel[0]))) < 0.2
    np.testing.assert_allclose(np.hypot(*vel[:2]), np.sqrt(25.0**2 - 10.0**2), rtol=1e-3)
    # The decision's view of it: speed and course over the ground.
    g = over_ground(course, ground_velocity(course, wind))
    np.testing.assert_allclose(g.v_a, np.sqrt(25.0**2 - 10.0**2), rtol=1e-3)
    assert abs(g.psi[0]) < 0.2 * DEG


def test_the_crosswind_head_on_is_an_nmac_without_avoidance_and_resolved_with_it():
    sc = load_scenario(CROSSWIND)
    bare, _ = run_scenarios([sc])
    assert bare[0]["nmac"]
    resolved, _ = run_scenarios([sc], fis_controller(load_fis(shipped_fis())))
    assert not resolved[0]["nmac"] and resolved[0]["alerted"]["uav1"]
    # The crab is flown: the heading is asin(W / V_a) left of north as it tracks north
    # (24 deg at the start's 25 m/s, more as the follower slows it toward its target).
    run = simulate.run(simulate.pack([sc]))
    s = run.states
    crab = np.degrees(s.psi[200:600, 0, 0] + np.arcsin(10.0 / s.v_a[200:600, 0, 0]))
    assert np.all(np.abs(crab) < 0.5), crab
    # On its track north, after the 17 m it drifted east while it took up the crab.
    assert np.all(np.abs(s.p_e[200:600, 0, 0]) < 20.0)


def test_ads_b_reports_the_ground_velocity():
    sc = load_scenario(CROSSWIND)
    b = simulate.pack([sc])
    sensors = SimulatedSensors(b.has_radar, b.has_adsb, b.adsb_out, b.active, RadarConfig(),
                               AdsbConfig(latency_s=0.0), seed=0, wind=b.wind)  # fmt: skip
    _, vel, seen, _ = sensors.perceive(0.0, b.state0)
    assert seen[0, 0, 1]
    # uav2 heads south at 25 m/s through air moving east at 10 m/s.
    np.testing.assert_allclose(vel[0, 0, 1], [-25.0, 10.0, 0.0], atol=1e-9)


def test_the_generator_draws_wind_on_its_own_stream_and_keeps_its_conflicts(tmp_path):
    calm = generate.generate(40, 5, tmp_path / "calm", mix=generate.Mix())
    zero = generate.generate(40, 5, tmp_path / "zero", mix=generate.Mix(wind_mps=0.0))
    windy = generate.generate(40, 5, tmp_path / "windy", mix=generate.Mix(wind_mps=12.0))
    assert [p.read_text() for p in calm] == [p.read_text() for p in zero]
    scs = [load_scenario(p) for p in windy]
    speeds = [s.wind.speed_mps for s in scs]
    assert min(speeds) >= 0.0 and max(speeds) <= 12.0 and np.std(speeds) > 2.0
    # The same encounters: class, equipage and courses as in calm, each aircraft
    # started on the heading that holds its course in its wind (crabbing into it).
    crabbed = 0
    for c, w in zip(calm, windy, strict=True):
        cd, wd = (load_scenario(p) for p in (c, w))
        assert cd.description == wd.description
        w_ne = wd.wind and wind_ne(wd.wind.speed_mps, wd.wind.from_deg)
        for a, b in zip(cd.aircraft, wd.aircraft, strict=True):
            want = generate.crab_heading(a.start_airspeed_mps, a.start_heading_rad, w_ne)
            # The file rounds headings and airspeeds to 1e-3.
            assert abs(wrap_pi(b.start_heading_rad - want)) < math.radians(0.01)
            crabbed += abs(wrap_pi(b.start_heading_rad - a.start_heading_rad)) > math.radians(1)
    assert crabbed > 10
    # Stretched along their courses, they still meet: nearly every one an NMAC unavoided.
    miss = {}
    for name, paths in (("calm", calm), ("windy", windy)):
        res, _ = run_scenarios([load_scenario(p) for p in paths])
        miss[name] = np.array([r["min_horizontal_m"] for r in res])
        assert np.mean([r["nmac"] for r in res]) >= 0.9, name
    assert abs(np.median(miss["windy"]) - np.median(miss["calm"])) < 25.0


def test_a_wind_draw_is_none_when_calm_and_absent_from_the_file():
    assert generate.draw_wind(np.random.default_rng(0), 0.0) is None
    windy = generate.Mix(wind_mps=10.0)
    doc = generate.encounter("w", np.random.default_rng(0), windy, None, np.random.default_rng(1))
    assert 0.0 <= parse_scenario(Node(doc, "<generated>")).wind.speed_mps <= 10.0
    assert "wind" not in generate.encounter("c", np.random.default_rng(0), windy)  # no stream


@pytest.fixture(scope="module")
def wind_rec() -> fit.Recording:
    return fit.read_tlog(DATA / "reference" / "arduplane" / "arduplane-steps-wind.tlog")


def test_the_wind_recording_shows_the_crab_its_readme_describes(wind_rec):
    """Holding heading 358.4 (step 4, from 132.5 s) the ground course was 14-17 deg and
    the ground speed 24-25 m/s (shared/reference/README.md)."""
    sel = (wind_rec.t_s > 145.0) & (wind_rec.t_s < 152.0)
    course = np.degrees(wind_rec.course[sel]) % 360
    assert np.all((course > 13.5) & (course < 18.0)), course
    assert np.all((wind_rec.ground_speed[sel] > 23.5) & (wind_rec.ground_speed[sel] < 25.5))


def ground_errors(rec: fit.Recording, wind) -> dict[str, float]:
    model = fit.replay(rec, load_aircraft("arduplane").limits, load_aircraft("arduplane").gains,
                       wind=wind)  # fmt: skip
    course = np.abs(np.angle(np.exp(1j * (model.course - rec.course)))) / DEG
    speed = model.ground_speed - rec.ground_speed
    return {"course_max_deg": course.max(), "course_p95_deg": np.percentile(course, 95),
            "speed_p95_mps": np.percentile(np.abs(speed), 95), "speed_median_mps": np.median(speed),
            "worst": fit.worst_error(fit.compare(rec, model))}  # fmt: skip


def test_the_arduplane_profile_tracks_the_ground_in_wind_as_it_does_in_calm(wind_rec):
    """The profile fitted in calm, flown in the recording's wind: the air-relative steps
    within the calm fit's 20 %, and the course and ground speed as close to the
    recording's as the calm flight's are to its own (docs/dynamics.md, "In wind")."""
    calm = ground_errors(fit.read_tlog(DATA / "reference" / "arduplane" / "arduplane-steps.tlog"),
                         None)  # fmt: skip
    windy = ground_errors(wind_rec, WEST_8)
    assert windy["worst"] <= 0.2, windy
    assert windy["course_max_deg"] <= 20.0, windy  # the calm fit's heading bound
    assert windy["course_p95_deg"] <= calm["course_p95_deg"] + 0.5, (windy, calm)
    assert windy["speed_p95_mps"] <= calm["speed_p95_mps"] + 0.25, (windy, calm)
    # The recording's ground speed exceeds its VFR_HUD airspeed by about 1.6 m/s in calm
    # too (equivalent against true airspeed, and the GPS's lag): the same offset here.
    assert abs(windy["speed_median_mps"] - calm["speed_median_mps"]) <= 0.5, (windy, calm)
    # Flown without the wind, the same profile misses the ground track by far.
    blind = ground_errors(wind_rec, None)
    assert blind["course_max_deg"] > 30.0 and blind["speed_p95_mps"] > 5.0, blind


def test_the_companion_asks_arduplane_for_a_course_with_a_bank_it_can_fly(tmp_path):
    """43002 as a course over the ground (what the decision means), with the
    configured lateral acceleration; a config that would never turn is refused."""
    from pymavlink.dialects.v20 import ardupilotmega as mav

    from fisra_companion.service.config import ServiceConfig, load_config
    from fisra_companion.service.profiles import Profile

    sent = []
    cfg = ServiceConfig(lateral_accel_mps2=5.0)
    profile = Profile(cfg, sent.append, lambda: (1, 1), lambda *a, **k: None)
    profile._command("heading", 90.0)
    (msg,) = sent
    assert msg.command == mav.MAV_CMD_GUIDED_CHANGE_HEADING
    assert msg.param1 == mav.HEADING_TYPE_COURSE_OVER_GROUND and msg.param2 == 90.0
    assert msg.param3 == 5.0
    bad = tmp_path / "bad.yaml"
    bad.write_text("lateral_accel_mps2: 0\n")
    with pytest.raises(FileFormatError, match=r"bad.yaml: lateral_accel_mps2: expected at least 1"):
        load_config(bad)


def head_on_decisions(wind):
    """The shipped logic's decisions over 40 s of a head-on in which the UAV flies north
    at 22 m/s over the ground and the intruder south at 25 m/s, both as measured over
    the ground; the UAV's air state is its ground motion less ``wind`` (None: calm)."""
    from fisra_companion.decision.avoidance import Avoidance

    avoid = Avoidance(load_fis(shipped_fis()), 1)
    w = np.zeros(2) if wind is None else wind
    air = np.array([22.0, 0.0]) - w  # north at 22 m/s over the ground
    desired = Command(np.array([0.0]), np.array([150.0]), np.array([np.hypot(*air)]))
    out = []
    for t in np.arange(0.0, 40.0, 0.5):
        own = State.from_arrays(p_n=[22.0 * t], p_e=[0.0], p_d=[-150.0], v_a=[np.hypot(*air)],
                                psi=[np.arctan2(air[1], air[0])], gamma=[0.0], phi=[0.0],
                                phi_dot=[0.0])  # fmt: skip
        p = np.array([[[1800.0 - 25.0 * t, 10.0, -150.0]]])
        v = np.array([[[-25.0, 0.0, 0.0]]])
        ground = None if wind is None else np.array([[22.0, 0.0, 0.0]])
        d = avoid.decide(own, desired, np.zeros(1), Limits(), np.array([True]), p, v,
                         np.ones((1, 1), bool), ground_vel=ground)  # fmt: skip
        out.append((d.avoiding[0], d.level[0, 0], d.command.psi_c[0], d.command.h_c[0],
                    d.command.va_c[0]))  # fmt: skip
    return np.array(out)


def test_the_decision_over_the_ground_alerts_as_in_calm_and_commands_airspeeds():
    """In a crosswind the pair's motion over the ground is the calm one, so the alerts
    come at the same cycles; the commands are courses, and airspeeds within the
    aircraft's airspeed limits (a tailwind does not make its full speed faster)."""
    calm = head_on_decisions(None)
    assert calm[:, 0].any()  # it did alert and avoid
    for wind in (np.array([0.0, 10.0]), np.array([-8.0, 0.0]), np.array([6.0, 0.0])):
        windy = head_on_decisions(wind)
        np.testing.assert_array_equal(windy[:, 1], calm[:, 1])  # TA / RA at the same cycles
        before = ~windy[:, 0].astype(bool)
        np.testing.assert_allclose(windy[before, 2], 0.0, atol=1e-12)  # the desired course
        air_speed = np.hypot(*(np.array([22.0, 0.0]) - wind))
        np.testing.assert_allclose(windy[before, 4], air_speed, rtol=1e-12)
        assert np.all(
            (windy[:, 4] >= Limits.v_min_mps - 1e-9) & (windy[:, 4] <= Limits.v_max_mps + 1e-9)
        )


def test_a_climb_over_the_ground_comes_out_of_the_airspeed():
    """A UAV at 16 m/s of air into a 7 m/s headwind is at 9 m/s over the ground, the
    speed the decision reasons with (offset -7). Climbing at 8 m/s it covers
    sqrt(16^2 - 8^2) - 7 = 6.9 m/s over the ground, as the point mass flies it, not
    the sqrt(9^2 - 8^2) = 4.1 m/s of a 9 m/s airspeed; no offset is the calm split."""
    climb = Command(np.array([0.0]), np.array([1000.0]), np.array([9.0]))
    vel = command_velocity(climb, np.array([0.0]), 1.0, 8.0, offset_mps=-7.0)
    np.testing.assert_allclose(vel[0], [np.sqrt(16.0**2 - 8.0**2) - 7.0, 0.0, -8.0])
    calm = command_velocity(climb, np.array([0.0]), 1.0, 8.0)
    np.testing.assert_allclose(calm[0], [np.sqrt(9.0**2 - 8.0**2), 0.0, -8.0])

    state = State.from_arrays(p_n=[0.0], p_e=0.0, p_d=0.0, v_a=16.0, psi=0.0,
                              gamma=np.arcsin(8.0 / 16.0), phi=0.0, phi_dot=0.0)  # fmt: skip
    np.testing.assert_allclose(ground_velocity(state, wind_ne(7.0, 0.0))[0], vel[0], atol=1e-9)


def test_a_ground_velocity_in_calm_decides_as_calm():
    """The service always passes its ground velocity: in calm it must decide as fast
    time's calm decision does (the ground frame has nothing that switches on)."""
    calm = head_on_decisions(None)
    assert calm[:, 0].any()
    np.testing.assert_allclose(head_on_decisions(np.zeros(2)), calm, rtol=0, atol=1e-9)
