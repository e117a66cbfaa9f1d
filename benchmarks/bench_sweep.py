"""``fisra sweep`` of the shipped logic over the whole default grid (30 cells:
range 500-4000 m, azimuth +-60/90/110 deg, elevation +-30/45 deg) on the 5,000-set
(``fisra generate --count 5000 --seed 2026 --no-conflict 0.1``), on a local Dask
cluster of 2 workers; and, on the first N encounters, the sweep against its naive
baseline measured in the same run: one ``fisra eval`` per cell, each flying its own
no-avoidance baseline, in chunks of 250.

    python benchmarks/bench_sweep.py [N_SUBSET] [--skip-full] [--out DIR]

N_SUBSET 0 skips the comparison with the naive baseline (the full sweep alone).

With ``--out DIR`` the full sweep's table, JSON and figure are written there
(docs/sensors.md shows them).
"""

from __future__ import annotations

import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from fisra_companion.fasttime.distributed import dask_client
from fisra_companion.fasttime.evaluate import evaluate, resolve_logic
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.studies import sweep
from fisra_companion.studies.generate import Mix, generate


def _against_naive(part, logic, cells, client) -> None:
    """The sweep against one ``fisra eval`` per cell, on ``part``: times and equality."""
    subset = len(part)
    t0 = time.perf_counter()
    fast = sweep.sweep(part, [logic], cells, client=client)
    t_sweep = time.perf_counter() - t0
    t0 = time.perf_counter()
    naive = {c: evaluate(part, replace(logic, radar=c.radar()), client=client) for c in cells}
    t_naive = time.perf_counter() - t0
    same = all(
        [{k: a[k] for k in b} for a, b in zip(naive[c], fast[(logic.label, c)], strict=True)]
        == fast[(logic.label, c)] for c in cells
    )  # fmt: skip
    print(f"{subset} encounters x {len(cells)} cells: sweep {t_sweep:.1f} s, one eval per cell "
          f"{t_naive:.1f} s: {t_naive / t_sweep:.2f}x; same results: {same}")  # fmt: skip


def main() -> None:
    subset = int(next((a for a in sys.argv[1:] if a.isdigit()), 300))
    with tempfile.TemporaryDirectory() as tmp:
        paths = generate(5000, 2026, Path(tmp), prefix="test", mix=Mix(no_conflict=0.1))
        scenarios = [load_scenario(p) for p in paths]
    logic = resolve_logic("fis", None)
    cells = sweep.grid()
    print(
        f"{len(cells)} cells, {sum(map(sweep.radar_matters, scenarios))} of 5000 encounters radar-sensitive"
    )
    with dask_client(2, None) as client:
        if subset:
            _against_naive(scenarios[:subset], logic, cells, client)
        if "--skip-full" in sys.argv:
            return
        from dask.distributed import get_task_stream

        t0 = time.perf_counter()
        with get_task_stream(client) as stream:
            full = sweep.sweep(scenarios, [logic], cells, client=client)
        t_full = time.perf_counter() - t0
    print(
        f"5000 encounters x {len(cells)} cells, 2 Dask workers: {t_full:.0f} s ({t_full / 60:.1f} min)"
    )
    # Each task's worker and time on it: how evenly the two workers were loaded.
    spans = [(d["worker"], s["start"], s["stop"]) for d in stream.data for s in d["startstops"]
             if s["action"] == "compute"]  # fmt: skip
    first = min(start for _, start, _ in spans)
    for worker, start, stop in sorted(spans):
        print(f"  {worker}: a task from {start - first:5.0f} s for {stop - start:5.0f} s")
    print(sweep.markdown(sweep.rows(full)))
    if "--out" in sys.argv:
        for path in sweep.write(full, Path(sys.argv[sys.argv.index("--out") + 1])):
            print(path)


if __name__ == "__main__":
    main()
