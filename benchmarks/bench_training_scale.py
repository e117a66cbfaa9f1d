"""How one generation's fitness cost grows with the training set, and where it goes
(issue 36 item 4: 500 encounters within 30 minutes).

    python benchmarks/bench_training_scale.py [POPULATION]

``training.population_fitness`` in process (one core) on the first 15, 30 and 60
encounters of the shipped training set, the whole population in one lock-step batch.
The baseline is the 15-encounter run of the same population, measured in the same
run: the ratio says whether a larger set costs in proportion (1.0 per encounter) or
less. Then one cProfile of the 60-encounter run, by the functions that hold the
time: the decision (all of it), the resolution of threatened pairs (inside it), the
simulated sensing and the aircraft dynamics.
"""

from __future__ import annotations

import cProfile
import pstats
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

from fisra_companion.decision.config import AvoidanceConfig  # noqa: E402
from fisra_companion.fis import FIS, load_model  # noqa: E402
from fisra_companion.formats.scenario import load_scenario  # noqa: E402
from fisra_companion.studies import training  # noqa: E402

PARTS = {  # label: (file suffix, function name) as cProfile names them
    "decision": ("decision/avoidance.py", "_decide"),
    "resolving threatened pairs": ("decision/avoidance.py", "_resolve"),
    "FIS inference": ("fis/engine.py", "evaluate"),
    "sensing": ("fasttime/perception.py", "perceive"),
    "dynamics": ("core/dynamics.py", "step"),
}


def fitness_args(n: int, population: int):
    model = load_model(ROOT / "configs" / "fis" / "trained.yaml")
    r0, i0 = FIS(model).parameter_vectors()
    genes = np.tile(np.concatenate([r0, i0.astype(float)]), (population, 1))
    paths = sorted((ROOT / "configs" / "scenarios" / "train").glob("*.yaml"))[:n]
    scenarios = [load_scenario(p) for p in paths]
    return model, genes, scenarios, training.baseline_results(scenarios)


def timed(n: int, population: int) -> float:
    model, genes, scenarios, baseline = fitness_args(n, population)
    t0 = time.perf_counter()
    training.population_fitness(model, genes, scenarios, baseline, "normalised", AvoidanceConfig())
    return time.perf_counter() - t0


def main() -> None:
    population = int(sys.argv[1]) if len(sys.argv) > 1 else 24
    base = timed(15, population)
    print(f"population {population}, in process; baseline 15 encounters: {base:.1f} s")
    print("| encounters | s per generation | s per encounter | x the baseline's per encounter |")
    print("|---|---|---|---|")
    print(f"| 15 | {base:.1f} | {base / 15:.2f} | 1.00 |")
    for n in (30, 60):
        t = timed(n, population)
        print(f"| {n} | {t:.1f} | {t / n:.2f} | {(t / n) / (base / 15):.2f} |")
    model, genes, scenarios, baseline = fitness_args(60, population)
    prof = cProfile.Profile()
    prof.enable()
    training.population_fitness(model, genes, scenarios, baseline, "normalised", AvoidanceConfig())
    prof.disable()
    stats = pstats.Stats(prof).stats  # {(file, line, name): (cc, nc, tottime, cumtime, callers)}
    total = max(v[3] for v in stats.values())
    print("\n| part (60 encounters) | share of the time |\n|---|---|")
    for label, (suffix, name) in PARTS.items():
        cum = sum(v[3] for (f, _, fn), v in stats.items() if f.endswith(suffix) and fn == name)
        print(f"| {label} | {100 * cum / total:.0f} % |")


if __name__ == "__main__":
    main()
