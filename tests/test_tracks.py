"""Aircraft that fly a recorded track (SPEC §3 ``track: {file: PATH}``): exactly on
the path in fast time and in the SITL, seen like any other aircraft, strictly checked."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import run_cli
from mav import Gcs, free_base_port, start

from fisra_companion.core import tracks
from fisra_companion.formats import trajectory
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.formats.schema import FileFormatError

UAV = """  - id: uav
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 6000, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
"""


def circling_track(path, t_end=130.0, dt=2.0, alt=200.0):
    """A glider-like intruder: a 250 m circle at 35 m/s whose centre drifts south
    onto the UAV's path, so that it meets the UAV turning (t_s, north, east, alt)."""
    t = np.arange(-2.0, t_end + dt, dt)
    w, meet = 35.0 / 250.0, 70.0  # on the UAV (25 m/s north) at t = 70 s
    cn = 25.0 * meet - 250 * np.cos(w * meet) + 12.0 * (meet - t)
    ce = -250 * np.sin(w * meet)
    rows = np.stack(
        [t, cn + 250 * np.cos(w * t), ce + 250 * np.sin(w * t), np.full_like(t, alt)], -1
    )
    with open(path, "w") as f:
        f.write("t_s,north_m,east_m,alt_m\n")
        f.writelines(",".join(f"{x:.3f}" for x in r) + "\n" for r in rows)
    return rows


def scenario(tmp_path, track_keys="track: {file: glider.csv}", extra="", duration=120, origin=""):
    p = tmp_path / "tracked.yaml"
    p.write_text(f"""format: fisra-scenario/1
name: tracked
duration_s: {duration}
{origin}aircraft:
{UAV}  - id: glider
    {track_keys}
    avoidance: false
{extra}""")
    return p


def test_a_tracked_aircraft_flies_exactly_its_track(tmp_path):
    rows = circling_track(tmp_path / "glider.csv")
    p = scenario(tmp_path)
    out = tmp_path / "traj"
    r = run_cli(
        "fisra", "eval", p, "--no-avoidance", "--trajectories", out, "--json", tmp_path / "r.json"
    )
    assert r.returncode == 0, r.stderr
    glider = trajectory.read(out / "tracked.csv")["glider"]
    t = glider["t_s"]
    for col, k in (("north_m", 1), ("east_m", 2), ("alt_m", 3)):
        assert np.allclose(glider[col], np.interp(t, rows[:, 0], rows[:, k]), atol=2e-3)
    # Its heading is the path's direction: along the circle, 90 deg ahead of the radius.
    _, vel = tracks.sample(t, rows[:, 0], np.stack([rows[:, 1], rows[:, 2], -rows[:, 3]], -1))
    want = np.degrees(np.arctan2(vel[:, 1], vel[:, 0])) % 360
    assert np.allclose((glider["heading_deg"] - want + 180) % 360 - 180, 0, atol=1e-2)
    assert json.loads((tmp_path / "r.json").read_text())["results"][0]["nmac"]


def test_the_uav_sees_and_avoids_a_circling_intruder(tmp_path):
    circling_track(tmp_path / "glider.csv")
    p = scenario(tmp_path)
    r = run_cli("fisra", "eval", p, "--json", tmp_path / "r.json")
    assert r.returncode == 0, r.stderr
    res = json.loads((tmp_path / "r.json").read_text())["results"][0]
    assert res["alerted"]["uav"] and not res["alerted"]["glider"]
    assert not res["nmac"], res["min_horizontal_m"]


def test_a_lat_lon_track_is_placed_by_the_origin(tmp_path):
    rows = circling_track(tmp_path / "ne.csv")
    lat = -35.0 + np.degrees(
        rows[:, 1] / 6356752.0
    )  # a rough sphere: compared to the loader's frame
    with open(tmp_path / "glider.csv", "w") as f:
        f.write("t_s,lat_deg,lon_deg,alt_m,id\n")
        f.writelines(f"{r[0]},{la:.9f},150.0,{r[3]},g\n" for r, la in zip(rows, lat, strict=True))
    sc = load_scenario(
        scenario(tmp_path, origin="origin: {lat_deg: -35.0, lon_deg: 150.0, alt_m: 500}\n")
    )
    track = sc.aircraft[1].track
    assert np.allclose(track.ned[:, 0], rows[:, 1], rtol=0.01) and np.allclose(
        track.ned[:, 1], 0, atol=1e-6
    )
    assert np.allclose(-track.ned[:, 2], rows[:, 3])


