"""Per-evaluation time of the FIS engine against scikit-fuzzy and pyfuzzylite,
measured in the same run on the same FIS (configs/fis/manual.yaml).

    python benchmarks/bench_fis.py

- "A2": the two-input, nine-rule sub-system (the paper's Table 1);
- "tree": the whole 12-system tree (the service's per-intruder evaluation).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from oracles import fuzzylite_engine, skfuzzy_system  # noqa: E402

from fisra_companion.fis import load_fis  # noqa: E402


def per_eval(fn, n: int, min_time: float = 0.5) -> float:
    """Seconds per evaluation of fn() that evaluates n inputs."""
    fn()
    reps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < min_time:
        fn()
        reps += 1
    return (time.perf_counter() - t0) / (reps * n)


def main() -> None:
    fis = load_fis(ROOT / "configs" / "fis" / "manual.yaml")
    a2 = fis.model.system("A2")
    rng = np.random.default_rng(0)

    sim = skfuzzy_system(a2)
    sim.cache = False  # every input is new, as in a simulation
    x = rng.uniform(-180, 180, 200), rng.uniform(0, 1200, 200)

    def sk_scalar():
        for k in range(20):
            sim.input["rel_heading_deg"] = float(x[0][k])
            sim.input["d_h_m"] = float(x[1][k])
            sim.compute()

    sk = per_eval(sk_scalar, 20, 1.0)
    engine = fuzzylite_engine(a2)

    def fl_batch(n):
        def run():
            engine.input_variable("rel_heading_deg").value = xs[0][:n]
            engine.input_variable("d_h_m").value = xs[1][:n]
            engine.process()

        return run

    print(f"scikit-fuzzy ControlSystemSimulation, A2: {sk * 1e6:9.1f} us/eval (scalar)")
    print(
        f"{'batch':>8} {'ours A2 us':>11} {'fuzzylite us':>13} {'x skfuzzy':>10} {'x fuzzylite':>12} {'ours tree us':>13}"
    )
    universes = {}
    for s in fis.model.systems:
        for v in s.inputs:
            universes.setdefault(v.name, v.universe)
    for n in (1, 1000, 100_000):
        xs = rng.uniform(-180, 180, n), rng.uniform(0, 1200, n)
        ours = per_eval(
            lambda xs=xs: fis.evaluate({"rel_heading_deg": xs[0], "d_h_m": xs[1]}, system="A2"), n
        )
        fl = per_eval(fl_batch(n), n) if n <= 100_000 else float("nan")
        tree_in = {
            name: rng.uniform(*u, n) for name, u in universes.items() if name in fis.input_names
        }
        tree = per_eval(lambda tree_in=tree_in: fis.evaluate(tree_in), n)
        print(
            f"{n:>8} {ours * 1e6:>11.3f} {fl * 1e6:>13.3f} {sk / ours:>10.0f} {fl / ours:>12.1f} {tree * 1e6:>13.2f}"
        )


if __name__ == "__main__":
    main()
