"""``fisra train`` and ``fisra generate``."""

from __future__ import annotations

import argparse
import shlex
import sys
from dataclasses import replace
from pathlib import Path

from fisra_companion.cli.common import add_aircraft_option, aircraft_profile, from_config
from fisra_companion.errors import UsageError
from fisra_companion.formats.files import expand_folders


def scenario_files(items: list[str], what: str) -> list[Path]:
    """Files and folders (every *.yaml inside) -> sorted scenario paths."""
    paths = expand_folders(items, "*.yaml", what)
    missing = next((p for p in paths if not p.is_file()), None)
    if missing is not None:
        raise UsageError(f"{what}: {missing}: no such file or folder")
    return paths


def _recordings(paths: list[Path]) -> set[str]:
    """The recordings that ``fisra generate --from-recordings`` cut these from."""
    from fisra_companion.studies.recorded import source_recording

    return {r for p in paths if (r := source_recording(p)) is not None}


def _train(args: argparse.Namespace) -> int:
    from deap import __version__ as deap_version

    from fisra_companion.decision.config import AvoidanceConfig
    from fisra_companion.fasttime.distributed import dask_client, n_workers
    from fisra_companion.fis import load_model, save_model
    from fisra_companion.formats.resources import config_path
    from fisra_companion.formats.scenario import load_scenario
    from fisra_companion.studies import training

    if args.population < 4 or args.generations < 1:
        raise UsageError("--population must be >= 4 and --generations >= 1")
    if args.batch < 0:
        raise UsageError(f"--batch: expected a count >= 0 (0: every encounter), got {args.batch}")
    start_path = Path(args.start) if args.start else config_path("fis/manual.yaml")
    start = load_model(start_path)
    train_paths = scenario_files(args.scenarios, "--scenarios")
    val_paths = scenario_files(args.validation, "--validation") if args.validation else []
    overlap = {p.resolve() for p in train_paths} & {p.resolve() for p in val_paths}
    if overlap:
        raise UsageError(
            f"--validation shares {len(overlap)} files with --scenarios; keep them apart"
        )
    shared = _recordings(train_paths) & _recordings(val_paths)
    if shared:
        raise UsageError(f"--validation and --scenarios have encounters cut from the same "
                         f"recordings ({', '.join(sorted(shared))}); keep each recording in "
                         f"one split")  # fmt: skip
    train_sc = [load_scenario(p) for p in train_paths]
    val_sc = [load_scenario(p) for p in val_paths]
    alone_paths = (
        scenario_files(args.alone, "--alone")
        if args.alone is not None
        else [config_path("scenarios/paper-head-on.yaml")]
    )
    alone_sc = [load_scenario(p) for p in alone_paths]
    if (profile := aircraft_profile(args.aircraft)) is not None:  # train on that aircraft
        train_sc, val_sc, alone_sc = (
            [sc.with_aircraft(profile) for sc in group] for group in (train_sc, val_sc, alone_sc)
        )
    cfg = AvoidanceConfig(**from_config(args.config))
    settings = training.GaSettings(
        population=args.population,
        generations=args.generations,
        fitness=args.fitness,
        alone_weight=args.alone_weight,
        override_weight=args.override_weight,
        batch=args.batch,
    )
    out = Path(args.out)
    checkpoint = Path(args.checkpoint) if args.checkpoint else out.with_suffix(".ckpt")
    for folder in {out.parent, checkpoint.parent}:
        folder.mkdir(parents=True, exist_ok=True)
    with dask_client(args.workers, args.dask) as client:
        factory = None
        if client is not None:
            n = n_workers(client)

            def factory(*a):
                return training.Evaluator(*a, client=client, chunks=n)

        state = training.train(start, train_sc, val_sc, settings, args.seed, checkpoint,
                               resume=args.resume and Path(args.resume), evaluator_factory=factory,
                               log=lambda m: print(m, file=sys.stderr), alone=alone_sc, cfg=cfg)  # fmt: skip
    provenance = {
        "kind": "trained",
        "started_from": start_path.name,
        "seed": args.seed,
        "generations": settings.generations,
        "selected_generation": state["selected_generation"],
        "ga": {"library": f"deap {deap_version}", **settings.__dict__},
        "fitness": {
            "name": settings.fitness,
            "start": round(state["start_fitness"], 6),
            "best": round(state["best_fitness"], 6),
        },
        "training_scenarios": {
            "count": len(train_paths),
            "sha256": training.scenarios_hash(train_paths),
        },
        "alone_scenarios": sorted(p.name for p in alone_paths),
        # The logic it was trained to fly with: the service needs the same keys.
        "config": {
            "file": Path(args.config).name if args.config else None,
            "well_clear": cfg.well_clear.enabled,
            "well_clear_fis_first": cfg.well_clear.fis_first,
            "fis_first": cfg.fis_first,
            "fis_reference": cfg.fis_reference,
        },
        "validation": next(  # the selected individual's validation figures
            (v for v in state["validation"] if v["generation"] == state["selected_generation"]),
            None,
        ),
        "command": "fisra " + " ".join(shlex.quote(a) for a in args.argv),
    }
    save_model(training.trained_model(start, state, provenance), out)
    report_dir = Path(args.report) if args.report else out.with_name(out.stem + "-report")
    for p in [out, *training.write_report(state, report_dir)]:
        print(p)
    return 0


