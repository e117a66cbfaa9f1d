"""Traffic that does not avoid back (issue 16): ADS-B Out is not cooperation.

The logic predicts every intruder on its own velocity, backs the FIS up with the
vertical escape whatever sensor sees the threat, and ends an RA once the threat
is resolved rather than when the range exceeds DMOD."""

import csv
import json

import numpy as np
import pytest
from conftest import SCENARIOS, run_cli
from mav import mav

from fisra_companion.core.detection import detector
from fisra_companion.core.dynamics import State
from fisra_companion.core.geo import Origin
from fisra_companion.core.resolution import predicted_miss
from fisra_companion.core.sensing import (
    AdsbConfig,
    RadarConfig,
    frd_to_ned,
    ned_to_frd,
    radar_track_kept,
)
from fisra_companion.decision.threats import resolved
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.ownship import Ownship
from fisra_companion.service.traffic import Track, TrafficTable

RA = detector("paper").ra  # DMOD 593 m, ZTHR 174 m


def pair(d_ne, v_int_ne, d_down=0.0, v_own_ne=(25.0, 0.0), v_int_down=0.0):
    own_pos, own_vel = np.zeros(3), np.array([*v_own_ne, 0.0])
    int_pos = np.array([*d_ne, d_down])
    int_vel = np.array([*v_int_ne, v_int_down])
    return bool(resolved(own_pos, own_vel, int_pos, int_vel, RA))


def test_resolved_when_diverging_or_predicted_to_miss_by_the_ra_volume():
    assert not pair((1500, 10), (-25, 0))  # head-on, 10 m miss
    assert pair((-300, 10), (-25, 0))  # the same pair 300 m past each other: opening
    assert not pair((-100, 10), (-25, 0), d_down=-20, v_int_down=3)  # opening, but inside
    assert pair((1500, 700), (-25, 0))  # converging, but 700 m abeam at CPA (> DMOD)
    assert pair((1500, 0), (-25, 0), d_down=-300)  # 300 m above, level: > ZTHR
    assert not pair((1500, 0), (-25, 0), d_down=-300, v_int_down=8)  # ... descending onto us


def test_a_climb_back_under_a_slow_overtaker_is_not_resolved():
    """test-04947 of the 5,000 set: the UAV (15 m/s) passed under an ADS-B intruder
    that had slowed to 20 m/s, 180 m above and 27 m ahead. Its horizontal CPA is
    now, where the pair is beyond ZTHR; climbing back to its level at 4 m/s brings
    it within 60 m of the intruder's height 30 s later, with the intruder 177 m
    ahead. Judged at the horizontal CPA alone it was resolved, the RA ended, and the
    UAV met the intruder at 30 m vertical."""
    own_pos, int_pos = np.zeros(3), np.array([27.0, 0.0, -180.0])
    climb_back = np.array([15.0, 0.0, -4.0])  # toward its desired height, 161 m up
    int_vel = np.array([20.0, 0.0, 0.0])
    assert not resolved(own_pos, climb_back, int_pos, int_vel, RA, 161.0)
    assert resolved(own_pos, np.array([15.0, 0.0, 0.0]), int_pos, int_vel, RA, 0.0)  # level
    # The least of max(h / DMOD, v / ZTHR) over the 30 s horizon is at its end.
    miss = predicted_miss(own_pos, climb_back, int_pos, int_vel, RA.dmod_m, RA.zthr_m, 161.0)
    assert miss == pytest.approx(max((27 + 5 * 30) / RA.dmod_m, (180 - 4 * 30) / RA.zthr_m))


def avoiding_after_cpa_s(csv_path, own="uav1", other="intruder") -> tuple[float, float]:
    """(last avoiding time - time of the horizontal CPA, minimum horizontal distance)."""
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    by_t: dict[float, dict] = {}
    for r in rows:
        by_t.setdefault(float(r["t_s"]), {})[r["id"]] = r
    t = np.array(sorted(by_t))
    d = np.array([np.hypot(float(by_t[k][own]["north_m"]) - float(by_t[k][other]["north_m"]),
                           float(by_t[k][own]["east_m"]) - float(by_t[k][other]["east_m"]))
                  for k in t])  # fmt: skip
    avoiding = np.array([by_t[k][own]["avoiding"] in ("1", "true", "True") for k in t])
    return float(t[avoiding].max() - t[np.argmin(d)]), float(d.min())


def test_ra_ends_soon_after_the_closest_approach(tmp_path):
    """The paper's thresholds alone held the RA while the range stayed under DMOD:
    about 12 s more at this closure (48 m/s), plus the 3 s hysteresis."""
    res = run_cli("fisra", "eval", SCENARIOS / "adsb-head-on.yaml", "--trajectories", tmp_path)
    assert res.returncode == 0, res.stderr
    after, _ = avoiding_after_cpa_s(tmp_path / "adsb-head-on.csv")
    assert after < 8.0, f"still avoiding {after:.1f} s after the closest approach"


@pytest.mark.parametrize("name", ["adsb-head-on", "adsb-crossing-90", "adsb-overtake",
                                  "adsb-descend-through"])  # fmt: skip
