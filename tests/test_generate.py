"""``fisra generate``: its distributions match docs/generator.md (fixed seeds,
so each test is deterministic; the significance level only says how unlikely
a false failure would have been had the seed been drawn at random)."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest
import yaml
from conftest import SCENARIOS, run_cli
from scipy import stats

from fisra_companion.fasttime.evaluate import run_scenarios
from fisra_companion.formats.scenario import parse_scenario
from fisra_companion.formats.schema import Node
from fisra_companion.studies import generate

ALPHA = 0.001
N = 3000


@pytest.fixture(scope="module")
def docs():
    rng = np.random.default_rng(20261213)
    mix = generate.Mix(no_conflict=0.1, traffic="legacy")  # the geometry laws, UAVs only
    return [generate.encounter(f"t{k}", rng, mix) for k in range(N)]


@pytest.fixture(scope="module")
def mixed():
    rng = np.random.default_rng(20261215)
    return [generate.encounter(f"m{k}", rng) for k in range(N)]


def manned(aircraft: dict) -> bool:
    return "v_min_mps" in aircraft


def label(doc, part: int) -> str:
    return doc["description"].removeprefix("generated: ").split(", ")[part]


def heading_difference_deg(doc) -> float:
    h1, h2 = (a["start"]["heading_deg"] for a in doc["aircraft"][:2])
    return abs((h2 - h1 + 180) % 360 - 180)


def ks_uniform(values, lo: float, hi: float) -> float:
    return stats.kstest(values, stats.uniform(lo, hi - lo).cdf).pvalue


@pytest.mark.parametrize(("part", "names", "weights"), [
    (0, generate.CLASSES, generate.Mix.classes),
    (1, generate.EQUIPAGE, generate.Mix.equipage),
])  # fmt: skip
def test_class_and_equipage_frequencies(docs, part, names, weights):
    counts = Counter(label(d, part) for d in docs)
    observed = [counts[n] for n in names]
    assert sum(observed) == N
    p = np.array(weights) / sum(weights)
    if part == 0:  # no-conflict converging draws (10 %) go to the two-aircraft classes
        conv = p[-1]
        p = np.append(p[:-1] * (1 + conv * 0.1 / (1 - conv)), conv * 0.9)
    expected = p * N
    assert stats.chisquare(observed, expected).pvalue > ALPHA


def test_no_conflict_fraction(docs):
    k = sum(label(d, 2) == "no conflict" for d in docs)
    assert stats.binomtest(k, N, 0.1).pvalue > ALPHA


def test_time_to_cpa_speed_and_height_are_uniform(docs):
    # duration = time to CPA + 40 s, rounded to 0.1 s: KS on U(45, 70) up to the rounding.
    t_cpa = [d["duration_s"] - 40.0 for d in docs]
    assert ks_uniform(t_cpa, 45, 70) > ALPHA and min(t_cpa) >= 45 and max(t_cpa) <= 70.05
    speeds = [a["start"]["airspeed_mps"] for d in docs if label(d, 0) != "overtaking"
              for a in d["aircraft"]]  # fmt: skip
    assert ks_uniform(speeds, 18, 30) > ALPHA
    # uav1 of the two-aircraft classes flies level through its CPA height.
    heights = [d["aircraft"][0]["start"]["alt_m"] for d in docs if len(d["aircraft"]) == 2]
    assert ks_uniform(heights, 120, 280) > ALPHA


def test_relative_headings_by_class(docs):
    crossing = [heading_difference_deg(d) for d in docs if label(d, 0) == "crossing"]
    assert ks_uniform(crossing, 20, 160) > ALPHA
    head_on = [heading_difference_deg(d) for d in docs if label(d, 0) == "head-on"]
    assert min(head_on) >= 170 - 0.01
    assert ks_uniform(head_on, 170, 180) > ALPHA  # |180 +- U(0, 10)| folds onto U(170, 180)
    over = [d for d in docs if label(d, 0) == "overtaking"]
    assert max(heading_difference_deg(d) for d in over) <= 10 + 0.01
    n_conv = Counter(len(d["aircraft"]) for d in docs if label(d, 0) == "converging")
    assert set(n_conv) == {3, 4} and stats.binomtest(n_conv[3], n_conv.total()).pvalue > ALPHA


def test_overtaking_speed_ratio_is_drawn_uniform():
    """The drawing law, before the start-separation rule redraws slow overtakes
    (which leans the accepted ratios high: see the next test)."""
    rng = np.random.default_rng(5)
    over = [generate.geometry("o", rng, "overtaking", "cooperative", True) for _ in range(400)]
    # The faster flies 1.3-1.8 x the slower, capped at 34 m/s: test the ratio where
    # the cap cannot bite (slower <= 34 / 1.8), and the cap where it can.
    v = np.array([[a["start"]["airspeed_mps"] for a in d["aircraft"]] for d in over])
    uncapped = v[:, 0] <= 34 / 1.8
    ratio = v[uncapped, 1] / v[uncapped, 0]
    assert uncapped.sum() > 50 and v[:, 1].max() <= 34.0
    assert ks_uniform(ratio, 1.3, 1.8) > ALPHA


def test_every_pair_starts_apart(docs):
    """No encounter begins in, or seconds from, an NMAC. Without the rule a quarter
    of the overtakes start closer than 1000 ft, some inside the NMAC cylinder."""
    assert min(generate.min_start_separation(d) for d in docs) >= generate.MIN_START_M
    rng = np.random.default_rng(5)
    raw = [generate.geometry("o", rng, "overtaking", "cooperative", True) for _ in range(400)]
    assert sum(generate.min_start_separation(d) < generate.MIN_START_M for d in raw) > 40


def test_flown_miss_distances_match_the_drawn_ones():
    """Fly 300 two-aircraft encounters without avoidance: the horizontal miss is
    U(0, 120) m for conflicts and U(800, 1500) m otherwise, to within the lag
    of the inner loops (the construction is exact for the speed law only)."""
    rng = np.random.default_rng(7)
    mix = generate.Mix(classes=(1, 1, 1, 0, 0), no_conflict=0.3)  # level classes: miss_v stays put
    docs = [generate.encounter(f"f{k}", rng, mix) for k in range(300)]
    results, _ = run_scenarios([parse_scenario(Node(d, "<generated>")) for d in docs])
    miss = np.array([r["min_horizontal_m"] for r in results])
    conflict = np.array([label(d, 2) == "conflict" for d in docs])
    assert ks_uniform(miss[conflict], 0, 120) > ALPHA
    assert miss[conflict].max() < 140  # up to ~15 m of heading and speed loop lag
    assert ks_uniform(miss[~conflict], 800, 1500) > ALPHA
    vertical = np.array([r["min_vertical_m"] for r in results])
    # The vertical miss U(-25, 25) m holds for the whole flight of level encounters.
    assert ks_uniform(vertical[conflict], 0, 25) > ALPHA


def test_no_conflict_encounters_have_no_nmac_when_flown():
    rng = np.random.default_rng(11)
    docs = [generate.encounter(f"n{k}", rng, generate.Mix(no_conflict=1.0)) for k in range(200)]
    assert all(len(d["aircraft"]) == 2 for d in docs)
    results, _ = run_scenarios([parse_scenario(Node(d, "<generated>")) for d in docs])
    miss = np.array([r["min_horizontal_m"] for r in results])
    # Overtakes close slowly and lag their construction most (one of these flies 672 m);
    # none comes inside the RA's DMOD (593 m).
    assert not any(r["nmac"] for r in results) and miss.min() > 600


def test_same_seed_same_files_and_bad_mix_is_one_line(tmp_path):
    for name in ("a", "b"):
        res = run_cli("fisra", "generate", "--count", 5, "--seed", 3, "--out", tmp_path / name)
        assert res.returncode == 0, res.stderr
    a, b = (sorted((tmp_path / n).glob("*.yaml")) for n in ("a", "b"))
    assert [p.read_text() for p in a] == [p.read_text() for p in b] and len(a) == 5
    res = run_cli("fisra", "generate", "--count", 1, "--seed", 1, "--out", tmp_path / "c",
                  "--mix", "loop=1")  # fmt: skip
    assert res.returncode == 2 and "--mix: unknown class 'loop'" in res.stderr
    assert res.stderr.count("\n") == 1
    res = run_cli("fisra", "generate", "--count", 1, "--seed", 1, "--out", tmp_path / "c",
                  "--symmetric", "1.5")  # fmt: skip
    assert res.returncode == 2 and res.stderr.count("\n") == 1
    assert "--symmetric: expected a fraction in [0, 1], got 1.5" in res.stderr


def test_adsb_out_sets_the_broadcast_of_generated_traffic(tmp_path):
    """``--adsb-out F`` in mixed generated traffic: every aircraft broadcasts with
    p F. Only that draw's threshold moves, so the encounters are the default set's,
    aircraft for aircraft, but for ``adsb_out``."""
    sets = {}
    for name, extra in (("default", ()), ("all", ("--adsb-out", 1)), ("none", ("--adsb-out", 0))):
        res = run_cli("fisra", "generate", "--count", 30, "--seed", 4, "--out", tmp_path / name,
                      *extra)  # fmt: skip
        assert res.returncode == 0, res.stderr
        sets[name] = [yaml.safe_load(p.read_text()) for p in sorted((tmp_path / name).glob("*"))]
    out = {k: [a.get("adsb_out", True) for d in docs for a in d["aircraft"]]
           for k, docs in sets.items()}  # fmt: skip
    assert all(out["all"]) and not any(out["none"]) and 0 < sum(out["default"]) < len(out["all"])

    def strip(doc):
        return [{k: v for k, v in a.items() if k != "adsb_out"} for a in doc["aircraft"]]

    assert [strip(d) for d in sets["all"]] == [strip(d) for d in sets["default"]]
    res = run_cli("fisra", "generate", "--count", 1, "--seed", 1, "--out", tmp_path / "c",
                  "--traffic", "legacy", "--adsb-out", 1)  # fmt: skip
    assert res.returncode == 2 and res.stderr.count("\n") == 1
    assert "--adsb-out: only with --traffic mixed or --from-recordings" in res.stderr


def test_symmetric_conflicts_are_exact():
    """``--symmetric``: that fraction of the conflicts has no miss and equal speeds;
    head-ons are exactly opposite, converging aircraft evenly spaced at one height.
    Flown without avoidance, the level ones meet head to head."""
    rng = np.random.default_rng(13)
    docs = [generate.encounter(f"s{k}", rng, generate.Mix(symmetric=0.4)) for k in range(300)]
    sym = [d for d in docs if label(d, 2) == "symmetric conflict"]
    assert stats.binomtest(len(sym), len(docs), 0.4).pvalue > ALPHA
    for d in sym:
        speeds = {a["start"]["airspeed_mps"] for a in d["aircraft"] if not manned(a)}
        assert len(speeds) == 1 or label(d, 0) == "overtaking"
        if label(d, 0) == "head-on":
            assert heading_difference_deg(d) == pytest.approx(180, abs=1e-3)
        if label(d, 0) == "converging":
            headings = sorted(a["start"]["heading_deg"] for a in d["aircraft"])
            gaps = np.diff([*headings, headings[0] + 360])
            assert np.allclose(gaps, 360 / len(headings), atol=1e-2)
            assert len({a["start"]["alt_m"] for a in d["aircraft"]}) == 1
    # Level ones of UAVs alone: a manned-like intruder keeps its own speed, so it is
    # exact in its miss only, and flies it with more lag.
    level = [d for d in sym if label(d, 0) in ("head-on", "crossing")
             and not any(manned(a) for a in d["aircraft"])]  # fmt: skip
    results, _ = run_scenarios([parse_scenario(Node(d, "<generated>")) for d in level])
    assert len(level) > 30
    assert max(r["min_horizontal_m"] for r in results) < 5.0
    assert max(r["min_vertical_m"] for r in results) < 0.5


@pytest.mark.parametrize(("folder", "command"), [
    ("train", "--count 60 --seed 1 --symmetric 0.3 --stratified --prefix train"),
    ("validation", "--count 100 --seed 2 --prefix val"),
    ("train-alone-generated", "--count 8 --seed 16 --adsb-out 1 --prefix alone-gen"),
    ("train-mixed", "--count 120 --seed 13 --stratified --prefix mix ; "
                    "--count 40 --seed 14 --stratified --prefix mix-ap --aircraft arduplane"),
])  # fmt: skip
def test_shipped_sets_are_what_their_documented_commands_make(tmp_path, folder, command):
    """The generated sets (the recorded ones need recordings not in tests/data:
    docs/training.md has their commands); commands apart by " ; " write one folder."""
    shipped = SCENARIOS / folder
    for part in command.split(" ; "):
        res = run_cli("fisra", "generate", *part.split(), "--out", tmp_path)
        assert res.returncode == 0, res.stderr
    made = sorted(tmp_path.glob("*.yaml"))
    assert [p.name for p in made] == sorted(p.name for p in shipped.glob("*.yaml"))
    assert all(p.read_text() == (shipped / p.name).read_text() for p in made)


def test_mixed_traffic_draws_equipage_per_aircraft(mixed):
    """``traffic: mixed``: the UAV always avoids; each intruder avoids with p 0.2;
    every aircraft broadcasts ADS-B with p 0.7 and has one of three sensor sets;
    an intruder that does not avoid is manned-like with p 0.4."""
    w = generate.Traffic()
    uavs = [d["aircraft"][0] for d in mixed]
    others = [a for d in mixed for a in d["aircraft"][1:]]
    assert all(a.get("avoidance", True) for a in uavs) and not any(manned(a) for a in uavs)
    avoid = [a.get("avoidance", True) for a in others]
    assert stats.binomtest(sum(avoid), len(avoid), w.intruder_avoids).pvalue > ALPHA
    out = [a.get("adsb_out", True) for a in uavs + others]
    assert stats.binomtest(sum(out), len(out), w.adsb_out).pvalue > ALPHA
    # Independent axes: ADS-B Out is as likely for intruders that avoid as for the others.
    table = [[sum(a.get("adsb_out", True) == o and a.get("avoidance", True) == v for a in others)
              for o in (True, False)] for v in (True, False)]  # fmt: skip
    assert stats.chi2_contingency(table).pvalue > ALPHA
    sets = Counter(tuple(a["sensors"]) for a in uavs + others)
    observed = [sets[s] for s in generate.SENSOR_SETS]
    p = np.array(w.sensors) / sum(w.sensors)
    assert stats.chisquare(observed, p * sum(observed)).pvalue > ALPHA
    blind = [a for a in others if not a.get("avoidance", True)]
    k = sum(manned(a) for a in blind)
    assert stats.binomtest(k, len(blind), w.manned).pvalue > ALPHA


def test_manned_intruders_fly_fast_with_their_own_limits(mixed):
    w = generate.Traffic()
    fast = [(d, a) for d in mixed for a in d["aircraft"] if manned(a)]
    speeds = [a["start"]["airspeed_mps"] for d, a in fast if label(d, 0) != "vertical"]
    assert ks_uniform(speeds, *w.manned_mps) > ALPHA
    limits = dict(w.manned_limits)
    assert all(a["v_min_mps"] == limits["v_min_mps"] and a["v_max_mps"] == limits["v_max_mps"]
               for _, a in fast)  # fmt: skip
    # Descents keep their drawn rate (climbs are slowed near the ground: below).
    descents = [a["climb_max_mps"] for d, a in fast
                if label(d, 0) == "vertical" and a["start"]["alt_m"] > a["target"]["alt_m"]]  # fmt: skip
    assert len(descents) > 30 and ks_uniform(descents, *w.manned_climb_mps) > ALPHA
    # An overtaking manned intruder comes from behind the UAV, on its track.
    for d, a in fast:
        if label(d, 0) == "overtaking":
            uav = d["aircraft"][0]["start"]
            psi = np.radians(uav["heading_deg"])
            dn, de = a["start"]["north_m"] - uav["north_m"], a["start"]["east_m"] - uav["east_m"]
            assert dn * np.cos(psi) + de * np.sin(psi) < -generate.MIN_START_M


def test_mixed_traffic_stays_above_the_ground(mixed):
    """No aircraft starts or levels off below TRAFFIC_FLOOR_M, and the vertical
    encounters still climb or descend through the UAV's level (release 5 drew a
    manned intruder that descended through the UAV's 30 m floor toward -55 m)."""
    floor = generate.TRAFFIC_FLOOR_M
    heights = [min(a["start"]["alt_m"], a["target"]["alt_m"]) for d in mixed for a in d["aircraft"]]
    assert min(heights) >= floor - 0.01
    vertical = [d for d in mixed if label(d, 0) == "vertical" and label(d, 2) == "conflict"]
    for d in vertical:
        uav, other = d["aircraft"][:2]
        h0, h1 = other["start"]["alt_m"], other["target"]["alt_m"]
        assert min(h0, h1) < uav["start"]["alt_m"] < max(h0, h1)
    climbs = [d["aircraft"][1]["climb_max_mps"] for d in vertical]
    assert len(climbs) > 300 and max(climbs) > 4.5  # manned rates remain where there is room


def test_mixed_labels_parse_and_name_every_aircraft(mixed):
    for d in mixed[:300]:
        own, kinds = generate.parse_equipage(label(d, 1))
        assert list(own) == d["aircraft"][0]["sensors"]
        tokens = {generate.Equip(a.get("avoidance", True), a.get("adsb_out", True), ()).token
                  for a in d["aircraft"][1:]}  # fmt: skip
        assert set(kinds) == tokens


def test_stratified_sets_fill_every_cell_once_per_60():
    rng = np.random.default_rng(3)
    docs = [generate.encounter(f"c{k}", rng, cell=k) for k in range(120)]
    cells = Counter(
        (label(d, 0), tuple(d["aircraft"][0]["sensors"]),
         generate.Equip(d["aircraft"][1].get("avoidance", True),
                        d["aircraft"][1].get("adsb_out", True), ()).token)
        for d in docs
    )  # fmt: skip
    assert len(cells) == 60 and set(cells.values()) == {2}
