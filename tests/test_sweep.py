"""``fisra sweep``: cells equal ``fisra eval`` with that radar; shared work is shared."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import CONFIGS, run_cli

from fisra_companion.core.dynamics import State
from fisra_companion.fasttime import evaluate, simulate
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
    # Two of the four cells, alone, cover both ranges and both fields of view.
    assert cells[0].range_m != cells[3].range_m and cells[0].azimuth_deg != cells[3].azimuth_deg
    for cell in (cells[0], cells[3]):
        alone = evaluate.evaluate(scenarios, evaluate.Logic("vertical", label="vertical",
                                                            radar=cell.radar()))  # fmt: skip
        got = results[("vertical", cell)]
        for a, b in zip(alone, got, strict=True):
            assert {k: a[k] for k in b} == b
    table = {r.cell: r.radar_needed for r in sweep.rows(results)}
    short, spec = table[cells[0]], table[cells[1]]
    assert short.conflicts == spec.conflicts > 0
    assert short.nmac > spec.nmac  # a 300 m radar loses more than the SPEC's 741 m


def test_a_flight_resumed_from_a_snapshot_is_the_flight_flown_on(encounters):
    """What the sweep's flights rest on: a subset of a batch's encounters, resumed
    from a snapshot taken mid-avoidance, flies step for step as the whole batch did.
    The shipped FIS with its escapes (held senses and turns), over mixed traffic and
    recorded, turning intruders (tracks with turn rates)."""
    recorded = sorted((CONFIGS / "scenarios" / "recorded").glob("*.yaml"))
    scenarios = [load_scenario(p) for p in [*encounters, *recorded]]
    factory = evaluate.resolve_logic("fis", None).factory(0)
    fields = simulate.ALL_FIELDS
    for members in evaluate.plan_chunks(scenarios):
        batch = simulate.pack([scenarios[k] for k in members])
        whole = simulate.run(batch, factory(batch), snapshot_every=20)
        enc = np.arange(len(members))[::-2]  # a subset, out of order
        first = int(np.argmax(whole.avoiding[:, enc].any(axis=(1, 2))))
        step = min(k for k in whole.snapshots if k > first + 20)  # mid-avoidance
        state, then = whole.snapshots[step]
        part = simulate.pack([batch.scenarios[e] for e in enc])
        controller = factory(part)
        controller.resume(then, enc)
        at = simulate.Start(step, State(**{f: getattr(state, f)[enc] for f in fields}),
                            {f: getattr(whole.states, f)[:step, enc] for f in fields},
                            whole.avoiding[:step, enc])  # fmt: skip
        resumed = simulate.run(part, controller, start=at)
        n = resumed.t_s.size
        assert whole.avoiding[step:n, enc].any()  # it resumed into an avoidance
        for f in fields:
            np.testing.assert_array_equal(
                getattr(resumed.states, f), getattr(whole.states, f)[:n, enc]
            )
        np.testing.assert_array_equal(resumed.avoiding, whole.avoiding[:n, enc])


def test_fisra_sweep_writes_table_json_and_figure(encounters, tmp_path):
    p = run_cli("fisra", "sweep", *encounters[:20], "--logic", "vertical", "--ranges", "500,4000",
                "--azimuths", "60", "--elevations", "30,45", "--out", tmp_path, timeout=600)  # fmt: skip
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
