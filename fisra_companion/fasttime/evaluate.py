"""``fisra eval`` without the argument parsing: files in, results out.

Encounters are flown in lock-step chunks of at most ``CHUNK`` encounters that
share ``dt_s`` and their number of aircraft (so none is padded). A chunk is
the unit of work on Dask, and it draws its sensor noise from its own seed,
``SeedSequence([seed, chunk index])``: the chunks and their seeds depend only
on the list of scenarios, so one process and any number of Dask workers give
the same numbers.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisra_companion.core.detection import detector
from fisra_companion.core.sensing import RadarConfig
from fisra_companion.core.wellclear import WellClear
from fisra_companion.decision.config import AvoidanceConfig
from fisra_companion.errors import UsageError
from fisra_companion.fasttime import metrics, simulate
from fisra_companion.fasttime.avoidability import avoidability
from fisra_companion.fasttime.encounter_controller import EncounterController
from fisra_companion.fis import FIS, load_model
from fisra_companion.fis.model import FisModel
from fisra_companion.formats import trajectory
from fisra_companion.formats.aircraft import AircraftProfile
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.formats.scenario import Scenario, load_scenario

ControllerFactory = Callable[[simulate.Batch], simulate.Controller]

CHUNK = 250  # encounters per lock-step batch: ~0.5 GB of recorded positions at most
LOGICS = ("none", "fis", "vertical", "perpendicular", "geometric")


def fis_controller(fis: FIS | None, cfg: AvoidanceConfig | Callable = AvoidanceConfig(), seed=0,
                   share_rows: bool = False) -> ControllerFactory:  # fmt: skip
    """A controller factory for ``run_scenarios``; ``fis`` may be None for the baselines.
    ``cfg`` may be a function of the batch (``fisra sweep``: each encounter its own
    radar). ``seed`` is anything ``numpy.random.default_rng`` takes; ``share_rows``:
    see ``Avoidance``."""
    return lambda batch: EncounterController(
        batch, fis, cfg(batch) if callable(cfg) else cfg, seed, share_rows=share_rows
    )


def plan_chunks(scenarios: list[Scenario], size: int = CHUNK) -> list[list[int]]:
    """Indices of the scenarios, grouped by (dt_s, number of aircraft) in input
    order, each group cut into chunks of at most ``size``."""
    groups: dict[tuple[float, int], list[int]] = defaultdict(list)
    for k, sc in enumerate(scenarios):
        groups[(sc.dt_s, sc.n_aircraft)].append(k)
    return [m[i : i + size] for m in groups.values() for i in range(0, len(m), size)]


def run_scenarios(
    scenarios: list[Scenario],
    controller_factory: ControllerFactory | None = None,
    thresholds: str = "paper",
    record_fields: tuple[str, ...] = simulate.ALL_FIELDS,
    chunk: int = CHUNK,
) -> tuple[list[dict], list[simulate.Run]]:
    """Simulate scenarios in lock-step chunks of at most ``chunk``; results keep input order."""
    results: list[dict | None] = [None] * len(scenarios)
    runs = []
    ra = detector(thresholds).ra
    volume = metrics.Volume(0.3 * ra.dmod_m, 0.3 * ra.zthr_m)
    for members in plan_chunks(scenarios, chunk):
        batch = simulate.pack([scenarios[k] for k in members])
        controller = controller_factory(batch) if controller_factory else simulate.no_avoidance
        run = simulate.run(batch, controller, record_fields=record_fields)
        for k, res in zip(members, metrics.encounter_metrics(run, volume), strict=True):
            results[k] = res
        runs.append(run)
    return results, runs  # type: ignore[return-value]


@dataclass(frozen=True)
class Logic:
    """A resolution logic to evaluate: a name of ``LOGICS``, and for ``fis`` the FIS
    and its vertical escape (``AvoidanceConfig.escape``)."""

    name: str
    fis: FisModel | None = None
    label: str = ""
    escape: str = AvoidanceConfig.escape
    radar: RadarConfig = RadarConfig()
    well_clear: WellClear = WellClear()  # for ``fis`` with the vertical escape
    fis_first: bool = AvoidanceConfig.fis_first
    fis_reference: str = AvoidanceConfig.fis_reference

    @property
    def config(self) -> AvoidanceConfig:
        if self.name == "fis":
            return AvoidanceConfig(escape=self.escape, radar=self.radar, well_clear=self.well_clear,
                                   fis_first=self.fis_first, fis_reference=self.fis_reference)  # fmt: skip
        return AvoidanceConfig(logic=self.name if self.name != "none" else "fis", radar=self.radar)

    def factory(self, seed, config: Callable | None = None,
                share_rows: bool = False) -> ControllerFactory | None:  # fmt: skip
        """Its controllers; ``config`` (batch -> AvoidanceConfig) in place of ``config``."""
        if self.name == "none":
            return None
        fis = FIS(self.fis) if self.name == "fis" else None
        return fis_controller(fis, config or self.config, seed=seed, share_rows=share_rows)


def evaluate_chunk(
    scenarios: list[Scenario], logic: Logic, seed, trajectories_dir: str | None = None
) -> list[dict]:
    """One chunk: the logic's results, each with the same encounter flown without
    avoidance under ``baseline`` and the extra path against it. Pure but for the
    optional trajectory files."""
    none = logic.name == "none"
    fields = simulate.ALL_FIELDS if trajectories_dir or none else simulate.POSITIONS
    results, runs = run_scenarios(scenarios, logic.factory(seed), record_fields=fields)
    baseline, base_runs = (results, runs) if none else run_scenarios(scenarios)
    finish(results, scenarios, baseline, base_runs, logic.config)
    if trajectories_dir:
        for run in runs:
            write_trajectories(run, Path(trajectories_dir))
    return results


def finish(results: list[dict], scenarios: list[Scenario], baseline: list[dict],
           base_runs: list[simulate.Run], cfg: AvoidanceConfig) -> None:  # fmt: skip
    """Complete a logic's ``results`` in place against the same encounters flown
    without avoidance (``baseline``, ``base_runs`` with every field recorded): the
    extra path, the baseline's separation keys, and what was avoidable with the
    sensors of ``cfg``, judged where the logic lost."""
    metrics.add_extra_path(results, baseline)
    # Judged where the logic lost, for the first aircraft that avoids among those in
    # its NMACs: a manoeuvre of the UAV cannot avoid an NMAC between two intruders.
    lost = {r["scenario"]: r["nmac_aircraft"] for r in results if r["nmac_equipped"]}
    found = {}
    for run in base_runs:  # what was avoidable is the encounter's and the sensor's, not the logic's
        scs = run.batch.scenarios
        judge = [sc.name in lost for sc in scs]  # the costly part only where the logic lost
        owners = [next((k for k, a in enumerate(sc.aircraft) if a.avoidance
                        and a.id in lost.get(sc.name, ())), -1) for sc in scs]  # fmt: skip
        found |= dict(zip((sc.name for sc in scs), avoidability(
            run, cfg.radar, cfg.decision_period_s, cfg.min_alt_m, judge=judge, owners=owners), strict=True))  # fmt: skip
    for r, b, sc in zip(results, baseline, scenarios, strict=True):
        r["description"] = sc.description
        r["baseline"] = {k: b[k] for k in metrics.SEPARATION_KEYS}
        r |= found[sc.name]


def evaluate(
    scenarios: list[Scenario],
    logic: Logic,
    seed: int = 0,
    client=None,
    trajectories_dir: str | None = None,
) -> list[dict]:
    """Every scenario's results, in input order; chunks go to Dask when ``client`` is given."""
    chunks = plan_chunks(scenarios)
    seeds = [np.random.SeedSequence([seed, k]) for k in range(len(chunks))]
    parts = [[scenarios[i] for i in c] for c in chunks]
    if client is None:
        done = [
            evaluate_chunk(p, logic, s, trajectories_dir) for p, s in zip(parts, seeds, strict=True)
        ]
    else:
        futures = client.map(evaluate_chunk, parts, [logic] * len(parts), seeds, pure=False)
        done = client.gather(futures)
    results: list[dict | None] = [None] * len(scenarios)
    for c, rs in zip(chunks, done, strict=True):
        for i, r in zip(c, rs, strict=True):
            results[i] = r
    return results  # type: ignore[return-value]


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


