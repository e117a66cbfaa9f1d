"""The escapes: on the desired course unless the FIS's turn is clearly better, a sense
that is not a tie when the predictions differ, and full performance when time is short."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import CONFIGS, DATA, SCENARIOS, run_cli

from fisra_companion.core.dynamics import Limits
from fisra_companion.core.resolution import climb_speed
from fisra_companion.decision.escape import time_to_nmac
from fisra_companion.formats import trajectory

MANUAL = CONFIGS / "fis" / "manual.yaml"  # the paper's untrained file: no retrain moves it


def _fly(tmp_path, name: str, uav: str = "uav", config: str = "") -> tuple[dict, dict]:
    """``fisra eval`` of a test scenario (tests/data/scenarios), with the service config
    ``config`` (YAML text): its result and the trajectory of aircraft ``uav``."""
    path = DATA / "scenarios" / f"{name}.yaml"
    cfg = tmp_path / "config.yaml"
    cfg.write_text(config or "{}\n")
    p = run_cli("fisra", "eval", path, "--config", cfg, "--trajectories", tmp_path,
                "--json", tmp_path / "r.json")  # fmt: skip
    assert p.returncode == 0, p.stderr
    (r,) = json.loads((tmp_path / "r.json").read_text())["results"]
    return r, trajectory.read(tmp_path / f"{name}.csv")[uav]


def test_time_to_nmac_is_the_closure_to_the_cylinder_edge():
    own = np.zeros(3)
    assert time_to_nmac(own, np.zeros(3), np.array([652.4, 0, 0]), np.array([-50.0, 0, 0])) == 10.0
    assert time_to_nmac(own, np.zeros(3), np.array([100.0, 0, 0]), np.zeros(3)) == 0.0  # inside
    assert time_to_nmac(own, np.zeros(3), np.array([300.0, 0, 0]), np.array([5.0, 0, 0])) == np.inf


def test_a_radar_intruder_seen_late_is_escaped_at_full_performance(tmp_path):
    """test-01218 of the 5,000 set: seen 155 m away, 1.6 s before the NMAC. The FIS's
    turn and the smoothed climb left an NMAC (126 m slant, 96 m horizontally while
    the climb was still under 100 ft); banking to the limit at once avoids it."""
    r, uav = _fly(tmp_path, "radar-late-overtaker", "uav1")
    assert r["baseline"]["nmac"] and r["avoidable"] is None and not r["nmac"], r["min_slant_m"]
    first = uav["t_s"][np.argmax(uav["avoiding"] > 0)]
    soon = (uav["t_s"] >= first) & (uav["t_s"] <= first + 2.0)
    assert np.abs(uav["roll_deg"][soon]).max() > 40.0  # the bank limit is 45 deg
    assert first < 26.0  # alerted within a second of the first return (25.1 s)


def test_the_speed_of_the_fastest_climb_is_where_the_flight_path_limit_stops_binding():
    generic = Limits()  # 8 m/s climb, 15 deg, 35 m/s
    best = 8.0 / np.sin(np.radians(15.0))  # 30.9 m/s
    assert climb_speed(22.0, generic) == pytest.approx(best)
    assert climb_speed(33.0, generic) == 33.0  # never slower than flown
    assert climb_speed(22.0, Limits(v_max_mps=28.0)) == 28.0
    assert climb_speed(22.0, Limits(climb_max_mps=4.97)) == 22.0  # ArduPlane: the climb binds
    # Over the ground (wind): the same airspeed, raised by the frame's offset.
    ground = Limits(v_max_mps=35.0 + 7.0)
    assert climb_speed(22.0 + 7.0, ground, offset_mps=7.0) == pytest.approx(best + 7.0)


def test_the_urgent_escape_climbs_at_the_speed_of_its_fastest_climb(tmp_path):
    """Recorded enc-00190 of the held-out split: a calibration aircraft without ADS-B
    Out, seen late by the radar (56.5 s into the encounter). The urgent escape kept the
    cruise speed, 22 m/s, at which the generic model climbs at 22 sin 15 deg = 5.7
    m/s, not its 8: an NMAC at 39 m slant. At the speed of the fastest climb
    (8 / sin 15 deg = 30.9 m/s) it misses, as only the maximum-speed climbs and
    descents of ``fisra eval``'s avoidability grid did."""
    r, uav = _fly(tmp_path, "recorded-dark-late-climb")
    assert r["baseline"]["nmac"] and not r["nmac"], r["min_slant_m"]
    assert r["time_deciding_s"]["uav"]["urgent"] > 5.0, r["time_deciding_s"]
    urgent = uav["avoiding"] > 0
    # Well above the 22 m/s cruise, accelerating toward 30.9 m/s (release 22's file
    # starts the urgent escape from its own slower command and reaches 29.5 m/s).
    assert uav["airspeed_mps"][urgent].max() > 28.0, uav["airspeed_mps"][urgent].max()
    rate = np.diff(uav["alt_m"][urgent]) / np.diff(uav["t_s"][urgent])
    assert np.abs(rate).max() > 7.5, np.abs(rate).max()  # near the 8 m/s limit, not 5.7


