"""``fisra report``: the arithmetic against hand counts, the files, and eval on Dask."""

from __future__ import annotations

import json
import math

import pytest
from conftest import CONFIGS, run_cli

from fisra_companion.fasttime.evaluate import plan_chunks
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.studies import report

VAL = sorted((CONFIGS / "scenarios" / "validation").glob("*.yaml"))


def result(name, nmac, base_nmac, *, collision=False, base_collision=False, alerted=False,
           desc="generated: head-on, cooperative, conflict", avoid=(0.0, 0.0), extra=(0.0, 0.0),
           slant=10.0, base_slant=5.0, blind=False, base_lowc=False):  # fmt: skip
    """One result; ``blind``: its NMACs and collisions are between aircraft that
    do not avoid only (in the logic's run and the baseline alike)."""
    return {
        "scenario": name,
        "description": desc,
        "nmac": nmac,
        "collision": collision,
        "min_slant_m": slant,
        "nmac_equipped": nmac and not blind,
        "collision_equipped": collision and not blind,
        "min_slant_equipped_m": 500.0 if blind else slant,
        "alerted": {"uav1": alerted, "uav2": False},
        "time_avoiding_s": {"uav1": avoid[0], "uav2": avoid[1]},
        "extra_path_pct": {"uav1": extra[0], "uav2": extra[1]},
        "baseline": {
            "nmac": base_nmac,
            "collision": base_collision,
            "min_slant_m": base_slant,
            "nmac_equipped": base_nmac and not blind,
            "collision_equipped": base_collision and not blind,
            "min_slant_equipped_m": 500.0 if blind else base_slant,
            "lowc_equipped": base_lowc,
        },
    }


