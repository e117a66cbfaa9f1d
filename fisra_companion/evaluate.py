"""``fisra eval`` without the argument parsing: files in, results out."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from pathlib import Path

from fisra_companion import metrics, simulate, trajectory
from fisra_companion.avoidance import AvoidanceConfig
from fisra_companion.cli.common import UsageError
from fisra_companion.core.detection import detector
from fisra_companion.encounter_controller import EncounterController
from fisra_companion.fis import FIS, load_fis
from fisra_companion.resources import shipped_fis
from fisra_companion.scenario import Scenario, load_scenario

ControllerFactory = Callable[[simulate.Batch], simulate.Controller]


def fis_controller(
    fis: FIS | None, cfg: AvoidanceConfig = AvoidanceConfig(), seed: int = 0
) -> ControllerFactory:
    """A controller factory for ``run_scenarios``; ``fis`` may be None for the baselines."""
    return lambda batch: EncounterController(batch, fis, cfg, seed)


def run_scenarios(
    scenarios: list[Scenario],
    controller_factory: ControllerFactory | None = None,
    thresholds: str = "paper",
) -> tuple[list[dict], list[simulate.Run]]:
    """Simulate scenarios (grouped by dt into lock-step batches); results keep input order."""
    groups: dict[float, list[int]] = defaultdict(list)
    for k, sc in enumerate(scenarios):
        groups[sc.dt_s].append(k)
    results: list[dict | None] = [None] * len(scenarios)
    runs = []
    ra = detector(thresholds).ra
    volume = metrics.Volume(0.3 * ra.dmod_m, 0.3 * ra.zthr_m)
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
    paths: list[str],
    fis_path: str | None,
    avoidance: bool,
    trajectories_dir: str | None,
    seed: int = 0,
    logic: str = "fis",
) -> dict:
    scenarios = [load_scenario(p) for p in paths]
    names = [s.name for s in scenarios]
    if trajectories_dir and len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise UsageError(f"--trajectories: scenario names must be unique, {dup} repeat")
    factory = None
    if not avoidance:
        logic = "none"
    elif logic == "fis":
        path = fis_path or str(shipped_fis())
        factory = fis_controller(load_fis(path), seed=seed)
        logic = f"fis:{Path(path).name}"
    else:
        factory = fis_controller(None, AvoidanceConfig(logic=logic), seed=seed)
    results, runs = run_scenarios(scenarios, factory)
    if avoidance:
        baseline, _ = run_scenarios(scenarios)
        metrics.add_extra_path(results, baseline)
    if trajectories_dir:
        for run in runs:
            write_trajectories(run, Path(trajectories_dir))
    return {"logic": logic, "results": results}