def test_a_dark_intruder_just_above_is_escaped_below_it(tmp_path):
    """Recorded enc-00240: a calibration aircraft without ADS-B Out, 8 m above the UAV
    when the radar first sees it. The descent away from it predicts a miss 0.04 (7 m
    of ZTHR) larger than the climb through its height; taken as a tie, the tie-break
    chose the climb (an NMAC, 49 m slant)."""
    r, uav = _fly(tmp_path, "recorded-dark-just-above")
    assert r["baseline"]["nmac"] and not r["nmac"], r["min_slant_m"]
    avoiding = uav["avoiding"] > 0
    assert uav["alt_m"][avoiding].max() < 151.0  # never toward the intruder's height
    assert uav["alt_m"][avoiding].min() < 120.0  # it descended


def test_the_escape_keeps_the_desired_course_unless_the_turn_is_clearly_better(tmp_path):
    """Recorded enc-00135: a calibration aircraft head-on at 75 m/s, seen by ADS-B.
    The FIS's turn (120 deg away and back, with the escape's climb) added 9.2 % to the
    UAV's path. The escape now changes height on the desired course until the turn
    predicts a clearly larger miss. Since the well-clear hold judges the desired
    command level at its height (release 18), the layer's descent away from the
    climbing intruder holds to the pass, 142 m apart (106 m under it) for 2.1 %; it
    had been let go, and the RA climbed past it 129 m apart for 1.9 %. Flown with the
    escape first (``fis_first: false``): by default the FIS's own command flies here."""
    r, uav = _fly(tmp_path, "recorded-adsb-head-on", config="fis_first: false\n")
    assert r["baseline"]["nmac"] and not r["nmac"], r["min_slant_m"]
    avoiding = uav["avoiding"] > 0
    first = uav["t_s"][np.argmax(avoiding)]
    early = avoiding & (uav["t_s"] < first + 10.0)
    heading = np.unwrap(np.radians(uav["heading_deg"][early]))
    assert np.degrees(np.ptp(heading)) < 5.0  # the desired course, no turn yet
    assert np.abs(uav["alt_m"][avoiding] - 150.0).max() > 60.0  # the escape climbed or descended
    assert r["extra_path_pct"]["uav"] < 2.5, r["extra_path_pct"]


