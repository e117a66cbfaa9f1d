"""``fisra eval`` without the argument parsing: files in, results out."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

from fisra_companion import metrics, simulate, trajectory
from fisra_companion.cli.common import UsageError
from fisra_companion.core.thresholds import PAPER, Thresholds
from fisra_companion.scenario import Scenario, load_scenario


def run_scenarios(
    scenarios: list[Scenario], controller_factory=None, thresholds: Thresholds = PAPER
) -> tuple[list[dict], list[simulate.Run]]:
    """Simulate scenarios (grouped by dt into lock-step batches); results keep input order."""
    groups: dict[float, list[int]] = defaultdict(list)
    for k, sc in enumerate(scenarios):
        groups[sc.dt_s].append(k)
    results: list[dict | None] = [None] * len(scenarios)
    runs = []
    volume = metrics.Volume(thresholds.collision_horizontal_m, thresholds.collision_vertical_m)
    for members in groups.values():
        batch = simulate.pack([scenarios[k] for k in members])
        controller = controller_factory(batch) if controller_factory else simulate.no_avoidance
        run = simulate.run(batch, controller)
        alerted = getattr(controller, "alerted", None)
        for k, res in zip(members, metrics.encounter_metrics(run, volume, alerted), strict=True):
            results[k] = res
        runs.append(run)
    return results, runs  # type: ignore[return-value]


def write_trajectories(run: simulate.Run, out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    s = run.states
    for e, sc in enumerate(run.batch.scenarios):
        k = sc.n_aircraft
        n = round(sc.duration_s / run.batch.dt_s) + 1
        cols = [
            getattr(s, f)[:n, e, :k] for f in ("p_n", "p_e", "p_d", "v_a", "psi", "gamma", "phi")
        ]
        ids = [a.id for a in sc.aircraft]
        trajectory.write(
            out_dir / f"{sc.name}.csv",
            trajectory.rows(run.t_s[:n], ids, *cols, run.avoiding[:n, e, :k]),
        )


def evaluate_files(
    paths: list[str], fis_path: str | None, avoidance: bool, trajectories_dir: str | None
) -> dict:
    scenarios = [load_scenario(p) for p in paths]
    names = [s.name for s in scenarios]
    if trajectories_dir and len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise UsageError(f"--trajectories: scenario names must be unique, {dup} repeat")
    if avoidance:
        raise UsageError("avoidance is not built yet in this version; use --no-avoidance")
    results, runs = run_scenarios(scenarios)
    if trajectories_dir:
        for run in runs:
            write_trajectories(run, Path(trajectories_dir))
    return {"results": results, "logic": "none" if not avoidance else fis_path}


__all__ = ["evaluate_files", "run_scenarios"]