def resolve_logic(logic: str, fis_path: str | None, escape: str | None = None) -> Logic:
    """``--logic``, ``--fis`` and ``--escape`` -> a ``Logic``; ``fis`` defaults to the
    shipped trained FIS. The label names a FIS flown without its escape."""
    if logic != "fis":
        for flag, value in (("--fis", fis_path), ("--escape", escape)):
            if value:
                raise UsageError(f"{flag}: only with --logic fis, not --logic {logic}")
        return Logic(logic, label=logic)
    path = fis_path or str(shipped_fis())
    escape = escape or AvoidanceConfig.escape
    label = f"fis:{Path(path).name}" + ("" if escape == "vertical" else f" (escape {escape})")
    return Logic("fis", load_model(path), label, escape)


def worst(results: list[dict], n: int) -> list[int]:
    """Indices of the ``n`` encounters with the smallest minimum slant range among
    pairs with an aircraft that avoids (all pairs for files without that figure)."""
    slant = [r.get("min_slant_equipped_m", r["min_slant_m"]) for r in results]
    key = [np.inf if s is None else s for s in slant]
    return sorted(range(len(results)), key=lambda k: (key[k], k))[:n]


def plot_encounters(
    scenarios: list[Scenario], logic: Logic, seed: int, out_dir: Path
) -> list[Path]:
    """Fly ``scenarios`` again with every field recorded and draw each one's encounter
    figure into ``out_dir`` (``<scenario>.png``). One chunk of its own: with sensor
    noise or ADS-B dropout the draws then differ from the evaluated run's (the
    defaults have neither, and the flight is the same)."""
    import tempfile

    from fisra_companion.fasttime import figure

    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    with tempfile.TemporaryDirectory() as tmp:
        evaluate(scenarios, logic, seed, trajectories_dir=tmp)
        for sc in scenarios:
            avoids = set() if logic.name == "none" else {a.id for a in sc.aircraft if a.avoidance}
            tracks = trajectory.read(Path(tmp) / f"{sc.name}.csv")
            paths.append(
                figure.draw(tracks, out_dir / f"{sc.name}.png", sc.name, logic.label, avoids)
            )
    return paths