@pytest.mark.parametrize(
    ("csv", "keys", "extra", "message"),
    [
        ("t_s,north_m,east_m,alt_m\n0,0,0,1\n0,1,1,1\n200,2,2,2\n", None, "", r"line 3: expected t_s to rise strictly"),
        ("t_s,north_m,east_m,alt_m\n0,0,0,1\n60,1,1,1\n", None, "", r"expected the track to cover duration_s 120"),
        ("t_s,north_m,alt_m\n0,0,1\n200,1,1\n", None, "", r"expected columns t_s,north_m,east_m,alt_m"),
        ("t_s,lat_deg,lon_deg,alt_m\n0,0,0,1\n200,1,1,1\n", None, "", r"need the scenario's origin"),
        ("t_s,north_m,east_m,alt_m\n1,0,0,1\n200,1,1,1\n", None, "", r"start at t_s 0 or before"),
        ("t_s,north_m,east_m,alt_m\n0,0,x,1\n200,1,1,1\n", None, "", r"line 2: expected numbers"),
        ("t_s,north_m,east_m,alt_m,id\n0,0,0,1,a\n200,1,1,1,b\n", None, "", r"the track of one aircraft"),
        (None, None, "", r"aircraft\[1\]\.track\.file: .*nosuch\.csv"),
        ("t_s,north_m,east_m,alt_m\n0,0,0,1\n200,1,1,1\n", "track: {file: glider.csv}\n    start: {north_m: 0, east_m: 0, alt_m: 1, airspeed_mps: 20, heading_deg: 0}", "", r"aircraft\[1\]\.start: expected no start or target beside track"),
        ("t_s,north_m,east_m,alt_m\n0,0,0,1\n200,1,1,1\n", "track: {file: glider.csv}\n    v_max_mps: 50", "", r"aircraft\[1\]\.v_max_mps: expected no performance keys"),
    ],
)  # fmt: skip
def test_a_bad_track_is_a_one_line_error(tmp_path, csv, keys, extra, message):
    if csv is not None:
        (tmp_path / "glider.csv").write_text(csv)
    p = scenario(
        tmp_path,
        track_keys=keys
        or ("track: {file: nosuch.csv}" if csv is None else "track: {file: glider.csv}"),
    )
    with pytest.raises(FileFormatError, match=message):
        load_scenario(p)
    r = run_cli("fisra", "eval", p)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "tracked.yaml" in r.stderr


def test_a_track_on_an_aircraft_that_avoids_is_refused(tmp_path):
    circling_track(tmp_path / "glider.csv")
    p = scenario(tmp_path)
    p.write_text(p.read_text().replace("avoidance: false", "avoidance: true"))
    with pytest.raises(FileFormatError, match=r"aircraft\[1\]\.track: expected avoidance: false"):
        load_scenario(p)


def test_the_sitl_flies_the_track_and_reports_it_by_adsb(tmp_path):
    rows = circling_track(tmp_path / "glider.csv")
    p = scenario(
        tmp_path,
        duration=40,
        origin="origin: {lat_deg: -35.363262, lon_deg: 149.165237, alt_m: 584}\n",
    )
    port = free_base_port()
    gcs = Gcs(port)
    truth = tmp_path / "truth.csv"
    proc = start("fisra-sitl", p, "--port", port, "--speedup", 10, "--truth", truth)
    try:
        gcs.connect()
        gcs.request_streams(4)
        report = gcs.wait("ADSB_VEHICLE", 10)
        assert report is not None
        assert proc.wait(30) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
        gcs.close()
    glider = trajectory.read(truth)["glider"]
    t = glider["t_s"]
    assert t[-1] >= 39.0
    for col, k in (("north_m", 1), ("east_m", 2), ("alt_m", 3)):
        assert np.allclose(glider[col], np.interp(t, rows[:, 0], rows[:, k]), atol=2e-3)
    # ArduPlane forwards the traffic it hears as ADSB_VEHICLE: at the track's place.
    from fisra_companion.core.geo import DEFAULT_ORIGIN, geodetic_to_ned

    n, e, _ = geodetic_to_ned(DEFAULT_ORIGIN, report.lat / 1e7, report.lon / 1e7, 0.0)
    d = np.hypot(np.interp(t, rows[:, 0], rows[:, 1]) - n, np.interp(t, rows[:, 0], rows[:, 2]) - e)
    assert d.min() < 50.0
    assert math.isclose(report.altitude / 1000, 584 + 200, abs_tol=2)
