"""Wall time of the baseline logics against ``vertical``, in the same run, on the
first N encounters of the 5,000-encounter evaluation set's law (seed 2026,
10 % non-conflicts), in one process as ``fisra eval`` runs a chunk.

``geometric`` predicts 85 candidates (17 headings x 5 heights) against every
perceived intruder at 22 times each; ``vertical`` predicts 2.

    python benchmarks/bench_baselines.py [N]    # default 200
"""

from __future__ import annotations

import sys
import time

import numpy as np

from fisra_companion.fasttime.evaluate import Logic, evaluate
from fisra_companion.formats.scenario import parse_scenario
from fisra_companion.formats.schema import Node
from fisra_companion.studies import generate


def scenarios(n: int) -> list:
    """The first ``n`` encounters ``fisra generate --count 5000 --seed 2026
    --no-conflict 0.1`` writes (the same draws, kept in memory)."""
    rng, mix = np.random.default_rng(2026), generate.Mix(no_conflict=0.1)
    docs = [generate.encounter(f"test-{k:05d}", rng, mix) for k in range(n)]
    return [parse_scenario(Node(d, "<generated>")) for d in docs]


def main() -> None:
    n = int(sys.argv[1]) if sys.argv[1:] else 200
    scen = scenarios(n)
    print(f"{'logic':>14} {'wall s':>8} {'x vertical':>11} {'NMACs':>6}")
    base = None
    for name in ("vertical", "perpendicular", "geometric"):
        t0 = time.perf_counter()
        results = evaluate(scen, Logic(name))
        wall = time.perf_counter() - t0
        base = base or wall
        nmac = sum(bool(r["nmac_equipped"]) for r in results)
        print(f"{name:>14} {wall:>8.1f} {wall / base:>11.2f} {nmac:>6}")


if __name__ == "__main__":
    main()
