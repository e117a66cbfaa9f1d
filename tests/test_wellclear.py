"""The well-clear layer (core.wellclear, issue 37): its closed-form time to a loss
of well clear against DAIDALUS and against a brute-force search, and the layer in
fast time: it keeps well clear where the RA alone does not, and hands over."""

import numpy as np
import pytest
from conftest import REFERENCE, ROOT

from fisra_companion.core import wellclear
from fisra_companion.core.detection import Detector, Volume
from fisra_companion.core.units import FT, KNOT, NMI
from fisra_companion.core.wellclear import WellClear, time_to_loss
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.fasttime.evaluate import fis_controller, run_scenarios
from fisra_companion.fis import load_fis
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.formats.scenario import load_scenario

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
    with_layer, ra_only = _fly(name, True), _fly(name, False)
    assert ra_only["lowc_equipped"]  # the RA alone gets inside 2000 ft and 250 ft
    assert not with_layer["lowc_equipped"] and not with_layer["nmac"]
    assert with_layer["min_slant_equipped_m"] > ra_only["min_slant_equipped_m"]


def test_escape_none_is_the_paper_logic_without_the_layer():
    sc = load_scenario(SCENARIOS / "paper-head-on.yaml")
    fis = load_fis(shipped_fis())
    runs = [run_scenarios([sc], fis_controller(fis, AvoidanceConfig(escape="none", well_clear=WellClear(enabled=e))))[0][0]
            for e in (True, False)]  # fmt: skip
    assert runs[0] == runs[1]
