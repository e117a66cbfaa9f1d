"""Sensing, the CA controller and the fast-time evaluator (fisra eval, fisra paper)."""

import csv
import json

import numpy as np
import pytest
from conftest import CONFIGS, DATA, SCENARIOS, run_cli

from fisra_companion.core.dynamics import State
from fisra_companion.core.sensing import AdsbConfig, RadarConfig, frd_to_ned, ned_to_frd, radar_sees
from fisra_companion.core.units import DEG
from fisra_companion.decision.config import DECIDERS, AvoidanceConfig
from fisra_companion.fasttime.evaluate import fis_controller, run_scenarios
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.fis import load_fis
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.formats.trajectory import COLUMNS

MANUAL = CONFIGS / "fis" / "manual.yaml"
PAPER = SCENARIOS / "paper-head-on.yaml"


def evaluate(*args) -> list[dict]:
    res = run_cli("fisra", "eval", *args)
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout)["results"]


def test_body_frame_round_trip_and_nose():
    rng = np.random.default_rng(0)
    v = rng.normal(size=(50, 3))
    psi, th, ph = rng.uniform(-3, 3, 50), rng.uniform(-0.3, 0.3, 50), rng.uniform(-0.7, 0.7, 50)
    np.testing.assert_allclose(frd_to_ned(ned_to_frd(v, psi, th, ph), psi, th, ph), v, atol=1e-12)
    # Heading east, wings level: a target to the east is dead ahead.
    np.testing.assert_allclose(
        ned_to_frd(np.array([0.0, 100, 0]), np.pi / 2, 0.0, 0.0), [100, 0, 0], atol=1e-9
    )


def test_radar_field_of_view_and_range():
    cfg = RadarConfig()
    ahead = np.array([500.0, 0, 0])
    assert radar_sees(ahead, 0.0, 0.0, 0.0, cfg)
    assert not radar_sees(np.array([800.0, 0, 0]), 0.0, 0.0, 0.0, cfg)  # beyond 741 m
    az70 = np.array([np.cos(70 * DEG), np.sin(70 * DEG), 0]) * 400
    assert not radar_sees(az70, 0.0, 0.0, 0.0, cfg)  # outside +-60 deg azimuth
    above = np.array([300.0, 0, -300.0])  # 45 deg up
    assert not radar_sees(above, 0.0, 0.0, 0.0, cfg)
    # Pitched up 20 deg, the same target is 25 deg above the nose: inside +-30 deg.
    assert radar_sees(above, 0.0, 20 * DEG, 0.0, cfg)