def test_wilson_matches_published_values():
    # Newcombe (1998), Table I: 0/10 -> [0, 0.2775]; 1/29 -> [0.0061, 0.1718];
    # 81/263 -> [0.2553, 0.3662].
    assert report.wilson(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert report.wilson(1, 29) == pytest.approx((0.0061, 0.1718), abs=1e-4)
    assert report.wilson(81, 263) == pytest.approx((0.2553, 0.3662), abs=1e-4)
    assert all(math.isnan(x) for x in report.wilson(0, 0))


def test_risk_ratio_and_rates_match_a_hand_counted_set():
    hc = "generated: crossing, noncooperative, no conflict"
    results = [
        result("a", nmac=False, base_nmac=True, avoid=(12.0, 0.0), extra=(4.0, 0.0)),
        result(
            "b",
            nmac=True,
            base_nmac=True,
            collision=True,
            base_collision=True,
            avoid=(8.0, 6.0),
            extra=(10.0, 2.0),
        ),
        result("c", nmac=False, base_nmac=True, base_collision=True),
        result("d", nmac=True, base_nmac=False, avoid=(3.0, 0.0), extra=(1.0, 0.0)),  # induced
        result("e", nmac=False, base_nmac=False, alerted=True, desc=hc, base_slant=900.0),
        result("f", nmac=False, base_nmac=False, desc=hc, base_slant=900.0),
        result("g", nmac=False, base_nmac=False, desc="hand-made", base_slant=400.0),  # 1312 ft
        # Two blind intruders collide, with and without the logic: not a conflict of its own.
        result("h", nmac=True, base_nmac=True, collision=True, base_collision=True, blind=True),
    ]
    s = report.summarise(results)
    # Conflicts a, b, c; NMACs with the logic b and d: 2 / 3.
    assert (s.conflicts, s.nmac, s.induced_nmac, s.nmac_blind) == (3, 2, 1, 1)
    assert s.nmac_unalerted == 2  # b and d: nobody alerted
    assert s.risk_ratio == pytest.approx(2 / 3)
    assert s.risk_ratio_ci == pytest.approx(report.wilson(2, 3))
    assert (s.collisions, s.collisions_without) == (1, 2) and s.collision_ratio == 0.5
    assert s.induced_rate == pytest.approx(1 / 8)
    # Non-conflicts: e and f (labelled) and g (unlabelled, 400 m >= 1000 ft); e alerted.
    assert (s.non_conflicts, s.false_alerts, s.alerts_losing_well_clear) == (3, 1, 0)
    # A non-conflict that passes 500 m away unmitigated loses well clear (610 m): its
    # alert is counted apart, as the layer's due.
    due = result("i", nmac=False, base_nmac=False, alerted=True, desc=hc, base_slant=500.0,
                 base_lowc=True)  # fmt: skip
    both = report.summarise([results[4], due])
    assert (both.non_conflicts, both.false_alerts, both.alerts_losing_well_clear) == (2, 2, 1)
    # Manoeuvring aircraft: a/uav1, b/uav1, b/uav2, d/uav1 -> extra 4, 10, 2, 1.
    assert sorted(s.extra_path_pct) == [1.0, 2.0, 4.0, 10.0]
    assert s.extra_path(50) == pytest.approx(3.0)
    per_class = report.breakdown(results, 0)
    assert list(per_class) == ["head-on", "crossing", "other"]
    assert per_class["head-on"].nmac == 2 and per_class["head-on"].conflicts == 3
    per_equipage = report.breakdown(results, 1)
    assert per_equipage["noncooperative"].non_conflicts == 2


def test_report_from_eval_files_with_dask_equal_to_in_process(tmp_path):
    files = [str(p) for p in VAL[:6]]
    # Two- and three-aircraft encounters fly in separate chunks, so Dask gets two tasks.
    assert len(plan_chunks([load_scenario(p) for p in files])) == 2
    for logic in ("none", "vertical"):
        res = run_cli(
            "fisra", "eval", *files, "--logic", logic, "--json", tmp_path / f"{logic}.json"
        )
        assert res.returncode == 0, res.stderr
    fis = tmp_path / "fis"
    fis.mkdir()
    local = run_cli("fisra", "eval", *files, "--json", fis / "local.json")
    assert local.returncode == 0, local.stderr
    dask = run_cli("fisra", "eval", *files, "--workers", 2, "--json", tmp_path / "dask.json")
    assert dask.returncode == 0, dask.stderr
    assert (tmp_path / "dask.json").read_text() == (fis / "local.json").read_text()

    res = run_cli("fisra", "report", tmp_path / "none.json", tmp_path / "vertical.json", fis,
                  "--out", tmp_path / "rep")  # fmt: skip
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "rep" / "report.md").read_text()
    doc = json.loads((fis / "local.json").read_text())
    s = report.summarise(doc["results"])
    row = next(line for line in md.splitlines() if line.startswith("| fis:trained.yaml |"))
    assert f"| {s.nmac} / {s.conflicts} |" in row
    rows = [line.split(" | ")[0] for line in md.splitlines() if line.startswith("| ")]
    assert rows[1:4] == ["| none", "| vertical", "| fis:trained.yaml"]
    assert "<table>" in (tmp_path / "rep" / "report.html").read_text()
    for png in ("miss-distance-cdf.png", "risk-ratio-by-class.png"):
        assert (tmp_path / "rep" / png).stat().st_size > 10_000


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("{not json", "not JSON"),
        ('{"results": []}', "logic: expected the logic's label"),
        ('{"logic": "x", "results": [{"scenario": "a"}]}', "results[0]: missing ["),
    ],
)
def test_bad_input_is_one_line(tmp_path, content, message):
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    res = run_cli("fisra", "report", bad, "--out", tmp_path / "rep")
    assert res.returncode == 2
    assert res.stderr.count("\n") == 1 and message in res.stderr and str(bad) in res.stderr


