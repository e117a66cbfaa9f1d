"""The well-clear layer (core.wellclear, issue 37): its closed-form time to a loss
of well clear against DAIDALUS and against a brute-force search, and the layer in
fast time: it keeps well clear where the RA alone does not, and hands over."""

import re

import numpy as np
import pytest
from conftest import REFERENCE, ROOT

from fisra_companion.core import wellclear
from fisra_companion.core.detection import Detector, Volume
from fisra_companion.core.dynamics import Command, Limits
from fisra_companion.core.units import FT, KNOT, NMI
from fisra_companion.core.wellclear import WellClear, time_to_loss
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.decision.state import ResolutionState
from fisra_companion.fasttime.evaluate import fis_controller, run_scenarios
from fisra_companion.fis import load_fis
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.formats.schema import FileFormatError
from fisra_companion.service.config import load_config

SCENARIOS = ROOT / "configs" / "scenarios"


def _gold():
    lines = (REFERENCE / "daidalus" / "H1-DO_365B_no_SUM-alerting.csv").read_text().splitlines()
    header = [h.strip() for h in lines[0].split(",")]
    return [
        dict(zip(header, (c.strip() for c in line.split(",")), strict=False)) for line in lines[2:]
    ]


def test_time_to_loss_matches_daidalus_dwc_on_h1():
    # DAIDALUS DO_365B_no_SUM, DWC Phase I corrective (det_2): WCV_TAUMOD with DTHR
    # 0.66 nmi, ZTHR 450 ft, TTHR 35 s, TCOA 0. The relative state of each step is
    # rebuilt from DAIDALUS's own range, closure, TCPA and HMD (co-altitude, level).
    checked = 0
    for g in _gold():
        r = float(g["Horizontal Separation"]) * NMI
        closure = float(g["Horizontal Closure Rate"]) * KNOT
        tcpa = float(g["Projected TCPA"])
        gold = g["Time to Volume of Alert(2)"]
        if tcpa <= 0 or not gold:
            continue
        speed2 = r * closure / tcpa  # tcpa = -s.v / |v|^2, with s.v = -r closure
        v = np.array([-closure, np.sqrt(max(speed2 - closure**2, 0.0)), 0.0])
        t = time_to_loss(np.zeros(3), np.zeros(3), np.array([r, 0.0, 0.0]), v, 0.66 * NMI,
                         450 * FT, 35.0)  # fmt: skip
        assert t == pytest.approx(float(gold), abs=0.05), g["Time"]
        checked += 1
    assert checked > 100


def test_time_to_loss_matches_a_brute_force_search():
    # The same volume searched on a 50 ms grid by the TCAS II detector's logic (modified
    # tau, HMD filter, TCOA 0), on random straight-line pairs.
    rng = np.random.default_rng(7)
    n = 1000
    own_pos = np.zeros((n, 3))
    own_vel = np.c_[rng.uniform(-30, 30, (n, 2)), rng.uniform(-3, 3, n)]
    int_pos = np.c_[rng.uniform(-2000, 2000, (n, 2)), rng.uniform(-100, 100, n)]
    int_vel = np.c_[rng.uniform(-60, 60, (n, 2)), rng.uniform(-5, 5, n)]
    d, z, tau = 2000 * FT, 250 * FT, 15.0
    vol = Volume(tau_s=tau, dmod_m=d, zthr_m=z, tcoa_s=0.0, hmd_m=d + 1e-6)
    search = Detector("dwc", "tcas2", vol, vol, lookahead_s=60.0)
    slow = search.time_to_violation(own_pos, own_vel, int_pos, int_vel, vol)
    fast = time_to_loss(own_pos, own_vel, int_pos, int_vel, d, z, tau)
    both = np.isfinite(slow)
    assert both.sum() > 40 and (~both).sum() > 40  # both kinds are tried
    np.testing.assert_allclose(fast[both], slow[both], atol=0.01)
    assert np.all((fast[~both] > 60.0) | np.isinf(fast[~both]))


def test_levels_preventive_before_corrective():
    # Head-on at 40 m/s closure, 100 m above: inside the preventive 450 ft, outside
    # the corrective 250 ft; level, so the vertical separation holds.
    wc = WellClear()
    args = np.zeros(3), np.array([20.0, 0, 0]), np.array([2000.0, 0, -100.0])
    assert wellclear.level(*args, np.array([-20.0, 0, 0]), wc) == wellclear.PREVENTIVE
    assert wellclear.level(args[0], args[1], np.array([2000.0, 0, -50.0]),
                           np.array([-20.0, 0, 0]), wc) == wellclear.CORRECTIVE  # fmt: skip
    far = np.array([20000.0, 0, -50.0])  # 500 s away: beyond the alerting time
    assert wellclear.level(args[0], args[1], far, np.array([-20.0, 0, 0]), wc) == wellclear.NONE
    # A hypothesis whose line counts only after its turn (80 s: the pair has passed,
    # 1200 m apart): the loss before it is fiction.
    t = time_to_loss(args[0], args[1], np.array([2000.0, 0, -50.0]), np.array([-20.0, 0, 0]),
                     wc.dthr_m, wc.zthr_m, wc.tthr_s, from_s=np.array([0.0, 80.0]))  # fmt: skip
    assert t[0] < 45 and np.isinf(t[1])


def _fly(name: str, enabled: bool):
    cfg = AvoidanceConfig(well_clear=WellClear(enabled=enabled))
    sc = load_scenario(SCENARIOS / f"{name}.yaml")
    (r,), _ = run_scenarios([sc], fis_controller(load_fis(shipped_fis()), cfg))
    return r


