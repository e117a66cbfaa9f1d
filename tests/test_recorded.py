"""Encounters from real recorded traffic: reading, cleaning, flyable tracks,
``fisra generate --from-recordings``, and the shipped library of them."""

from __future__ import annotations

import filecmp
import gzip
import json

import numpy as np
import pytest
from conftest import DATA, SCENARIOS, run_cli

from fisra_companion.core.units import DEG
from fisra_companion.formats import recordings
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.formats.schema import FileFormatError
from fisra_companion.studies import recorded

RECORDED = DATA / "reference" / "recorded"


def test_the_readers_read_records_and_readsb_traces():
    (glider,) = recordings.read(RECORDED / "gliders" / "luberon.json.gz")
    assert glider.kind == "gliders" and glider.icao24 == "ddfd15" and len(glider.t_s) > 1000
    assert np.all(np.diff(glider.t_s) >= 0) and 10 < np.median(glider.gs_mps) < 40
    (jet,) = recordings.read(RECORDED / "readsb" / "trace_ac671b_part.json")
    assert jet.kind == "readsb" and jet.callsign == "N899DN"
    raw = json.loads((RECORDED / "readsb" / "trace_ac671b_part.json").read_text())["trace"]
    feet = [row[3] for row in raw if isinstance(row[3], int | float) and row[4] is not None]
    assert len(jet.t_s) == len(feet) and jet.alt_m.max() == pytest.approx(max(feet) * 0.3048)


def test_the_readers_read_beast_captures_and_tlogs(tmp_path):
    """The dump1090 sample (pyModeS decodes it; the 4th position has no velocity
    within 5 s) and the ADS-B intruder ArduPlane forwarded in a real SITL flight."""
    (airliner,) = recordings.read(RECORDED / "dump1090" / "sample_dump1090.bin")
    assert airliner.icao24 == "48520a" and airliner.kind == "dump1090" and len(airliner.t_s) == 3
    assert airliner.gs_mps == pytest.approx(395 * 0.514444, rel=1e-5)
    assert airliner.alt_m == pytest.approx((38000 + 250) * 0.3048)
    assert np.all((airliner.lat_deg > 43.6) & (airliner.lat_deg < 43.7))
    tlog = DATA / "reference" / "arduplane" / "arduplane-gps.tlog"
    (intruder,) = recordings.read(tlog)
    assert intruder.icao24 == "c0ffee" and intruder.callsign == "INTRUDR1"
    assert np.all(intruder.gs_mps == 25.0) and np.all(intruder.track_rad == pytest.approx(np.pi))
    # Vehicle time, not the SITL's slow wall time: the positions move at the reported 25 m/s.
    step = np.flatnonzero(np.diff(intruder.lat_deg))  # fixes that moved (repeats are stale)
    a, b = step[0] + 1, step[-1] + 1
    metres = (intruder.lat_deg[a] - intruder.lat_deg[b]) * 110_950
    assert metres / (intruder.t_s[b] - intruder.t_s[a]) == pytest.approx(25.0, rel=0.05)
    (tmp_path / "noise.bin").write_bytes(b"not beast")
    with pytest.raises(FileFormatError, match=r"noise\.bin: expected a Beast capture"):
        recordings.read(tmp_path / "noise.bin")


def test_a_file_that_is_not_a_recording_is_a_one_line_error(tmp_path):
    p = tmp_path / "x.json"
    p.write_text('{"a": 1}')
    with pytest.raises(FileFormatError, match=r"x\.json: expected a list of records"):
        recordings.read(p)
    r = run_cli(
        "fisra",
        "generate",
        "--from-recordings",
        p,
        "--count",
        "2",
        "--seed",
        "1",
        "--out",
        tmp_path / "o",
    )
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "x.json" in r.stderr


def records(rows):
    keys = (
        "timestamp",
        "latitude",
        "longitude",
        "altitude",
        "groundspeed",
        "track",
        "vertical_rate",
    )
    return [
        dict(zip(keys, r, strict=True)) | {"icao24": "abc123", "callsign": "TEST"} for r in rows
    ]


def test_cleaning_drops_stale_repeats_and_jumps_and_splits_at_gaps(tmp_path):
    rows = []
    for k in range(20):  # 50 m/s north, a fix every 5 s; every position reported twice
        lat = 45.0 + k * 250 / 111_132
        rows += [
            (1e12 + k * 5000, lat, 5.0, 1000, 97, 0, 0),
            (1e12 + k * 5000 + 2500, lat, 5.0, 1000, 97, 0, 0),
        ]
    rows.append((1e12 + 20 * 5000, 46.0, 5.0, 1000, 97, 0, 0))  # 10 km in 5 s: an outlier
    rows += [
        (1e12 + 200_000 + k * 5000, 45.3 + k * 250 / 111_132, 5.0, 1000, 97, 0, 0) for k in range(5)
    ]
    p = tmp_path / "r.json.gz"
    with gzip.open(p, "wt") as f:
        json.dump(records(rows), f)
    (r,) = recordings.read(p)
    runs = recorded.clean(r)
    assert [len(x.t_s) for x in runs] == [20, 5]  # repeats and the jump dropped; split at the gap
    assert np.all(np.diff(runs[0].t_s) == 5.0)