def test_shards_of_one_logic_join_but_may_not_overlap(tmp_path):
    doc = {"logic": "x", "results": [result("a", True, True)]}
    for name in ("1.json", "2.json"):
        (tmp_path / name).write_text(json.dumps(doc))
    res = run_cli("fisra", "report", tmp_path, "--out", tmp_path / "rep")
    assert (
        res.returncode == 2 and "scenario 'a' of logic 'x' is already in another file" in res.stderr
    )
    doc["results"] = [result("b", False, True)]
    (tmp_path / "2.json").write_text(json.dumps(doc))
    assert run_cli("fisra", "report", tmp_path, "--out", tmp_path / "rep").returncode == 0
    assert (
        "| x | 2 | 1 / 2 | 0.500 [0.095, 0.905] | 1 |"
        in (tmp_path / "rep" / "report.md").read_text()
    )


def test_the_report_shows_what_decided_and_n_a_for_older_files():
    a, b = result("a", False, True, avoid=(10.0, 0.0)), result("b", False, True, avoid=(30.0, 0.0))
    a["time_deciding_s"] = {"uav1": {"own": 10.0, "turn+escape": 0.0, "escape": 0.0, "urgent": 0.0}}
    b["time_deciding_s"] = {"uav1": {"own": 0.0, "turn+escape": 0.0, "escape": 27.0, "urgent": 3.0}}
    s = report.summarise([a, b])
    assert s.deciding_s == (10.0, 0.0, 27.0, 3.0)
    assert s.decider_shares == pytest.approx((0.25, 0.0, 0.675, 0.075))
    head, rows = report.summary_table({"fis": [a, b], "old": [result("c", False, True)]})
    column = head.index("what decides (own / turn+escape / escape / urgent)")
    assert rows[0][column] == "25 / 0 / 68 / 8 %" and rows[1][column] == "n/a"


def test_the_miss_at_the_closest_approach_over_the_resolutions():
    """Median and 5th percentile of the misses of the encounters in which an aircraft
    avoided, all and by what shows the intruders; unalerted encounters do not count."""
    results = []
    for i, (h, v, alerted) in enumerate([(10.0, 100.0, True), (30.0, 50.0, True),
                                         (20.0, 80.0, True), (0.0, 0.0, False)]):  # fmt: skip
        r = result(
            f"r{i}",
            False,
            True,
            alerted=alerted,
            desc="generated: head-on, adsb vs adsb-out, conflict",
        )
        r["cpa_horizontal_m"], r["cpa_vertical_m"] = h, v
        results.append(r)
    s = report.summarise(results)
    assert (s.resolutions, s.cpa_horizontal_m, s.cpa_vertical_m) == (
        3,
        (10.0, 30.0, 20.0),
        (100.0, 50.0, 80.0),
    )
    head, rows = report.resolution_table({"fis": results})
    assert [r[1] for r in rows] == ["all", "ADS-B, no intruder avoids"]
    h, v = head.index("miss at CPA, horizontal: median / p5"), head.index("vertical: median / p5")
    assert rows[0][2] == "3" and rows[0][h] == "20 m / 11 m" and rows[0][v] == "80 m / 53 m"
    # A file of a version that did not record the misses: its resolutions count, n/a.
    old = result("old", False, True, alerted=True)
    _, rows = report.resolution_table({"old": [old]})
    assert rows[0][2] == "1" and rows[0][h] == rows[0][v] == "n/a"


def test_a_report_into_the_same_folder_leaves_no_figures_of_the_last_one(tmp_path):
    """The encounter figures go to ``encounters/<k>/``, k the logic's index: a
    numbered folder an earlier report wrote, which this one does not, is removed,
    and nothing else in ``out`` is touched."""
    png = tmp_path / "plots" / "enc-1.png"
    png.parent.mkdir()
    png.write_bytes(b"\x89PNG")
    out = tmp_path / "out"
    for stale in ("encounters/3", "encounters/0"):
        (out / stale).mkdir(parents=True)
        (out / stale / "old.png").write_bytes(b"x")
    (out / "encounters" / "notes").mkdir()
    copied = report._copy_encounters({"none": [], "fis:trained.yaml": [png]}, out)
    assert copied == {"fis:trained.yaml": [out / "encounters" / "1" / "enc-1.png"]}
    assert sorted(p.name for p in (out / "encounters").iterdir()) == ["1", "notes"]