def _generate(args: argparse.Namespace) -> int:
    from fisra_companion.studies.generate import CLASSES, EQUIPAGE, MAX_WIND_MPS, Mix, generate

    aircraft_profile(args.aircraft)  # a bad --aircraft fails before anything is written
    for flag, value in (("--no-conflict", args.no_conflict), ("--symmetric", args.symmetric)):
        if not 0.0 <= value <= 1.0:
            raise UsageError(f"{flag}: expected a fraction in [0, 1], got {value}")
    if not 0.0 <= args.wind <= MAX_WIND_MPS:
        raise UsageError(f"--wind: expected a speed in [0, {MAX_WIND_MPS:g}] m/s, got {args.wind}")
    mix = Mix(no_conflict=args.no_conflict, symmetric=args.symmetric, traffic=args.traffic)
    if args.mix:
        weights = dict(CLASSES_W := {c: 0.0 for c in CLASSES + EQUIPAGE})
        for item in args.mix.split(","):
            name, _, w = item.partition("=")
            if name not in CLASSES_W:
                raise UsageError(
                    f"--mix: unknown class {name!r}; expected one of {sorted(CLASSES_W)}"
                )
            try:
                weights[name] = float(w)
            except ValueError:
                raise UsageError(f"--mix: {name}: expected NAME=WEIGHT, got {item!r}") from None
        cls = tuple(weights[c] for c in CLASSES)
        eq = tuple(weights[c] for c in EQUIPAGE)
        if any(eq) and args.traffic != "legacy":
            raise UsageError("--mix: equipage weights are for --traffic legacy only")
        mix = Mix(
            cls if any(cls) else Mix.classes,
            eq if any(eq) else Mix.equipage,
            args.no_conflict,
            args.symmetric,
            args.traffic,
        )
    mix = replace(mix, wind_mps=args.wind)
    if args.stratified and args.traffic != "mixed":
        raise UsageError("--stratified: only with --traffic mixed")
    if args.adsb_out is not None:
        if not 0.0 <= args.adsb_out <= 1.0:
            raise UsageError(f"--adsb-out: expected a fraction in [0, 1], got {args.adsb_out}")
        if not args.from_recordings and args.traffic != "mixed":
            raise UsageError("--adsb-out: only with --traffic mixed or --from-recordings")
        mix = replace(mix, weights=replace(mix.weights, adsb_out=args.adsb_out))
    if args.from_recordings:
        return _from_recordings(args)
    paths = generate(args.count, args.seed, Path(args.out), args.prefix, mix, args.stratified)
    return _written(paths, args)


def _written(paths: list[Path], args: argparse.Namespace) -> int:
    """Name ``--aircraft``'s profile in the files written, and say where they are."""
    from fisra_companion.formats.scenario import name_profile

    if args.aircraft:  # a file is named by its absolute path: the scenarios live elsewhere
        is_file = Path(args.aircraft).suffix in (".yaml", ".yml")
        name = str(Path(args.aircraft).resolve()) if is_file else args.aircraft
        for p in paths:
            name_profile(p, name)
    print(f"{len(paths)} scenarios in {args.out}")
    return 0


def _from_recordings(args: argparse.Namespace) -> int:
    from fisra_companion.formats.recordings import PATTERNS
    from fisra_companion.studies import recorded

    files = expand_folders(args.from_recordings, PATTERNS, "--from-recordings")
    try:
        paths = recorded.generate(files, args.count, args.seed, Path(args.out), args.prefix,
                                  adsb_out=0.5 if args.adsb_out is None else args.adsb_out,
                                  wind_mps=args.wind)  # fmt: skip
    except ValueError as exc:
        raise UsageError(f"--from-recordings: {exc}") from None
    return _written(paths, args)


