"""Detection (eq. 20-29, TCAS II logic) against hand-computed cases and DAIDALUS."""

import csv
import io

import numpy as np
import pytest
from conftest import DATA, REFERENCE, run_cli

from fisra_companion.core.detection import NONE, RA, TA, Detector, Volume, detector
from fisra_companion.core.geometry import relative
from fisra_companion.core.units import FPM, FT, KNOT, NMI

PAPER = detector("paper")


def pair(own_pos, own_vel, int_pos, int_vel):
    return relative(*(np.array(x, dtype=float) for x in (own_pos, own_vel, int_pos, int_vel)))


def test_head_on_geometry_and_alert():
    # 1000 m apart, 25 m/s each toward the other, same height.
    rel = pair([0, 0, -300], [25, 0, 0], [1000, 0, -300], [-25, 0, 0])
    assert rel.d_h_m == pytest.approx(1000)
    assert rel.v_x_mps == pytest.approx(50)
    assert rel.tau_range_s == pytest.approx(20)
    assert rel.tcpa_s == pytest.approx(20) and rel.dcpa_m == pytest.approx(0, abs=1e-9)
    assert PAPER.level(pair([0, 0, -300], [25, 0, 0], [900, 0, -300], [-25, 0, 0])) == RA


def test_crossing_geometry():
    # Intruder 600 m east, 600 m north, flying west at 20 m/s; ownship north at 20 m/s:
    # they meet at (600, 0) at t = 30 s.
    rel = pair([0, 0, -300], [20, 0, 0], [600, 600, -300], [0, -20, 0])
    assert np.degrees(rel.bearing_rad) == pytest.approx(45)
    assert rel.v_x_mps == pytest.approx(20 * np.sqrt(2))  # closure along the line of sight
    assert rel.v_y_mps == pytest.approx(0, abs=1e-9)
    assert rel.tcpa_s == pytest.approx(30) and rel.dcpa_m == pytest.approx(0, abs=1e-6)
    assert rel.tau_range_s == pytest.approx(600 * np.sqrt(2) / (20 * np.sqrt(2)))


def test_vertical_only_conflict():
    # Directly below, 150 m, climbing toward the ownship at 5 m/s, no horizontal motion between them.
    rel = pair([0, 0, -300], [20, 0, 0], [0, 0, -150], [20, 0, -5])
    assert rel.d_h_m == pytest.approx(0) and rel.d_v_m == pytest.approx(150)
    assert rel.v_zc_mps == pytest.approx(5)
    assert rel.tau_vertical_s == pytest.approx(30)
    assert PAPER.level(rel) == RA  # inside DMOD, and |d_v| < ZTHR


def test_diverging_pair_does_not_alert():
    rel = pair([0, 0, -300], [-25, 0, 0], [1000, 0, -300], [25, 0, 0])
    assert rel.v_x_mps < 0 and np.isinf(rel.tau_range_s)
    assert PAPER.level(rel) == NONE
    assert detector("tcas2-sl4").level(rel) == NONE


def test_slow_close_pair_alerts_only_with_modified_tau():
    vol = Volume(tau_s=20.0, dmod_m=593.0, zthr_m=174.0)
    paper = Detector("p", "paper", vol, vol)
    tcas = Detector("t", "tcas2", vol, vol)
    rel = pair([0, 0, -300], [20, 0, 0], [620, 0, -300], [17, 0, 0])  # closing at 3 m/s
    assert rel.tau_range_s == pytest.approx(620 / 3)
    assert paper.level(rel) == NONE
    assert tcas.level(rel) == RA  # tau_mod = (593^2 - 620^2) / (620 * -3) = 17.6 s


def test_hmd_filter_blocks_ra_only():
    vol = Volume(tau_s=25.0, dmod_m=0.55 * NMI, zthr_m=600 * FT, hmd_m=1000.0)
    det = Detector("t", "tcas2", Volume(40, 0.75 * NMI, 850 * FT), vol)
    # Offset 1500 m laterally, fast closure: tau says RA, the miss distance says no.
    rel = pair([0, 0, -300], [100, 0, 0], [2000, 1500, -300], [-100, 0, 0])
    assert rel.hmd_m == pytest.approx(1500)
    assert det.level(rel) == TA


