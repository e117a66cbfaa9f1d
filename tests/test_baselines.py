"""Baseline logics (vertical, perpendicular, geometric) through the same sensing,
detection and dynamics: each resolves its canonical case."""

import json

import pytest
from conftest import SCENARIOS, run_cli


def evaluate(*args) -> list[dict]:
    res = run_cli("fisra", "eval", *args)
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout)


@pytest.mark.parametrize(
    ("logic", "scenario"),
    [
        ("vertical", "paper-head-on"),
        ("perpendicular", "paper-head-on"),
        ("geometric", "crossing-90"),
    ],
)
def test_each_baseline_resolves_its_canonical_case(logic, scenario):
    none = evaluate(SCENARIOS / f"{scenario}.yaml", "--logic", "none")["results"][0]
    out = evaluate(SCENARIOS / f"{scenario}.yaml", "--logic", logic)
    r = out["results"][0]
    assert out["logic"] == logic
    assert none["nmac"] and not r["nmac"], (logic, r["min_slant_m"])
    assert all(r["alerted"].values())


def test_vertical_moves_only_vertically_and_perpendicular_only_horizontally(tmp_path):
    for logic in ("vertical", "perpendicular"):
        evaluate(
            SCENARIOS / "paper-head-on.yaml", "--logic", logic, "--trajectories", tmp_path / logic
        )
    from fisra_companion.formats import trajectory

    v = trajectory.read(tmp_path / "vertical" / "paper-head-on.csv")
    p = trajectory.read(tmp_path / "perpendicular" / "paper-head-on.csv")
    for ident in ("uav1", "uav2"):
        assert abs(v[ident]["east_m"]).max() < 1.0 and abs(v[ident]["alt_m"] - 300).max() > 30
        assert abs(p[ident]["alt_m"] - 300).max() < 1.0 and abs(p[ident]["east_m"]).max() > 100
    # The two aircraft took opposite vertical senses (coordination).
    assert (v["uav1"]["alt_m"].max() - 300) * (v["uav2"]["alt_m"].max() - 300) < 100


def test_logic_none_equals_no_avoidance():
    a = evaluate(SCENARIOS / "crossing-45.yaml", "--logic", "none")
    b = evaluate(SCENARIOS / "crossing-45.yaml", "--no-avoidance")
    assert a == b


def test_sense_tie_break_survives_height_error_only_with_its_margin():
    """Two nearly co-altitude aircraft, each measuring the other's height with a
    metre-scale error (as the SITL's radar tracks do): with the escape's margin the
    tie-break gives them opposite senses every time; the exact rule often gives both
    the same one."""
    import numpy as np

    from fisra_companion.core.baselines import coordinated_sense
    from fisra_companion.decision.escape import ESCAPE_TIE_M

    rng = np.random.default_rng(0)
    n = 2000
    a = np.column_stack([rng.uniform(-2000, 2000, (n, 2)), np.full(n, -300.0)])  # NED
    b = np.column_stack([rng.uniform(-2000, 2000, (n, 2)), -300.0 + rng.uniform(-1, 1, n)])
    seen_by_a, seen_by_b = b.copy(), a.copy()
    seen_by_a[:, 2] += rng.normal(0, 2, n)
    seen_by_b[:, 2] += rng.normal(0, 2, n)
    margin = coordinated_sense(a, seen_by_a, ESCAPE_TIE_M) + coordinated_sense(
        b, seen_by_b, ESCAPE_TIE_M
    )
    exact = coordinated_sense(a, seen_by_a) + coordinated_sense(b, seen_by_b)
    assert (margin == 0).all()
    assert (exact != 0).mean() > 0.2


def test_a_descent_is_not_credited_with_separation_below_the_floor():
    """An intruder 100 m above, 600 m ahead, descending at 4.8 m/s, overtaken at 20
    m/s: an endless descent keeps pace with it, so without a floor the sense is
    descend. 100 m above a 30 m floor the descent stops there and the intruder comes
    down onto it; climbing through its level while still 600 m apart is better."""
    import numpy as np

    from fisra_companion.core.baselines import vertical_command, vertical_sense
    from fisra_companion.core.detection import detector
    from fisra_companion.core.dynamics import Command

    ra = detector("paper").ra
    own, h = np.zeros(3), 130.0
    desired = Command(np.array(0.0), np.array(h), np.array(20.0))
    int_pos, int_vel = np.array([600.0, 0.0, -100.0]), np.array([0.0, 0.0, 4.8])
    args = (own, h, int_pos, int_vel, 5.0, desired, 0.3, ra.dmod_m, ra.zthr_m)
    assert vertical_sense(*args) == -1.0
    assert vertical_sense(*args, floor_m=30.0) == 1.0
    assert vertical_command(desired, h, -1.0, 30.0).h_c == 30.0


def test_geometric_predicts_the_perceived_pairs_only_and_picks_as_the_full_grid_does():
    """``baselines.geometric`` predicts only the pairs it perceives; its choice must be
    the one the whole (M, C, K) grid gives with the unseen slots masked, including an
    ownship that perceives nothing (no change: the smallest manoeuvre wins the tie)."""
    import numpy as np

    from fisra_companion.core import baselines
    from fisra_companion.core.angles import wrap_pi
    from fisra_companion.core.dynamics import Command
    from fisra_companion.core.resolution import command_miss

    rng = np.random.default_rng(5)
    m, k = 7, 4
    own_pos = rng.uniform(-500, 500, (m, 3)) * [1, 1, 0.1] + [0, 0, -300]
    int_pos = own_pos[:, None] + rng.uniform(-1500, 1500, (m, k, 3)) * [1, 1, 0.05]
    int_vel = rng.uniform(-30, 30, (m, k, 3)) * [1, 1, 0.1]
    psi_d, own_h, own_v = rng.uniform(-np.pi, np.pi, m), -own_pos[:, 2], rng.uniform(18, 30, m)
    seen = rng.random((m, k)) < 0.5
    seen[0] = False
    climb = rng.uniform(2, 5, m)
    args = (900.0, 170.0)  # DMOD, ZTHR [m]
    got = baselines.geometric(own_pos, psi_d, own_h, own_v, int_pos, int_vel, seen, climb, 0.3,
                              *args, floor_m=100.0, offset_mps=1.5)  # fmt: skip
    dpsi, dh = (g.ravel() for g in np.meshgrid(np.radians(baselines.HEADINGS_DEG),
                                              baselines.HEIGHTS_M, indexing="ij"))  # fmt: skip
    psi, h = wrap_pi(psi_d[:, None] + dpsi), np.maximum(own_h[:, None] + dh, 100.0)
    cand = Command(
        psi[..., None], h[..., None], np.broadcast_to(own_v[:, None, None], h[..., None].shape)
    )
    miss = command_miss(own_pos[:, None, None], own_h[:, None, None], cand, int_pos[:, None],
                        int_vel[:, None], 0.3, climb[:, None, None], *args, 1.5)  # fmt: skip
    worst = np.where(seen[:, None], miss, np.inf).min(-1)
    best = np.argmax(np.minimum(worst, 1.5) - 1e-3 * (np.abs(dpsi) / np.pi + np.abs(dh) / 100), -1)
    rows = np.arange(m)
    np.testing.assert_array_equal(got.psi_c, psi[rows, best])
    np.testing.assert_array_equal(got.h_c, h[rows, best])
    assert got.psi_c[0] == psi_d[0] and got.h_c[0] == own_h[0]
    assert len(set(best[1:].tolist())) > 1  # the draw exercises more than one choice