def add_parsers(sub) -> None:
    from fisra_companion.studies.generate import TRAFFIC

    t = sub.add_parser("train", help="GA training of a FIS file (eq. 30-31)")
    t.add_argument(
        "--scenarios",
        nargs="+",
        required=True,
        metavar="PATH",
        help="training scenario files or folders",
    )
    t.add_argument(
        "--validation", nargs="+", metavar="PATH", help="validation scenarios, never trained on"
    )
    t.add_argument("--out", required=True, metavar="FILE", help="the trained FIS file to write")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--generations", type=int, default=training_defaults("generations"))
    t.add_argument("--population", type=int, default=training_defaults("population"))
    t.add_argument("--fitness", choices=["normalised", "paper"], default="normalised")
    t.add_argument("--alone", nargs="*", metavar="SCENARIO",
                   help="encounters also flown without the escape, safety charged "
                        "(default: configs/scenarios/paper-head-on.yaml, the paper's own "
                        "training scenario; none with no files)")  # fmt: skip
    t.add_argument("--alone-weight", type=float, default=training_defaults("alone_weight"),
                   metavar="W", help="weight of that flight in the fitness (normalised only)")  # fmt: skip
    t.add_argument("--override-weight", type=float, default=training_defaults("override_weight"),
                   metavar="W", help="charge per encounter for the share of RA time an escape, "
                                     "not the FIS, decided (normalised only; default 0)")  # fmt: skip
    add_aircraft_option(t)
    t.add_argument("--batch", type=int, default=training_defaults("batch"), metavar="N",
                   help="encounters each generation flies, in a seeded rotation through the "
                        "training set (default 0: all of them; docs/training.md)")  # fmt: skip
    t.add_argument("--config", metavar="FILE",
                   help="a fisra-companion config whose radar_* and well_clear* keys the "
                        "trained logic flies with (docs/config.md)")  # fmt: skip
    t.add_argument("--start", metavar="FIS", help="initial FIS (default configs/fis/manual.yaml)")
    t.add_argument("--resume", metavar="CHECKPOINT", help="continue a run from its checkpoint")
    t.add_argument("--checkpoint", metavar="FILE", help="checkpoint path (default: OUT with .ckpt)")
    t.add_argument("--report", metavar="DIR", help="training report folder (default: OUT-report)")
    g = t.add_mutually_exclusive_group()
    g.add_argument(
        "--workers", type=int, metavar="N", help="fitness on a local Dask cluster of N workers"
    )
    g.add_argument("--dask", metavar="ADDRESS", help="fitness on a running Dask scheduler")
    t.set_defaults(func=_train)

    gen = sub.add_parser("generate", help="reproducible encounter sets (fisra-scenario/1 files)")
    gen.add_argument("--count", type=int, required=True)
    gen.add_argument("--seed", type=int, required=True)
    gen.add_argument("--out", required=True, metavar="DIR")
    gen.add_argument("--prefix", default="enc")
    gen.add_argument(
        "--mix", metavar="NAME=W,...", help="weights of encounter classes and equipages"
    )
    gen.add_argument("--no-conflict", type=float, default=0.0, metavar="FRACTION",
                     help="fraction of encounters without a conflict (false-alert measurement)")  # fmt: skip
    gen.add_argument("--traffic", choices=TRAFFIC, default="mixed",
                     help="equipage model: mixed (per aircraft, most intruders do not avoid; "
                          "the default) or legacy (the mix of earlier releases)")  # fmt: skip
    gen.add_argument("--stratified", action="store_true",
                     help="set each encounter's class and equipage cell in turn (60 cells) "
                          "instead of drawing them: a training set that covers every cell")  # fmt: skip
    gen.add_argument("--symmetric", type=float, default=0.0, metavar="FRACTION",
                     help="fraction of the conflicts drawn exactly symmetric (no miss, equal speeds)")  # fmt: skip
    gen.add_argument("--from-recordings", nargs="+", metavar="PATH",
                     help="build encounters from recorded ADS-B traffic (JSON records, readsb "
                          "traces, Beast captures, tlogs; files or folders): the intruder flies "
                          "a cut of a real track")  # fmt: skip
    gen.add_argument("--adsb-out", type=float, metavar="FRACTION",
                     help="fraction of aircraft that broadcast ADS-B: of the intruders with "
                          "--from-recordings (default 0.5), of every aircraft in mixed "
                          "generated traffic (default 0.7)")  # fmt: skip
    gen.add_argument("--wind", type=float, default=0.0, metavar="MAX_MPS",
                     help="draw each encounter's wind: speed uniform in [0, MAX_MPS] m/s, from "
                          "any direction (default 0: calm; at most 14, below the UAVs' 15 m/s)")  # fmt: skip
    add_aircraft_option(gen)
    gen.set_defaults(func=_generate)


def training_defaults(name: str):
    from fisra_companion.studies.training import GaSettings

    return getattr(GaSettings, name)