def read_csv(text: str) -> list[dict]:
    return list(csv.DictReader(io.StringIO(text)))


def test_daidalus_tcas2_example_predicts_ta_at_15_72_s_and_no_ra():
    f = DATA / "daa" / "daidalus-example-tcasii.daa"
    ta = run_cli("fisra", "detect", f, "--thresholds", "tcas2-sl5")
    assert ta.returncode == 0, ta.stderr
    row = read_csv(ta.stdout)[0]
    assert row["alert"] == "none"
    assert float(row["time_to_alert_s"]) == pytest.approx(15.72, abs=0.1)
    ra = run_cli("fisra", "detect", f, "--thresholds", "tcas2-sl5", "--alert-level", "RA")
    assert read_csv(ra.stdout)[0]["time_to_alert_s"] == ""  # no RA within the lookahead
    # The reason: the projected miss distance is beyond SL5's 3342 ft HMD filter.
    assert float(row["dcpa_m"]) / FT == pytest.approx(3692, rel=0.01)


def test_h1_matches_daidalus_tcpa_and_dcpa_at_every_step():
    res = run_cli("fisra", "detect", REFERENCE / "daidalus" / "H1.daa")
    assert res.returncode == 0, res.stderr
    ours = read_csv(res.stdout)
    lines = (REFERENCE / "daidalus" / "H1-DO_365B_no_SUM-alerting.csv").read_text().splitlines()
    header = [h.strip() for h in lines[0].split(",")]
    gold = [
        dict(zip(header, (c.strip() for c in line.split(",")), strict=False)) for line in lines[2:]
    ]
    by_time = {float(r["time_s"]): r for r in ours}
    checked = 0
    for g in gold:
        t = float(g["Time"])
        mine = by_time[t]
        tcpa, dcpa = float(g["Projected TCPA"]), float(g["Projected DCPA"]) * NMI
        if tcpa > 0:
            assert float(mine["tcpa_s"]) == pytest.approx(tcpa, abs=0.5), t
            assert float(mine["dcpa_m"]) == pytest.approx(dcpa, rel=0.02), t
            checked += 1
        assert float(mine["horizontal_m"]) == pytest.approx(
            float(g["Horizontal Separation"]) * NMI, rel=0.002
        )
    assert checked > 150


def test_daa_units_are_read_from_the_file(tmp_path):
    # The same head-on in metres and m/s (x East, y North, z Up) and in ft/knots.
    metric = tmp_path / "m.daa"
    metric.write_text("NAME sx sy sz vx vy vz time\n[none] [m] [m] [m] [m/s] [m/s] [m/s] [s]\n"
                      "own, 0, 0, 300, 0, 25, 0, 0\nint, 0, 1000, 300, 0, -25, 0, 0\n")  # fmt: skip
    imperial = tmp_path / "i.daa"
    imperial.write_text(f"NAME sx sy sz vx vy vz time\n[none] [ft] [ft] [ft] [knot] [knot] [fpm] [s]\n"
                        f"own, 0, 0, {300 / FT}, 0, {25 / KNOT}, 0, 0\n"
                        f"int, 0, {1000 / FT}, {300 / FT}, 0, {-25 / KNOT}, {0 / FPM}, 0\n")  # fmt: skip
    a, b = (read_csv(run_cli("fisra", "detect", p).stdout)[0] for p in (metric, imperial))
    for key in ("tcpa_s", "dcpa_m", "horizontal_m", "tau_range_s"):
        assert float(a[key]) == pytest.approx(float(b[key]), abs=1e-3), key
    assert float(a["tcpa_s"]) == pytest.approx(20)


def test_bad_daa_unit_is_one_line(tmp_path):
    bad = tmp_path / "bad.daa"
    bad.write_text(
        "NAME sx sy sz vx vy vz time\n[none] [furlong] [m] [m] [m/s] [m/s] [m/s] [s]\nown, 0,0,0,0,0,0,0\n"
    )
    res = run_cli("fisra", "detect", bad)
    assert res.returncode == 2 and "line 2: unknown unit [furlong]" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1