def test_intruder_outside_radar_fov_is_seen_only_by_adsb():
    # Aircraft 0 heads north; aircraft 1 sits 400 m to its east (azimuth 90 deg).
    def state(p_e):
        return State.from_arrays(p_n=[[0.0, 0.0]], p_e=[[0.0, p_e]], p_d=-300.0, v_a=20.0,
                                 psi=[[0.0, np.pi]], gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip

    active = np.ones((1, 2), bool)
    for radar, adsb, expect in [(True, False, False), (False, True, True), (True, True, True)]:
        sensors = SimulatedSensors(np.full((1, 2), radar), np.full((1, 2), adsb), active, active,
                                   RadarConfig(), AdsbConfig(), seed=0)  # fmt: skip
        _, _, seen, _ = sensors.perceive(0.0, state(400.0))
        assert bool(seen[0, 0, 1]) is expect, (radar, adsb)
    # And straight ahead the radar alone sees it.
    sensors = SimulatedSensors(active, ~active, active, active, RadarConfig(), AdsbConfig(), seed=0)
    ahead = State.from_arrays(p_n=[[0.0, 400.0]], p_e=0.0, p_d=-300.0, v_a=20.0, psi=[[0.0, np.pi]],
                              gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip
    assert sensors.perceive(0.0, ahead)[2][0, 0, 1]


def test_tracks_coast_for_the_timeout_then_are_dropped():
    """A radar target that leaves the field of view is extrapolated for
    track_timeout_s, as the service's traffic table does; ADS-B that stops likewise."""
    active = np.ones((1, 2), bool)

    def state(p_n, p_e, v_n=-20.0):
        return State.from_arrays(p_n=[[0.0, p_n]], p_e=[[0.0, p_e]], p_d=-300.0, v_a=20.0,
                                 psi=[[0.0, np.pi if v_n < 0 else 0.0]], gamma=0.0, phi=0.0,
                                 phi_dot=0.0)  # fmt: skip

    radar = SimulatedSensors(active, ~active, active, active, RadarConfig(), AdsbConfig(), seed=0,
                             track_timeout_s=5.0)  # fmt: skip
    for t in (0.0, 0.1):  # dead ahead, coming south: two points give its velocity
        assert radar.perceive(t, state(400.0 - 20.0 * t, 0.0))[2][0, 0, 1]
    pos, _, seen, _ = radar.perceive(3.0, state(340.0, 600.0))  # now 60 deg+ off the nose
    assert seen[0, 0, 1]
    assert pos[0, 0, 1, :2] == pytest.approx([340.0, 0.0])  # where it would be by now
    assert not radar.perceive(5.5, state(290.0, 600.0))[2][0, 0, 1]  # 5.5 s unseen: dropped

    adsb = SimulatedSensors(~active, active, active, active, RadarConfig(), AdsbConfig(), seed=0,
                            track_timeout_s=5.0)  # fmt: skip
    assert adsb.perceive(0.0, state(400.0, 0.0))[2][0, 0, 1]  # the report of t = 0
    adsb.adsb = AdsbConfig(dropout=1.0)  # from now on every report is lost
    assert adsb.perceive(4.9, state(400.0, 0.0))[2][0, 0, 1]
    assert not adsb.perceive(5.2, state(400.0, 0.0))[2][0, 0, 1]


def test_adsb_reports_arrive_late_and_are_extrapolated():
    active = np.ones((1, 2), bool)
    cfg = AdsbConfig(period_s=1.0, latency_s=0.5)
    sensors = SimulatedSensors(~active, active, active, active, RadarConfig(), cfg, seed=0)
    s = State.from_arrays(
        p_n=[[0.0, 1000.0]], p_e=0.0, p_d=-300.0, v_a=20.0, psi=0.0, gamma=0.0, phi=0.0, phi_dot=0.0
    )
    assert not sensors.perceive(0.0, s)[2][0, 0, 1]  # the t=0 report has not arrived yet
    pos, _vel, seen, _ = sensors.perceive(0.6, s)  # 0.6 s old: extrapolated 12 m north
    assert seen[0, 0, 1] and pos[0, 0, 1, 0] == pytest.approx(1012.0)


def test_paper_encounter_collides_without_avoidance_and_manual_is_no_worse():
    none = evaluate(PAPER, "--no-avoidance")[0]
    assert none["collision"] and none["nmac"]
    manual = evaluate(PAPER, "--fis", MANUAL)[0]
    assert manual["min_slant_m"] >= none["min_slant_m"]
    assert manual["alerted"] == {"uav1": True, "uav2": True}
    assert all(v > 0 for v in manual["time_avoiding_s"].values())


def test_json_is_deterministic_byte_for_byte(tmp_path):
    files = [PAPER, SCENARIOS / "converging-3.yaml", SCENARIOS / "crossing-90.yaml"]
    outs = []
    for k in range(2):
        out = tmp_path / f"r{k}.json"
        assert run_cli("fisra", "eval", *files, "--fis", MANUAL, "--json", out).returncode == 0
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    keys = json.loads(outs[0])["results"][0].keys()
    for k in (
        "scenario",
        "min_horizontal_m",
        "min_vertical_m",
        "collision",
        "nmac",
        "alerted",
        "path_length_m",
    ):
        assert k in keys


def test_trajectories_csv_columns_and_rate(tmp_path):
    evaluate(PAPER, SCENARIOS / "converging-3.yaml", "--fis", MANUAL, "--trajectories", tmp_path)
    with open(tmp_path / "converging-3.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == COLUMNS
    t = sorted({float(r[0]) for r in rows[1:]})
    assert np.diff(t).max() <= 0.1 + 1e-9  # 10 Hz or faster
    assert {r[1] for r in rows[1:]} == {"uav1", "uav2", "uav3"}
    assert {r[-1] for r in rows[1:]} == {"0", "1"}  # somebody avoided


def test_batched_equals_alone():
    """Lock-step vectorisation across encounters does not change any encounter's result."""
    files = [PAPER, SCENARIOS / "converging-4.yaml", SCENARIOS / "noncoop-radar.yaml"]
    together = evaluate(*files, "--fis", MANUAL)
    for f, r in zip(files, together, strict=True):
        alone = evaluate(f, "--fis", MANUAL)[0]
        assert alone == r


def test_noncooperative_intruder_flies_straight():
    r = evaluate(SCENARIOS / "noncoop-radar.yaml", "--fis", MANUAL)[0]
    assert r["alerted"]["intruder"] is False and r["time_avoiding_s"]["intruder"] == 0
    assert r["alerted"]["uav1"] is True


def test_paper_command_writes_figures_and_table(tmp_path):
    res = run_cli("fisra", "paper", "--out", tmp_path)
    assert res.returncode == 0, res.stderr
    table = (tmp_path / "results.md").read_text()
    assert "no collision avoidance" in table and "manual FIS" in table
    assert (tmp_path / "fig5-7-8-trajectories-none.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "fig6-9-uav2-states-manual.png").exists()
    # The paper's result sets (fig. 5-9): without avoidance and with the untrained FIS
    # the UAVs collide; the shipped trained FIS, alone as the paper flies it, resolves.
    # Release 24's first retrain passed the training suite and met the head-on at 107.7 m.
    sets = json.loads((tmp_path / "results.json").read_text())
    assert sets["none"]["nmac"] and sets["manual"]["nmac"]
    assert not sets["trained"]["nmac"] and not sets["trained"]["collision"]


def test_nmac_between_blind_aircraft_is_counted_apart(tmp_path):
    """Two aircraft that neither avoid nor broadcast collide head-on; the equipped
    third flies 2 km away. ``nmac`` (every pair, SPEC §3) is true; the
    ``*_equipped`` keys, which the risk ratio and the GA use, see only the third's
    pairs."""
    blind = "avoidance: false, adsb_out: false, sensors: [radar]"
    path = tmp_path / "blind-pair.yaml"
    path.write_text(f"""format: fisra-scenario/1
name: blind-pair
duration_s: 120
aircraft:
  - {{id: a, start: {{north_m: 0, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 0}},
     target: {{north_m: 4000, east_m: 0, alt_m: 300}}, {blind}}}
  - {{id: b, start: {{north_m: 4000, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 180}},
     target: {{north_m: 0, east_m: 0, alt_m: 300}}, {blind}}}
  - {{id: own, start: {{north_m: 0, east_m: 2000, alt_m: 300, airspeed_mps: 25, heading_deg: 0}},
     target: {{north_m: 4000, east_m: 2000, alt_m: 300}}}}
""")
    r = evaluate(path, "--fis", MANUAL)[0]
    assert r["nmac"] and r["collision"] and r["min_slant_m"] < 30
    assert not r["nmac_equipped"] and not r["collision_equipped"]
    assert r["min_slant_equipped_m"] > 1900
    assert r["baseline"]["nmac"] and not r["baseline"]["nmac_equipped"]


def test_vertical_escape_saves_a_late_noncooperative_head_on(tmp_path):
    """The manual FIS alone turns too little against a blind intruder seen late;
    its vertical escape resolves the same encounter."""
    late = DATA / "noncoop-head-on-late.yaml"
    alone = evaluate(late, "--fis", MANUAL, "--escape", "none", "--trajectories", tmp_path / "a")
    escaped = evaluate(late, "--fis", MANUAL, "--trajectories", tmp_path / "e")
    assert alone[0]["nmac_equipped"] and not escaped[0]["nmac_equipped"]

    def height_change(folder) -> float:
        with open(tmp_path / folder / "noncoop-head-on-late.csv") as f:
            alt = [float(r["alt_m"]) for r in csv.DictReader(f) if r["id"] == "uav1"]
        return max(abs(a - alt[0]) for a in alt)

    assert height_change("e") > height_change("a") + 20  # it escaped vertically


def test_shipped_fis_resolves_every_library_encounter():
    """The shipped FIS is the product's default brain: whatever the GA's statistics,
    it must not leave an NMAC in any of the canonical library encounters. They are
    exact (one height, no miss, equal speeds), as random draws never are; a GA run
    trained without exact conflicts (``fisra generate --symmetric``) left four of
    them in an NMAC."""
    paths = sorted(SCENARIOS.glob("*.yaml"))
    out = json.loads(run_cli("fisra", "eval", *paths).stdout)["results"]
    assert len(out) == len(paths) >= 10
    assert [r["scenario"] for r in out if r["nmac_equipped"]] == []


ESCAPES_DECIDE = ("escape", "turn+escape", "urgent")


@pytest.mark.parametrize(
    ("cfg", "decides", "other_s"),
    [({}, ESCAPES_DECIDE, 5.0), ({"escape": "none"}, ("own",), 0.0),
     ({"logic": "vertical"}, ("own",), 0.0)],
)  # fmt: skip
def test_the_results_say_what_set_the_command(cfg, decides, other_s):
    """Every second an aircraft avoids is put down to one part of the logic
    (DECIDERS). The FIS alone and a baseline set it all themselves; the shipped logic
    resolves the paper's head-on by its vertical escape (docs/avoidance.md), all but
    at most ``other_s``. The FIS first (release 22) flies the FIS's own command until
    it is predicted to fall short: in this mirror-image head-on both UAVs' FISes climb
    alike (4.7 s of 28.1), and the escape's coordinated senses must part them."""
    sc = load_scenario(SCENARIOS / "paper-head-on.yaml")
    [r], _ = run_scenarios([sc], fis_controller(load_fis(shipped_fis()), AvoidanceConfig(**cfg)))
    assert set(r["time_deciding_s"]) == {"uav1", "uav2"}
    for a, parts in r["time_deciding_s"].items():
        assert set(parts) == set(DECIDERS)
        total = r["time_avoiding_s"][a]
        assert total > 10.0 and sum(parts.values()) == pytest.approx(total)
        assert total - other_s - 1e-6 <= sum(parts[d] for d in decides) <= total + 1e-6


def test_the_miss_at_the_closest_approach_is_the_least_slant_range():
    """Its two parts make the least slant range, with and without avoidance; the
    head-ons without it meet level, and with it pass over or under."""
    files = [PAPER, SCENARIOS / "crosswind-head-on.yaml", SCENARIOS / "converging-3.yaml"]
    results = evaluate(*files)
    for r in results:
        for run in (r, r["baseline"]):
            slant = np.hypot(run["cpa_horizontal_m"], run["cpa_vertical_m"])
            assert slant == pytest.approx(run["min_slant_equipped_m"], abs=2e-3)  # mm in the JSON
    for r in results[:2]:
        assert r["cpa_vertical_m"] > 100.0 and r["baseline"]["cpa_vertical_m"] < 1.0
