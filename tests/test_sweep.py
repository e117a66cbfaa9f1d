"""``fisra sweep``: cells equal ``fisra eval`` with that radar; shared work is shared."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import run_cli

from fisra_companion.core.dynamics import State
from fisra_companion.core.sensing import AdsbConfig, RadarConfig
from fisra_companion.fasttime import evaluate
from fisra_companion.fasttime.perception import SimulatedSensors
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.studies import sweep
from fisra_companion.studies.generate import Mix, generate


@pytest.fixture(scope="module")
def encounters(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep-set")
    generate(40, 11, out, mix=Mix(no_conflict=0.1))
    return sorted(out.glob("*.yaml"))


def test_a_cell_is_fisra_eval_with_that_radar(encounters):
    scenarios = [load_scenario(p) for p in encounters]
    logic = evaluate.resolve_logic("vertical", None)
    # Two fields of view at each range: they fly together, each encounter with its own.
    cells = sweep.grid(ranges=(300.0, 741.0), azimuths=(60.0, 110.0), elevations=(30.0,))
    results = sweep.sweep(scenarios, [logic], cells)
    assert any(not sweep.radar_matters(s) for s in scenarios)  # some fly once for all cells
    # Every cell: two-aircraft encounters fly range by range here (one elevation), both
    # fields of view of a range in one batch, and a cell may reuse a flight of either
    # radar of an earlier batch; the three- and four-aircraft ones fly all four cells
    # in one batch.
    for cell in cells:
        alone = evaluate.evaluate(scenarios, evaluate.Logic("vertical", label="vertical",
                                                            radar=cell.radar()))  # fmt: skip
        got = results[("vertical", cell)]
        for a, b in zip(alone, got, strict=True):
            assert {k: a[k] for k in b} == b
    table = {r.cell: r.radar_needed for r in sweep.rows(results)}
    short, spec = table[cells[0]], table[cells[1]]
    assert short.conflicts == spec.conflicts > 0
    assert short.nmac > spec.nmac  # a 300 m radar loses more than the SPEC's 741 m


def test_a_flight_is_reused_by_the_radar_it_was_flown_with(encounters):
    """Two radars fly one batch; a third radar like the second must reuse the second's
    flight, judged along it with the second radar, not the first (release 9 judged
    every flight of a batch with its first flight's radar)."""
    logic = evaluate.resolve_logic("vertical", None)
    short, wide = sweep.Cell(300.0, 60.0, 30.0).radar(), sweep.Cell(741.0, 110.0, 30.0).radar()
    for sc in (load_scenario(p) for p in encounters):
        a, b = (g[sc.name] for g in sweep._fly([(short, [sc]), (wide, [sc])], logic, 0))
        assert a.views is b.views  # one batch
        if a.views.differs(short, wide)[a.index]:
            break
    else:
        pytest.fail("no encounter in which the two radars see differently")
    assert sweep._reuse({sc.name: [a, b]}, wide)[sc.name] is b
    assert sweep._reuse({sc.name: [a]}, wide)[sc.name] is None


def test_views_tell_radars_apart_by_what_their_view_decides(encounters):
    """Two radars alike along a flight differ once a stale track's prediction lies in
    one's view and not the other's: ``radar_track_kept`` keeps it in one, drops it in
    the other, so the flights would part (the true positions alone miss this)."""
    logic = evaluate.resolve_logic("vertical", None)
    narrow, wide = sweep.Cell(300.0, 60.0, 30.0).radar(), sweep.Cell(300.0, 110.0, 30.0).radar()
    for sc in (load_scenario(p) for p in encounters):
        (a,) = (g[sc.name] for g in sweep._fly([(narrow, [sc])], logic, 0, [narrow, wide]))
        if sweep.radar_matters(sc) and not a.views.differs(narrow, wide)[a.index]:
            break
    else:
        pytest.fail("no encounter that the two radars see alike")
    views = a.views
    # A prediction 200 m off, 90 deg to the right: inside ±110°, outside ±60°.
    stale = sweep.Views(views.cuts, views.occurs.copy())
    stale.occurs[a.index, sweep._bins(views.cuts, 200.0, np.radians(90.0), 0.0)] = True
    assert stale.differs(narrow, wide)[a.index]
    assert not stale.differs(narrow, narrow).any()
    with pytest.raises(ValueError, match=r"range_m = 741\.0 is not among"):
        views.differs(narrow, sweep.Cell(741.0, 60.0, 30.0).radar())


def test_sensors_record_where_the_view_decides_on_a_stale_track():
    """The stale track's prediction, where ``radar_track_kept`` asks the view about it,
    is what ``Views`` needs besides the true positions."""
    active = np.ones((1, 2), bool)

    def state(p_n, p_e):
        return State.from_arrays(p_n=[[0.0, p_n]], p_e=[[0.0, p_e]], p_d=-300.0, v_a=20.0,
                                 psi=[[0.0, np.pi]], gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip

    radar = SimulatedSensors(active, ~active, active, active, RadarConfig(), AdsbConfig(), seed=0,
                             track_timeout_s=5.0, observers=np.array([[True, False]]))  # fmt: skip
    radar.stale_views = []
    for t in (0.0, 0.1):  # dead ahead, coming south at 20 m/s: a moving track
        radar.perceive(t, state(400.0 - 20.0 * t, 0.0))
    radar.perceive(3.0, state(340.0, 600.0))  # out of view, but within the timeout
    assert radar.stale_views == []
    # 5.5 s unseen: the prediction, dead ahead at 290 m, is in view, so the track goes.
    assert not radar.perceive(5.5, state(290.0, 600.0))[2][0, 1]
    (enc, rng, az, el), *more = radar.stale_views
    assert more == [] and enc.tolist() == [0] and rng == pytest.approx([290.0])
    assert az == pytest.approx([0.0]) and el == pytest.approx([0.0])


def test_a_cell_flies_after_every_cell_whose_flight_it_could_reuse():
    cells = sweep.grid()
    staged = sweep.stages(cells)
    flown = [c for st in staged for c in st]
    assert len(flown) == len(cells) and set(flown) == set(cells)  # each cell once
    stage = {c: k for k, st in enumerate(staged) for c in st}
    key = lambda c: tuple(getattr(c, f) for f in sweep.STAGED)  # noqa: E731
    for a in cells:  # a sees less than b along the staged axes: a flies first
        for b in cells:
            if key(a) != key(b) and all(x <= y for x, y in zip(key(a), key(b), strict=True)):
                assert stage[a] < stage[b], (a, b)
    assert len(staged) == 6 and sweep.stages(cells, ()) == [
        sorted(cells, key=lambda c: (c.range_m, c.fov))
    ]


def test_a_sweep_on_dask_is_the_sweep_in_one_process(encounters, monkeypatch):
    """Tasks submitted dearest first, gathered in input order: the same cells."""
    from fisra_companion.fasttime.distributed import dask_client

    scenarios = [load_scenario(p) for p in encounters[:12]]
    logic = evaluate.resolve_logic("vertical", None)
    cells = sweep.grid(ranges=(500.0,), azimuths=(60.0,), elevations=(30.0,))
    monkeypatch.setattr(sweep, "TASK", 3)  # several tasks, of several sizes of encounter
    alone = sweep.sweep(scenarios, [logic], cells)
    with dask_client(2, None) as client:
        assert sweep.sweep(scenarios, [logic], cells, client=client) == alone


def test_fisra_sweep_writes_table_json_and_figure(encounters, tmp_path):
    p = run_cli("fisra", "sweep", *encounters[:20], "--logic", "vertical", "--ranges", "500,4000",
                "--azimuths", "60", "--elevations", "30,45", "--out", tmp_path)  # fmt: skip
    assert p.returncode == 0, p.stderr
    doc = json.loads((tmp_path / "sweep.json").read_text())
    assert {(d["range_m"], d["elevation_deg"]) for d in doc} == {
        (500, 30),
        (500, 45),
        (4000, 30),
        (4000, 45),
    }
    assert "radar-needed risk ratio under 0.05" in (tmp_path / "sweep.md").read_text()
    assert (tmp_path / "sweep-0.png").stat().st_size > 10_000


@pytest.mark.parametrize(("args", "message"), [
    (["--ranges", "500,x"], "--ranges: expected numbers separated by commas"),
    (["--azimuths", "200"], "--azimuths: expected values in [1, 180], got 200"),
    (["--logic", "vertical", "--logic", "vertical"], "--logic: each logic once"),
])  # fmt: skip
def test_bad_sweep_arguments_are_one_line_errors(encounters, tmp_path, args, message):
    p = run_cli("fisra", "sweep", encounters[0], *args, "--out", tmp_path)
    assert p.returncode == 2 and message in p.stderr and len(p.stderr.splitlines()) == 1, p.stderr


def test_ownships_alike_decide_once_and_as_if_alone():
    """``share_rows``: two pairs of identical ownships (a head-on threat each), one
    of them perturbed half-way; every cycle decides as without sharing."""
    import numpy as np

    from fisra_companion.core.dynamics import Command, Limits, State
    from fisra_companion.decision.avoidance import Avoidance, distinct_rows
    from fisra_companion.fis import load_fis
    from fisra_companion.formats.resources import shipped_fis

    fis = load_fis(shipped_fis())
    shared, alone = Avoidance(fis, 4, share_rows=True), Avoidance(fis, 4)
    desired = Command(np.zeros(4), np.full(4, 150.0), np.full(4, 22.0))
    int_vel = np.array([[[-40.0, 0.0, 0.0]]] * 4)
    fewer = []
    for k, t in enumerate(np.arange(0.0, 20.0, 0.5)):
        own = State.from_arrays(p_n=22.0 * t, p_e=[0.0, 30.0, 0.0, 30.0], p_d=-150.0, v_a=22.0,
                                psi=0.0, gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip
        int_pos = np.array([[[1200.0 - 40.0 * t, 0.0, -150.0]]] * 4)
        if k >= 20:  # row 2 no longer like row 0
            int_pos[2, 0, 1] += 5.0
        args = (own, desired, np.zeros(4), Limits(), np.ones(4, bool), int_pos, int_vel,
                np.ones((4, 1), bool))  # fmt: skip
        fewer.append(distinct_rows(4, *args, *shared.state.rows())[0].size)
        a, b = shared.decide(*args), alone.decide(*args)
        for f in ("psi_c", "h_c", "va_c"):
            np.testing.assert_array_equal(getattr(a.command, f), getattr(b.command, f))
        for x, y in zip(
            (a.avoiding, a.level, a.threat), (b.avoiding, b.level, b.threat), strict=True
        ):
            np.testing.assert_array_equal(x, y)
        for x, y in zip(shared.state.rows(), alone.state.rows(), strict=True):
            np.testing.assert_array_equal(x, y)
    assert alone.state.avoiding.all()  # the threats were resolved
    assert fewer[0] == 2 and fewer[-1] == 3  # shared while alike, not after


def test_distinct_rows_are_equal_bytes():
    import numpy as np

    from fisra_companion.decision.avoidance import distinct_rows

    a = np.array([[1.0, 2.0], [1.0, 2.0], [1.0, -0.0], [1.0, 0.0]])
    first, inverse = distinct_rows(4, a, np.array([True, True, True, True]), 3.0)
    assert sorted(first.tolist()) == [0, 2, 3] and (first[inverse] == [0, 0, 2, 3]).all()