def test_a_track_crossing_north_turns_the_short_way(tmp_path):
    """Track angles are interpolated on the circle: from 350 to 10 degrees the
    smoothed path keeps heading north (shared/reference: some tracks cross north
    with the angle interpolated the wrong way round)."""
    rows, lat, lon = [], 45.0, 5.0
    for k in range(30):
        trk = 350.0 if k < 15 else 10.0
        rows.append((1e12 + k * 5000, lat, lon, 1000, 60 / 0.514444, trk, 0))
        lat += 5 * 60 * np.cos(trk * DEG) / 111_132
        lon += 5 * 60 * np.sin(trk * DEG) / (111_320 * np.cos(45 * DEG))
    p = tmp_path / "n.json"
    p.write_text(json.dumps(records(rows)))
    (r,) = recordings.read(p)
    track = recorded.smooth(recorded.clean(r)[0])
    v = np.diff(track, axis=0)
    assert np.all(v[:, 0] > 50)  # always flying north at about 60 m/s, never turning south
    assert np.abs(np.hypot(v[:, 0], v[:, 1]) - 60).max() < 5


def test_the_smoothed_track_stays_near_the_fixes():
    (glider,) = recordings.read(RECORDED / "gliders" / "luberon.json.gz")
    run = max(recorded.clean(glider), key=lambda x: len(x.t_s))
    track = recorded.smooth(run)
    from fisra_companion.core.geo import Origin, geodetic_to_ned

    n, e, _ = geodetic_to_ned(Origin(run.lat_deg[0], run.lon_deg[0]), run.lat_deg, run.lon_deg, 0.0)
    t = run.t_s - run.t_s[0]
    d = np.hypot(np.interp(t, np.arange(len(track)), track[:, 0]) - n,
                 np.interp(t, np.arange(len(track)), track[:, 1]) - e)  # fmt: skip
    assert np.sqrt((d**2).mean()) < 60.0  # shared/reference: about 60 m rms
    speed = np.hypot(*np.diff(track[:, :2], axis=0).T)
    assert speed.max() < 80.0  # flyable: a glider, not the fixes' jumps


def test_generate_from_recordings_is_reproducible_and_every_encounter_a_conflict(tmp_path):
    args = ("--from-recordings", RECORDED, "--count", "6", "--seed", "3")
    for out in ("a", "b"):
        r = run_cli("fisra", "generate", *args, "--out", tmp_path / out)
        assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert len(names) == 12  # a scenario and its track each
    assert all(filecmp.cmp(tmp_path / "a" / n, tmp_path / "b" / n, shallow=False) for n in names)
    r = run_cli("fisra", "eval", tmp_path / "a", "--no-avoidance", "--json", tmp_path / "none.json")
    assert r.returncode == 0, r.stderr
    results = json.loads((tmp_path / "none.json").read_text())["results"]
    assert all(x["nmac"] for x in results)
    kinds = {load_scenario(p).description.split(",")[0] for p in (tmp_path / "a").glob("*.yaml")}
    assert kinds <= {"recorded: gliders", "recorded: calibration", "recorded: readsb"}


def test_the_recorded_library_ends_without_an_nmac(tmp_path):
    """configs/scenarios/recorded: real manoeuvring and straight traffic with ADS-B
    Out; every one an NMAC without avoidance, none with the shipped logic."""
    lib = SCENARIOS / "recorded"
    for flags, want in ((("--no-avoidance",), True), ((), False)):
        r = run_cli("fisra", "eval", lib, *flags, "--json", tmp_path / "r.json")
        assert r.returncode == 0, r.stderr
        results = json.loads((tmp_path / "r.json").read_text())["results"]
        assert len(results) == 12 and all(x["nmac"] == want for x in results), [
            (x["scenario"], x["min_slant_m"]) for x in results
        ]


def test_training_refuses_a_recording_in_both_training_and_validation(tmp_path):
    """Issue 36: no recording feeds two splits. Library encounters 00000 and 00003 are
    both cut from oxford_cambridge; 00001 from munich, and paper-head-on from none."""
    lib = SCENARIOS / "recorded"
    assert recorded.source_recording(lib / "recorded-00001.yaml") == "munich.json.gz"
    assert recorded.source_recording(SCENARIOS / "paper-head-on.yaml") is None
    res = run_cli("fisra", "train", "--scenarios", lib / "recorded-00000.yaml", "--validation",
                  lib / "recorded-00003.yaml", "--out", tmp_path / "x.yaml")  # fmt: skip
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1, res.stderr
    assert "oxford_cambridge.json.gz" in res.stderr and "one split" in res.stderr
    assert not (tmp_path / "x.yaml").exists()


def test_generate_names_the_aircraft_profile_of_the_aircraft_that_avoids(tmp_path):
    """``fisra generate --aircraft``: the UAV flies the named profile, the recorded
    intruder its track; the source note is kept, and a bad profile writes nothing."""
    out = tmp_path / "ap"
    args = ("--from-recordings", RECORDED / "gliders", "--count", "2", "--seed", "3")
    r = run_cli("fisra", "generate", *args, "--aircraft", "arduplane", "--out", out)
    assert r.returncode == 0, r.stderr
    for p in sorted(out.glob("*.yaml")):
        sc = load_scenario(p)
        uav, intruder = sc.aircraft
        assert uav.profile == "arduplane" and not intruder.profile, p
        assert recorded.source_recording(p) is not None
    bad = run_cli("fisra", "generate", "--count", "1", "--seed", "1", "--aircraft", "nowhere",
                  "--out", tmp_path / "bad")  # fmt: skip
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1, bad.stderr
    assert "--aircraft" in bad.stderr and not (tmp_path / "bad").exists()
