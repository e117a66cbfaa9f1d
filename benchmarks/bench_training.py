"""Fitness evaluations (whole encounters) per second of the GA's simulator,
against a naive baseline measured in the same run, and how throughput scales
with Dask workers.

    python benchmarks/bench_training.py

- ours: ``training.population_fitness`` on the shipped training set, a
  24-individual population x 40 encounters in one lock-step batch, in
  process and on a LocalCluster of 1 and 2 workers (``training.Evaluator``);
- naive: per-aircraft Python stepping of the same equations
  (``bench_dynamics.loop_step``) plus scikit-fuzzy inference of the whole FIS
  tree per aircraft per 10 Hz decision in RA (``oracles.skfuzzy_system``,
  caching off). A naive run of one encounter takes minutes, so its two costs
  are timed here and multiplied by the steps and RA decisions that the same
  encounters really have (counted in our run): a lower bound on the naive
  time, since it leaves out the naive detection and sensing.
"""

from __future__ import annotations

import contextlib
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_dynamics import loop_step  # noqa: E402
from oracles import skfuzzy_system  # noqa: E402

from fisra_companion.core.dynamics import Gains, Limits  # noqa: E402
from fisra_companion.decision.config import AvoidanceConfig  # noqa: E402
from fisra_companion.fis import FIS, load_model  # noqa: E402
from fisra_companion.fis.io import topological_order  # noqa: E402
from fisra_companion.formats.scenario import load_scenario  # noqa: E402
from fisra_companion.studies import training  # noqa: E402

POPULATION = 24


def naive_costs(model) -> tuple[float, float]:
    """(seconds per aircraft step, seconds per whole-tree scikit-fuzzy evaluation)."""
    lim, g = Limits(), Gains()
    s, tgt = [0.0, 0.0, -300.0, 25.0, 0.3, 0.0, 0.0, 0.0], (4000.0, 100.0, -320.0)
    n, t0 = 20_000, time.perf_counter()
    for _ in range(n):
        s = loop_step(s, tgt, 0.01, lim, g)
    step = (time.perf_counter() - t0) / n
    sims = []
    for k in topological_order(model):
        sim = skfuzzy_system(model.systems[k])
        sim.cache = False
        sims.append((model.systems[k], sim))
    rng = np.random.default_rng(0)
    reps, t0 = 20, time.perf_counter()
    for _ in range(reps):
        for system, sim in sims:
            for v in system.inputs:
                sim.input[v.name] = float(rng.uniform(*v.universe))
            with contextlib.suppress(ValueError, AssertionError):  # no rule fired: still paid for
                sim.compute()
    return step, (time.perf_counter() - t0) / reps


def ours(model, genes, scenarios, baseline, cfg, client=None, chunks=1) -> float:
    ev = training.Evaluator(
        model, scenarios, baseline, "normalised", cfg, client=client, chunks=chunks
    )
    ev(genes[:2])  # warm up (imports, scatter)
    t0 = time.perf_counter()
    ev(genes)
    return time.perf_counter() - t0


def main() -> None:
    model = load_model(ROOT / "configs" / "fis" / "manual.yaml")
    scenarios = [
        load_scenario(p) for p in sorted((ROOT / "configs/scenarios/train").glob("*.yaml"))
    ]
    cfg = AvoidanceConfig()
    baseline = training.baseline_results(scenarios)
    reals, ints = FIS(model).parameter_vectors()
    rng = np.random.default_rng(0)
    genes = np.tile(np.concatenate([reals, ints]).astype(float), (POPULATION, 1))
    genes[1:, : reals.size] += rng.normal(0, 0.5, (POPULATION - 1, reals.size))
    genome = training.Genome.of(FIS(model), 0.06)
    for g in genes:  # in place, as the GA does
        genome.repair(g)
    n_eval = POPULATION * len(scenarios)

    # The naive cost of the same work: aircraft steps and RA decisions of our run.
    results = training.simulate_population(model, genes[:1], scenarios, cfg)[0]
    steps = sum(round(sc.duration_s / sc.dt_s) * sc.n_aircraft for sc in scenarios)
    ra_decisions = sum(sum(r["time_avoiding_s"].values()) for r in results) / cfg.decision_period_s
    step_s, tree_s = naive_costs(model)
    naive = (steps * step_s + ra_decisions * tree_s) / len(scenarios)  # per encounter
    print(f"naive: {step_s * 1e6:.1f} us per aircraft step, {tree_s * 1e3:.1f} ms per scikit-fuzzy tree; "
          f"{steps / len(scenarios):.0f} steps and {ra_decisions / len(scenarios):.0f} RA decisions per "
          f"encounter -> {naive:.1f} s per encounter, {1 / naive:.3f} evaluations/s")  # fmt: skip

    print(f"{'setup':>22} {'s per generation':>17} {'evaluations/s':>14} {'x naive':>9}")
    rows = [("in process (1 core)", ours(model, genes, scenarios, baseline, cfg))]
    from fisra_companion.fasttime.distributed import dask_client

    for workers in (1, 2):
        with dask_client(workers, None) as client:  # as ``fisra train --workers`` runs
            rows.append((f"Dask, {workers} worker(s)",
                         ours(model, genes, scenarios, baseline, cfg, client, workers)))  # fmt: skip
    for name, sec in rows:
        rate = n_eval / sec
        print(f"{name:>22} {sec:>17.1f} {rate:>14.1f} {rate * naive:>9.0f}")


if __name__ == "__main__":
    main()
