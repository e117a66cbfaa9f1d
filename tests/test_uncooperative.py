"""Traffic that does not avoid back (issue 16): ADS-B Out is not cooperation.

The logic predicts every intruder on its own velocity, backs the FIS up with the
vertical escape whatever sensor sees the threat, and ends an RA once the threat
is resolved rather than when the range exceeds DMOD."""

import csv

import numpy as np
import pytest
from conftest import SCENARIOS, run_cli

from fisra_companion.avoidance import resolved
from fisra_companion.core.detection import detector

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