def test_library_adsb_intruders_never_avoid_and_are_nmacs_without_avoidance(name):
    """The four library encounters with traffic that broadcasts ADS-B and never
    avoids are real conflicts (the guard test checks that the shipped FIS resolves them)."""
    import json

    res = run_cli("fisra", "eval", SCENARIOS / f"{name}.yaml", "--no-avoidance")
    r = json.loads(res.stdout)["results"][0]
    assert r["nmac"]
    text = (SCENARIOS / f"{name}.yaml").read_text()
    assert "avoidance: false" in text and "adsb_out: true" in text


def _radar_only_sensors():
    active = np.ones((1, 2), bool)
    return SimulatedSensors(active, ~active, active, active, RadarConfig(), AdsbConfig(), seed=0,
                            track_timeout_s=5.0)  # fmt: skip


def _pair_state(int_n, int_e, own_psi):
    """The ownship at the origin (300 m), heading ``own_psi``; the intruder southbound."""
    return State.from_arrays(p_n=[[0.0, int_n]], p_e=[[0.0, int_e]], p_d=-300.0, v_a=20.0,
                             psi=[[own_psi, np.pi]], gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip


def test_radar_track_out_of_view_is_coasted_until_the_radar_could_see_it():
    """A radar-only UAV that turns away from its threat keeps avoiding it: the
    retrained FIS of release 5 turned from a crossing intruder, lost it from the
    +-60 deg view, forgot it after 5 s, turned back and met it (SITL NMAC 70 m)."""
    radar = _radar_only_sensors()
    for t in (0.0, 0.1):  # ahead, coming south: two points give its velocity
        assert radar.perceive(t, _pair_state(400.0 - 20.0 * t, 0.0, 0.0))[2][0, 0, 1]
    # The ownship now heads west: the intruder (and its prediction) is off the right wing,
    # then behind. The radar cannot see it there, so the prediction is kept.
    for t in (10.0, 30.0, 59.0):
        pos, vel, seen, _ = radar.perceive(t, _pair_state(400.0 - 20.0 * t, 0.0, -np.pi / 2))
        assert seen[0, 0, 1], t
        assert pos[0, 0, 1, :2] == pytest.approx([400.0 - 20.0 * t, 0.0])
        assert vel[0, 0, 1, :2] == pytest.approx([-20.0, 0.0], abs=1e-9)
    limit = RadarConfig().coast_out_of_view_s
    assert not radar.perceive(limit + 1.0, _pair_state(-820.0, 0.0, -np.pi / 2))[2][0, 0, 1]
    # Seen once only, then off the wing: kept too, standing where it was seen (release
    # 22 forgot such a sighting after the timeout, returned to its level and met the
    # intruder: test-04420 of the 5,000 set), until the radar could see it there.
    radar = _radar_only_sensors()
    radar.perceive(0.0, _pair_state(400.0, 0.0, 0.0))
    for t in (4.9, 5.1, 30.0):
        pos, vel, seen, _ = radar.perceive(t, _pair_state(400.0 - 20.0 * t, 0.0, -np.pi / 2))
        assert seen[0, 0, 1], t
        assert pos[0, 0, 1, :2] == pytest.approx([400.0, 0.0]) and not vel[0, 0, 1].any()
    assert not radar.perceive(30.1, _pair_state(-202.0, 0.0, 0.0))[2][0, 0, 1]  # facing it
    # Turned back toward the prediction, and nothing there: the track is gone at once.
    radar = _radar_only_sensors()
    for t in (0.0, 0.1):
        radar.perceive(t, _pair_state(400.0 - 20.0 * t, 0.0, 0.0))
    assert radar.perceive(8.0, _pair_state(240.0, 0.0, -np.pi / 2))[2][0, 0, 1]
    assert not radar.perceive(8.1, _pair_state(238.0, 3000.0, 0.0))[2][0, 0, 1]


def test_service_traffic_table_keeps_radar_tracks_out_of_view_alike():
    """The service's table applies the same rule (``sensing.radar_track_kept``)."""
    cfg = ServiceConfig()
    own = Ownship(origin=Origin(-35.36, 149.16), alt_m=300.0, yaw_rad=0.0)
    table = TrafficTable(cfg)
    for key, pos in ((("radar", 1), (400.0, 0.0)), (("radar", 2), (400.0, 30.0))):
        table.tracks[key] = Track(key, np.array([*pos, -300.0]), np.array([-20.0, 0.0, 0.0]), 0.0,
                                  updates=2)  # fmt: skip
    table.tracks[("radar", 3)] = Track(
        ("radar", 3), np.array([400.0, 0.0, -300.0]), np.zeros(3), 0.0
    )
    table.tracks[("adsb", 7)] = Track(("adsb", 7), np.array([0.0, 400.0, -300.0]), np.zeros(3), 0.0)
    own.yaw_rad = -np.pi / 2  # turned west: the radar predictions are off the right wing
    table.expire(10.0, own)
    # The stale ADS-B track is dropped; the radar tracks, the single sighting too, are kept.
    assert set(table.tracks) == {("radar", 1), ("radar", 2), ("radar", 3)}
    own.yaw_rad = 0.0  # facing the predictions again, and no update came
    table.expire(10.1, own)
    assert not table.tracks


def test_radar_measure_reports_what_its_errors_allow():
    """RadarConfig's measurement fields: exact by default; p_detect thins the
    reports; range and angle errors scatter them with the configured sigmas."""
    from fisra_companion.core.sensing import radar_measure

    rng = np.random.default_rng(1)
    rel = np.broadcast_to(np.array([400.0, 100.0, -50.0]), (20000, 3))
    same, seen = radar_measure(rel, 0.0, 0.0, 0.0, RadarConfig(), rng)
    assert same is rel and seen.all()
    _, seen = radar_measure(rel, 0.0, 0.0, 0.0, RadarConfig(p_detect=0.3), rng)
    assert abs(seen.mean() - 0.3) < 0.02
    noisy, _ = radar_measure(rel, 0.0, 0.0, 0.0, RadarConfig(range_noise_m=10.0), rng)
    r = np.linalg.norm(noisy, axis=-1)
    assert abs(r.std() - 10.0) < 0.5 and abs(r.mean() - np.linalg.norm(rel[0])) < 0.5
    turned, _ = radar_measure(rel, 0.0, 0.0, 0.0, RadarConfig(angle_noise_rad=0.01), rng)
    az = np.arctan2(turned[:, 1], turned[:, 0])
    assert abs(az.std() - 0.01) < 0.001
    assert np.allclose(np.linalg.norm(turned, axis=-1), np.linalg.norm(rel[0]))
    # A slow radar's tracks are kept three scans, in fast time and the service alike.
    kept = radar_track_kept(12.0, rel[:1], 0.0, 0.0, 0.0, RadarConfig(update_period_s=5.0), 5.0)
    assert kept.all()
    assert not radar_track_kept(12.0, rel[:1], 0.0, 0.0, 0.0, RadarConfig(), 5.0).any()


def test_fast_time_reads_the_radar_of_a_service_config(tmp_path):
    cfg = tmp_path / "radar.yaml"
    cfg.write_text("radar_p_detect: 0.5\nradar_range_noise_m: 10\nradar_update_period_s: 1.0\n")
    args = [SCENARIOS / "noncoop-radar.yaml", "--logic", "vertical", "--json"]
    exact, noisy = tmp_path / "exact.json", tmp_path / "noisy.json"
    assert run_cli("fisra", "eval", *args, exact).returncode == 0
    assert run_cli("fisra", "eval", *args, noisy, "--config", cfg).returncode == 0
    a, b = (json.loads(p.read_text())["results"][0] for p in (exact, noisy))
    assert a["min_slant_m"] != b["min_slant_m"]
    cfg.write_text("radar_p_detect: 1.5\n")
    p = run_cli("fisra", "eval", *args, noisy, "--config", cfg)
    assert p.returncode == 2 and "radar_p_detect: expected a probability in [0, 1]" in p.stderr


def test_a_radar_track_is_placed_from_the_pose_it_was_measured_in():
    """A body-frame track parsed late (a companion running behind) is turned and placed
    with the ownship's fix and ATTITUDE of its own time_boot_ms. From the latest pose
    it was placed 700 m off, and the tracks circled the turning ownship (the SITL at
    10x on a loaded machine: an RA cleared before the closest approach, and again)."""
    own, table = Ownship(), TrafficTable(ServiceConfig())
    for k in range(31):  # 3 s north at 25 m/s, turning east at 30 deg/s, nose up 5 deg
        t = 1.0 + 0.1 * k
        lat = -35.36 + 25.0 * (t - 1.0) / 111_195.0
        assert own.accept_fix(lat, 149.16, 300.0, (25.0, 0.0, 0.0), t, t, 40.0) is None
        own.set_attitude(t, 0.3, np.radians(5.0), np.radians(30.0) * (t - 1.0), 0.0)
    intruder = np.array([700.0, 0.0, -300.0])  # 700 m north of the start, at our height
    pos, yaw, pitch, roll = own.pose_at(1.5)
    assert yaw == pytest.approx(np.radians(15.0)) and pos[0] == pytest.approx(12.5, abs=0.1)
    x, y, z = ned_to_frd(intruder - pos, yaw, pitch, roll)
    m = mav.MAVLink_obstacle_distance_3d_message(1500, mav.MAV_DISTANCE_SENSOR_RADAR,
                                                 mav.MAV_FRAME_BODY_FRD, 7, x, y, z, 1.0, 741.0)  # fmt: skip
    assert table.radar(m, own) is None
    assert table.tracks[("radar", 7)].pos == pytest.approx(intruder, abs=0.5)
    latest = own.position_ned() + frd_to_ned(
        np.array([x, y, z]), own.yaw_rad, own.pitch_rad, own.roll_rad
    )
    assert np.linalg.norm(latest - intruder) > 300.0  # what the latest pose would have made of it
    m.time_boot_ms = 0  # older than the 5 s kept: refused, with the reason
    assert "not within the last 5 s of fixes and ATTITUDE" in table.radar(m, own)
