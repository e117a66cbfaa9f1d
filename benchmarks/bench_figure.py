"""What the encounter figures cost an evaluation: ``fisra eval`` of N generated
encounters (mixed traffic, seed 7) without figures, then the figures of the
N closest (``--plots-worst N``: a re-flight with every field recorded, and one
figure each), in the same process; and one 4-aircraft, 150 s figure alone.

    python benchmarks/bench_figure.py [N]   (default 100)
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from fisra_companion.fasttime import figure
from fisra_companion.fasttime.evaluate import evaluate, plot_encounters, resolve_logic, worst
from fisra_companion.formats import trajectory
from fisra_companion.formats.scenario import load_scenario
from fisra_companion.studies import generate

ROOT = Path(__file__).resolve().parents[1]


def main(n: int = 100) -> None:
    logic = resolve_logic("fis", None)
    with tempfile.TemporaryDirectory() as tmp:
        paths = generate.generate(n, 7, Path(tmp) / "set")
        scenarios = [load_scenario(p) for p in paths]
        t0 = time.perf_counter()
        results = evaluate(scenarios, logic)
        t_eval = time.perf_counter() - t0
        chosen = [scenarios[k] for k in worst(results, n)]
        t0 = time.perf_counter()
        plot_encounters(chosen, logic, 0, Path(tmp) / "plots")
        t_plot = time.perf_counter() - t0
        one = load_scenario(ROOT / "configs" / "scenarios" / "converging-4.yaml")
        evaluate([one], logic, trajectories_dir=tmp)
        tracks = trajectory.read(Path(tmp) / "converging-4.csv")
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            figure.draw(tracks, Path(tmp) / "one.png", "converging-4", logic.label)
            times.append(time.perf_counter() - t0)
    print(f"eval of {n} encounters, no figures: {t_eval:.1f} s")
    print(f"their {n} figures (re-flight + drawing): {t_plot:.1f} s = {t_plot / t_eval:.2f} x the eval, "
          f"{t_plot / n:.2f} s per figure")  # fmt: skip
    print(f"one 4-aircraft, 150 s figure: median {np.median(times):.2f} s of 5")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