def test_fis_first_gives_a_held_escape_back_to_the_fis(tmp_path):
    """``fis_first: true`` (issue 36): an escape is held only until the FIS's own
    command is predicted to resolve again. On the library's 135-degree crossing,
    flown by the paper's ``manual.yaml`` (fixed: a retrain of the shipped file
    does not move it; release 20's resolves there by itself), the layer's
    FIS-first alone (``well_clear_fis_first``) holds one UAV's escape to clear of
    conflict (90 s); with the give-back most of that time is flown on the FIS's own
    command, and the pair still passes clear of the NMAC cylinder. The encounter is
    symmetric: which UAV holds its escape changed with the M-of-N onsets (uav2's
    90.3 s, then uav1's 89.5 s), so the test follows the one that does."""

    def fly(text: str) -> dict:
        cfg = tmp_path / "c.yaml"
        cfg.write_text(text)
        out = tmp_path / "r.json"
        p = run_cli("fisra", "eval", SCENARIOS / "crossing-135.yaml", "--fis", MANUAL,
                    "--config", cfg, "--json", out)  # fmt: skip
        assert p.returncode == 0, p.stderr
        (r,) = json.loads(out.read_text())["results"]
        assert not r["nmac"] and r["min_slant_m"] > 200.0, r["min_slant_m"]
        return r["time_deciding_s"]

    # As measured at release 21: the paper's eq. 32-33 (``fis_reference: state``).
    held = fly("fis_first: false\nwell_clear_fis_first: true\nfis_reference: state\n")
    given = fly("fis_first: true\nfis_reference: state\n")
    uav = max(held, key=lambda a: held[a]["escape"])
    held, given = held[uav], given[uav]
    assert held["escape"] > 60.0 and given["escape"] < 0.5 * held["escape"], (held, given)
    assert given["own"] > 2 * held["own"] and given["own"] > given["escape"], (held, given)


def test_the_fis_changes_are_offsets_from_the_desired_command_or_the_state():
    """``fis_reference`` (docs/errata.md): the FIS's W_h dpsi and W_v dh (eq. 32-33) are
    added to the desired course and height by default, to the ownship's own heading
    and height with ``state`` (the paper's, whose held output turns and climbs on).
    The same FIS outputs, so the two commands differ by exactly desired - own."""
    from fisra_companion.core.dynamics import Command, State
    from fisra_companion.decision.avoidance import Avoidance
    from fisra_companion.decision.config import AvoidanceConfig
    from fisra_companion.fis import load_fis

    fis = load_fis(CONFIGS / "fis" / "release21-wide.yaml")
    own = State.from_arrays(p_n=[0.0], p_e=[0.0], p_d=[-150.0], v_a=[22.0], psi=[0.3],
                            gamma=[0.0], phi=[0.0], phi_dot=[0.0])  # fmt: skip
    desired = Command(np.array([0.0]), np.array([180.0]), np.array([22.0]))
    intruder = np.array([[[900.0, 40.0, -150.0]]]), np.array([[[-30.0, 0.0, 0.0]]])
    out = {}
    for ref in ("desired", "state"):
        cfg = AvoidanceConfig(escape="none", smoothing_s=0.0, fis_reference=ref)
        d = Avoidance(fis, 1, cfg).decide(own, desired, np.zeros(1), Limits(), np.array([True]),
                                          *intruder, np.ones((1, 1), bool))  # fmt: skip
        assert d.avoiding[0] and d.decider[0] == 1, ref  # the FIS's own command
        out[ref] = d.command
    turn = out["desired"].psi_c - desired.psi_c
    climb = out["desired"].h_c - desired.h_c
    assert abs(turn[0]) > 1e-3 and abs(climb[0]) > 1.0  # the FIS moves both
    np.testing.assert_allclose(out["state"].psi_c - own.psi, turn, atol=1e-12)
    np.testing.assert_allclose(out["state"].h_c - own.h, climb, atol=1e-9)


def test_the_fis_keys_reach_fast_time_and_a_bad_reference_is_named(tmp_path):
    """``fis_first`` and ``fis_reference`` are service keys that ``fisra eval --config``
    and ``fisra train --config`` read as the service does; a bad value is a one-line
    error naming the key and the choices."""
    from fisra_companion.cli.common import from_config
    from fisra_companion.formats.schema import FileFormatError

    cfg = tmp_path / "c.yaml"
    cfg.write_text("fis_first: false\nfis_reference: state\n")
    got = from_config(str(cfg))
    assert (got["fis_first"], got["fis_reference"]) == (False, "state")
    default = from_config(None)
    assert (default["fis_first"], default["fis_reference"]) == (True, "desired")
    cfg.write_text("fis_reference: current\n")
    with pytest.raises(
        FileFormatError,
        match=r"fis_reference: expected one of \['desired', 'state'\], got 'current'",
    ):
        from_config(str(cfg))
    p = run_cli("fisra", "eval", SCENARIOS / "head-on.yaml", "--config", cfg)
    assert p.returncode != 0 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "fis_reference: expected one of" in p.stderr
