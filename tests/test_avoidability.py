"""What was avoidable: a grid of constant manoeuvres from the first detection."""

from __future__ import annotations

import json

import numpy as np
from conftest import SCENARIOS, run_cli

from fisra_companion.core.sensing import RadarConfig
from fisra_companion.fasttime import simulate
from fisra_companion.fasttime.avoidability import Grid, avoidability
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.studies import report

RADAR_HEAD_ON = SCENARIOS / "paper-head-on.yaml"  # two radar UAVs, nose to nose at 20 m/s each


def _baseline(name):
    return simulate.run(simulate.pack([load_scenario(SCENARIOS / name)]))


def test_a_head_on_seen_at_the_radar_range_is_avoidable():
    run = _baseline("paper-head-on.yaml")
    (r,) = avoidability(run, RadarConfig(), 0.1, 30.0)
    assert r["avoidable"]
    # Seen at 741 m of range, closing at 40 m/s: about 18.5 s before the collision.
    sep = np.hypot(*(getattr(run.states, f)[:, 0, 0] - getattr(run.states, f)[:, 0, 1]
                     for f in ("p_n", "p_e")))  # fmt: skip
    k = round(r["first_detected_s"] / run.batch.dt_s)
    assert 700 < sep[k] <= RadarConfig().range_m + 1e-6
    assert sep[k - 2] > RadarConfig().range_m  # one decision earlier it was out of range


def test_never_detected_before_the_nmac_is_unavoidable_with_this_sensor():
    run = _baseline("paper-head-on.yaml")
    (r,) = avoidability(run, RadarConfig(range_m=20.0), 0.1, 30.0)
    assert r == {"first_detected_s": None, "avoidable": False}


def test_the_grid_is_what_avoids():
    """Holding course into an exact head-on is no escape: with that grid alone it is
    unavoidable, with the full grid it is not."""
    run = _baseline("paper-head-on.yaml")
    hold = Grid(turns_rad=(0.0,), climbs_m=(0.0,), speeds=("hold",))
    assert not avoidability(run, RadarConfig(), 0.1, 30.0, grid=hold)[0]["avoidable"]
    # Seen late (200 m, under 2 s before the NMAC at the 30 m/s they close at by then),
    # even the full grid cannot.
    (late,) = avoidability(run, RadarConfig(range_m=200.0), 0.1, 30.0)
    assert late["first_detected_s"] is not None and not late["avoidable"]


def test_the_judged_aircraft_is_the_one_named():
    """An NMAC is judged for an aircraft in it: the evaluator names the first that
    avoids among them, so a UAV is not credited with what two intruders met."""
    run = _baseline("paper-head-on.yaml")
    (by_uav2,) = avoidability(run, RadarConfig(), 0.1, 30.0, owners=[1])
    assert by_uav2 == avoidability(run, RadarConfig(), 0.1, 30.0)[0]  # symmetric head-on
    (nobody,) = avoidability(run, RadarConfig(), 0.1, 30.0, owners=[-1])
    assert nobody["avoidable"] is False


def test_adsb_shows_the_intruder_at_once():
    run = _baseline("adsb-head-on.yaml")
    (r,) = avoidability(run, RadarConfig(range_m=1.0), 0.1, 30.0)
    assert r["first_detected_s"] == 0.0 and r["avoidable"]


def test_eval_and_report_count_avoidable_and_unavoidable_and_lowc(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    for logic in ("none", "vertical"):
        p = run_cli("fisra", "eval", RADAR_HEAD_ON, SCENARIOS / "adsb-head-on.yaml",
                    "--logic", logic, "--json", runs / f"{logic}.json")  # fmt: skip
        assert p.returncode == 0, p.stderr
    results = json.loads((runs / "none.json").read_text())["results"]
    assert all(r["avoidable"] and r["baseline"]["lowc_equipped"] for r in results)
    assert [r["nmac_aircraft"] for r in results] == [["uav1", "uav2"], ["uav1", "intruder"]]
    s = report.summarise(results)
    assert (s.nmac, s.nmac_avoidable, s.nmac_unavoidable) == (2, 2, 0)
    assert s.lowc == s.lowc_without == 2 and s.lowc_ratio == 1.0
    p = run_cli("fisra", "report", runs, "--out", tmp_path / "rep")
    assert p.returncode == 0, p.stderr
    md = (tmp_path / "rep" / "report.md").read_text()
    assert "NMAC lost but avoidable" in md and "LoWC ratio" in md
