"""Encounter-seconds simulated per wall second, with the FIS active, for 1, 100
and 1,000 two-aircraft encounters of 150 s (configs/fis/manual.yaml); then
5,000 as ``fisra eval`` does them (the FIS run plus the no-avoidance
baseline), in one process and on a local Dask cluster of 2 workers.

    python benchmarks/bench_eval.py [N ...]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from fisra_companion.core.units import DEG
from fisra_companion.fasttime.evaluate import Logic, evaluate, fis_controller, run_scenarios
from fisra_companion.fis import load_fis
from fisra_companion.formats.scenario import AircraftSpec, Scenario

ROOT = Path(__file__).resolve().parents[1]


def encounters(n: int, seed: int = 0) -> list[Scenario]:
    """Head-on to crossing encounters with random angle, offset and height."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        ang = rng.uniform(30, 180) * DEG
        off, dz = rng.uniform(-100, 100), rng.uniform(-40, 40)
        m = np.array([2000.0, 0.0])
        d2 = np.array([np.cos(ang), np.sin(ang)])
        a1 = AircraftSpec(
            "uav1", (0.0, 0.0, -300.0), 25.0, 0.0, (4000.0, 0.0, -300.0), sensors=("radar", "adsb")
        )
        s2, t2 = m - 2000 * d2 + [0, off], m + 2000 * d2 + [0, off]
        a2 = AircraftSpec(
            "uav2", (*s2, -300.0 - dz), 25.0, ang, (*t2, -300.0 - dz), sensors=("radar", "adsb")
        )
        out.append(Scenario(f"enc{k}", 150.0, (a1, a2)))
    return out


def main() -> None:
    fis = load_fis(ROOT / "configs" / "fis" / "manual.yaml")
    print(f"{'encounters':>10} {'wall s':>8} {'enc-s / s':>12} {'NMACs':>6}")
    for n in [int(a) for a in sys.argv[1:]] or (1, 100, 1000):
        scen = encounters(n)
        t0 = time.perf_counter()
        results, _ = run_scenarios(scen, fis_controller(fis))
        wall = time.perf_counter() - t0
        nmac = sum(r["nmac"] for r in results)
        print(f"{n:>10} {wall:>8.2f} {n * 150 / wall:>12.0f} {nmac:>6}")
    if sys.argv[1:]:
        return
    from fisra_companion.fasttime.distributed import dask_client

    scen, logic = encounters(5000), Logic("fis", fis.model, "manual")
    print("\n5,000 encounters as `fisra eval` runs them (FIS + baseline):")
    print(f"{'setup':>22} {'wall s':>8} {'enc / s':>8} {'enc / s / core':>15}")
    t0 = time.perf_counter()
    alone = evaluate(scen, logic)
    wall = time.perf_counter() - t0
    print(f"{'in process':>22} {wall:>8.1f} {5000 / wall:>8.1f} {5000 / wall:>15.1f}")
    with dask_client(2, None) as client:  # as ``fisra eval --workers 2`` runs
        t0 = time.perf_counter()
        spread = evaluate(scen, logic, client=client)
        wall = time.perf_counter() - t0
    print(f"{'Dask, 2 workers':>22} {wall:>8.1f} {5000 / wall:>8.1f} {5000 / wall / 2:>15.1f}")
    print("identical results:", alone == spread)


if __name__ == "__main__":
    main()