def evaluate_files(
    paths: list[str | Path],
    logic: Logic,
    trajectories_dir: str | None = None,
    seed: int = 0,
    client=None,
    plots_dir: str | None = None,
    plots_worst: int = 10,
    aircraft: AircraftProfile | None = None,
) -> dict:
    """The ``fisra eval --json`` document for scenario files; with ``plots_dir``, the
    encounter figures of the ``plots_worst`` closest encounters there too; with
    ``aircraft``, every aircraft that avoids flies that profile."""
    scenarios = [load_scenario(p) for p in paths]
    if aircraft is not None:
        scenarios = [sc.with_aircraft(aircraft) for sc in scenarios]
    names = [s.name for s in scenarios]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})[:5]
        raise UsageError(f"scenario names must be unique, {dup} repeat")
    if trajectories_dir and client is not None:
        raise UsageError("--trajectories: not with --workers/--dask (workers cannot write here)")
    results = evaluate(scenarios, logic, seed, client, trajectories_dir)
    doc = {"logic": logic.label, "seed": seed, "encounters": len(results), "results": results}
    if aircraft is not None:
        doc["aircraft"] = aircraft.name
    if plots_dir:
        chosen = [scenarios[k] for k in worst(results, plots_worst)]
        pngs = plot_encounters(chosen, logic, seed, Path(plots_dir))
        doc["plots"] = [str(p.resolve()) for p in pngs]  # closest first, for ``fisra report``
    return doc