@pytest.mark.parametrize("name", ["adsb-head-on", "head-on", "crossing-90", "overtaking"])
def test_the_layer_keeps_well_clear_where_the_ra_alone_does_not(name):
    """On the cooperative overtake the UAVs part in height at once and pass 214 m
    apart vertically, 57 m across; until the layer judged an opening pair resolved
    only beyond DTHR (release 22), the fast one, 195 m past the slow one, was let go
    as opening, climbed back to its level and lost well clear 441 m ahead of it."""
    with_layer, ra_only = _fly(name, True), _fly(name, False)
    assert ra_only["lowc_equipped"]  # the RA alone gets inside 2000 ft and 250 ft
    assert not with_layer["lowc_equipped"] and not with_layer["nmac"]
    assert with_layer["min_slant_equipped_m"] > ra_only["min_slant_equipped_m"]
    # The depth of the pass into the volume, which the GA's shortfall charges.
    assert ra_only["well_clear_ratio_equipped"] < 1 <= with_layer["well_clear_ratio_equipped"]


def test_well_clear_ratio_is_the_least_of_max_h_v_over_the_flight():
    """``well_clear_ratio_equipped``: min over time of max(h / 2000 ft, v / 250 ft),
    recomputed here from the recorded positions, unmitigated and with the layer."""
    sc = load_scenario(SCENARIOS / "crossing-90.yaml")
    for factory in (None, fis_controller(load_fis(shipped_fis()), AvoidanceConfig())):
        (r,), (run,) = run_scenarios([sc], factory)
        s, end = run.states, round(sc.duration_s / run.batch.dt_s) + 1
        h = np.hypot(s.p_n[:end, 0, 0] - s.p_n[:end, 0, 1], s.p_e[:end, 0, 0] - s.p_e[:end, 0, 1])
        v = np.abs(s.p_d[:end, 0, 0] - s.p_d[:end, 0, 1])
        expected = np.maximum(h / (2000 * FT), v / (250 * FT)).min()
        assert r["well_clear_ratio_equipped"] == pytest.approx(expected, abs=1e-3)


def test_escape_none_is_the_paper_logic_without_the_layer():
    sc = load_scenario(SCENARIOS / "paper-head-on.yaml")
    fis = load_fis(shipped_fis())
    runs = [run_scenarios([sc], fis_controller(fis, AvoidanceConfig(escape="none", well_clear=WellClear(enabled=e))))[0][0]
            for e in (True, False)]  # fmt: skip
    assert runs[0] == runs[1]


def test_a_well_clear_resolution_starts_on_m_of_n_requests():
    """A request for one cycle (a corrective alert at its 55 s edge, flickering with the
    traffic's noise) starts nothing: on the held-out split it started a 3 s
    resolution 0.2 s after a clear of conflict (enc-00030). M of the last N do; an
    ownship already avoiding resolves at once."""
    st = ResolutionState(3, 0.1, 3.0, 1.0, 0.0)
    wc = WellClear()
    assert (wc.onset_m, wc.onset_n) == (3, 5)
    wanted = [[1, 1, 0], [0, 1, 0], [0, 1, 0], [1, 0, 0], [1, 0, 0], [0, 0, 0]]
    got = [st.onset("wc", np.array(w, bool), wc.onset_m, wc.onset_n).tolist() for w in wanted]
    # Row 0: 1, 0, 0, 1, 1 is three in the last five at the fifth cycle; row 1 three in a row.
    assert [g[0] for g in got] == [False, False, False, False, True, False]
    assert [g[1] for g in got] == [False, False, True, False, False, False]
    st.avoiding[2] = True
    assert st.onset("wc", np.array([False, False, True]), 3, 5).tolist() == [
        False,
        False,
        True,
    ]


def test_an_ra_just_after_a_clear_of_conflict_starts_on_two_detections():
    """One unresolved cycle 0.1 s after a clear of conflict started a 3 s RA (held-out
    split enc-00024): within REALERT_S of a clear, an RA starts on 2 of the last 2
    detections. A first RA starts on its first."""
    from fisra_companion.decision.avoidance import REALERT_S

    cfg = AvoidanceConfig()
    st = ResolutionState(2, 0.1, cfg.clear_s, 1.0, 0.0)
    assert np.isinf(st.since_clear()).all()
    desired = Command(np.zeros(2), np.zeros(2), np.full(2, 22.0))
    limits = Limits()

    def cycle(ra):
        m = np.where(st.since_clear() < REALERT_S, cfg.ra_onset_m, 1)
        started = st.onset("ra", np.array(ra), m, cfg.ra_onset_n)
        st.step(started, desired, desired, limits, started)
        return started.tolist()

    assert cycle([True, False]) == [True, False]  # a first RA: at once
    for _ in range(31):  # 3 s and a cycle without a threat: clear of conflict
        cycle([False, False])
    assert not st.avoiding[0] and 0.0 <= st.since_clear()[0] < 0.2
    assert cycle([True, True]) == [False, True]  # row 0 cleared just now: one is not enough
    assert cycle([True, True]) == [True, True]


@pytest.mark.parametrize(("text", "error"), [
    ("well_clear_onset_m: 6\n", "well_clear_onset_m: expected well_clear_onset_m (6) at most well_clear_onset_n (5)"),
    ("well_clear_onset_n: 17\n", "well_clear_onset_n: expected an integer <= 16, got 17"),
    ("well_clear_onset_m: 0\n", "well_clear_onset_m: expected an integer >= 1, got 0"),
])  # fmt: skip
def test_the_onset_keys_are_checked(tmp_path, text, error):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(text)
    with pytest.raises(FileFormatError, match=re.escape(f"{cfg}: {error}")):
        load_config(cfg)
    cfg.write_text("well_clear_onset_m: 2\nwell_clear_onset_n: 3\n")
    assert load_config(cfg).well_clear_config == WellClear(onset_m=2, onset_n=3)
