"""``fisra``: the researcher's tool (SPEC §2): eval, train, detect, fis, paper."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

from fisra_companion import __version__
from fisra_companion.cli import detect_cmd, fis_cmd, train_cmd
from fisra_companion.cli.common import (
    Parser,
    add_aircraft_option,
    aircraft_profile,
    from_config,
    run_cli,
)
from fisra_companion.decision.config import ESCAPES
from fisra_companion.errors import UsageError
from fisra_companion.fasttime.evaluate import LOGICS
from fisra_companion.formats.files import expand_folders


def _floats(flag: str, text: str, low: float, high: float) -> tuple[float, ...]:
    """A comma-separated list of numbers within [low, high], for ``fisra sweep``."""
    try:
        values = tuple(float(x) for x in text.split(","))
    except ValueError:
        raise UsageError(f"{flag}: expected numbers separated by commas, got {text!r}") from None
    bad = [v for v in values if not low <= v <= high]
    if bad:
        raise UsageError(f"{flag}: expected values in [{low:g}, {high:g}], got {bad[0]:g}")
    return values


def _cmd_sweep(args: argparse.Namespace) -> int:
    from fisra_companion.fasttime import evaluate
    from fisra_companion.fasttime.distributed import dask_client
    from fisra_companion.formats.scenario import load_scenario
    from fisra_companion.studies import sweep

    cells = sweep.grid(_floats("--ranges", args.ranges, 1.0, 1e5),
                       _floats("--azimuths", args.azimuths, 1.0, 180.0),
                       _floats("--elevations", args.elevations, 1.0, 90.0))  # fmt: skip
    names = args.logic or ["fis"]
    extra = from_config(args.config)
    logics = [replace(evaluate.resolve_logic(n, args.fis if n == "fis" else None,
                                             args.escape if n == "fis" else None), **extra)
              for n in names]  # fmt: skip
    if len({lg.label for lg in logics}) != len(logics):
        raise UsageError("--logic: each logic once")
    scenarios = [load_scenario(p) for p in expand_folders(args.scenarios, "*.yaml")]
    if (profile := aircraft_profile(args.aircraft)) is not None:
        scenarios = [sc.with_aircraft(profile) for sc in scenarios]
    with dask_client(args.workers, args.dask) as client:
        results = sweep.sweep(scenarios, logics, cells, args.seed, client)
    for path in sweep.write(results, Path(args.out)):
        print(path)
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    from fisra_companion.fasttime import evaluate
    from fisra_companion.fasttime.distributed import dask_client

    name = "none" if args.no_avoidance else (args.logic or "fis")
    logic = replace(evaluate.resolve_logic(name, args.fis, args.escape), **from_config(args.config))
    with dask_client(args.workers, args.dask) as client:
        # A missing file is left to the scenario loader's one-line error.
        paths = expand_folders(args.scenarios, "*.yaml")
        if args.plots_worst < 1:
            raise UsageError(f"--plots-worst: expected a positive count, got {args.plots_worst}")
        report = evaluate.evaluate_files(
            paths, logic, args.trajectories, seed=args.seed, client=client,
            plots_dir=args.plots, plots_worst=args.plots_worst,
            aircraft=aircraft_profile(args.aircraft),
        )  # fmt: skip
    text = json.dumps(report, indent=2, sort_keys=True)
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(text + "\n")
    else:
        print(text)
    return 0


def _cmd_replay(args: argparse.Namespace) -> int:
    from fisra_companion.fis import load_fis
    from fisra_companion.formats.resources import shipped_fis
    from fisra_companion.service import replay
    from fisra_companion.service.config import load_config

    fis_path = Path(args.fis) if args.fis else shipped_fis()
    cfg = load_config(args.config)
    fis = load_fis(fis_path)
    try:
        r = replay.replay(args.tlog, fis, cfg, fis_path.name)
    except FileNotFoundError as exc:
        raise UsageError(str(exc)) from None
    doc = r.as_json(str(args.tlog))
    valid = doc["position_valid_at_boot_s"]
    print(f"{args.tlog}: {doc['frames']} frames, {doc['decisions']} decisions; position valid at "
          + (f"{valid:.1f} s after boot" if valid is not None else "no time (never)"))  # fmt: skip
    for e in doc["events"]:
        extra = f" {e['command']}" if e["event"] == "ra" else ""
        print(f"  {e['t_boot_s']:8.1f} s  {e['event']:9s} {e['text']}{extra}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(doc, indent=2) + "\n")
    if args.plot:
        from fisra_companion.fasttime import figure

        tracks = r.tracks()
        if len(tracks) < 2:
            raise UsageError(f"--plot: {args.tlog} holds no traffic to draw the encounter with")
        print(
            figure.draw(
                tracks, args.plot, Path(args.tlog).name, f"replay, {fis_path.name}", {"ownship"}
            )
        )
    return 0


def _cmd_fit_aircraft(args: argparse.Namespace) -> int:
    from fisra_companion.formats import aircraft
    from fisra_companion.studies import fit

    rec = fit.read_tlog(args.tlog)
    profile = fit.fit(rec, args.name, seed=args.seed)
    # Judged as written: the file's rounded numbers, not the optimiser's.
    written = aircraft.parse_text(aircraft.dump(profile), args.out)
    table = fit.report(rec, written)
    aircraft.write(replace(written, fit=table), args.out)
    print(fit.markdown(table), end="")
    print(args.out)
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from fisra_companion.studies import report

    figures: dict[str, list[Path]] = {}
    by_logic = report.load(args.inputs, figures)
    for p in report.write(by_logic, Path(args.out), args.title, figures):
        print(p)
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from fisra_companion.studies.demo import run

    if args.speedup <= 0:
        raise UsageError(f"--speedup: expected > 0, got {args.speedup}")
    return run(
        Path(args.out), args.speedup, args.port, args.fis, args.scenario and Path(args.scenario)
    )


def _cmd_paper(args: argparse.Namespace) -> int:
    from fisra_companion.studies.paper_results import reproduce

    for p in reproduce(
        Path(args.out), args.scenario and Path(args.scenario), args.fis and Path(args.fis)
    ):
        print(p)
    return 0


def build_parser() -> Parser:
    p = Parser(prog="fisra", description="FIS-RA collision avoidance: research tools.")
    p.add_argument("--version", action="version", version=f"fisra {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser, metavar="COMMAND")

    e = sub.add_parser("eval", help="fast-time simulation of encounters (no MAVLink)")
    e.add_argument(
        "scenarios",
        nargs="+",
        metavar="SCENARIO",
        help="fisra-scenario/1 files, or folders of *.yaml",
    )
    g = e.add_mutually_exclusive_group()
    g.add_argument("--no-avoidance", action="store_true",
                   help="fly every aircraft straight to its target (= --logic none)")  # fmt: skip
    g.add_argument("--logic", choices=LOGICS,
                   help="resolution logic (default fis); the baselines need no FIS file")  # fmt: skip
    e.add_argument("--fis", metavar="FILE", help="FIS file (default: the shipped trained FIS)")
    e.add_argument("--escape", choices=ESCAPES,
                   help="the FIS's vertical escape (default vertical; none: the FIS alone)")  # fmt: skip
    e.add_argument("--json", metavar="OUT", help="write the results JSON here (default stdout)")
    e.add_argument("--config", metavar="FILE",
                   help="a fisra-companion config whose radar_* keys describe the radar and whose "
                        "well_clear* keys the well-clear layer (docs/config.md)")  # fmt: skip
    add_aircraft_option(e)
    e.add_argument("--trajectories", metavar="DIR", help="write <scenario>.csv per scenario")
    e.add_argument("--seed", type=int, default=0, help="seed of the sensor noise (default 0)")
    e.add_argument("--plots", metavar="DIR",
                   help="draw the encounter figure of the closest encounters here (<scenario>.png)")  # fmt: skip
    e.add_argument("--plots-worst", type=int, default=10, metavar="N",
                   help="how many of the closest encounters --plots draws (default 10)")  # fmt: skip
    d = e.add_mutually_exclusive_group()
    d.add_argument("--workers", type=int, metavar="N", help="spread chunks on a local Dask cluster")
    d.add_argument("--dask", metavar="ADDRESS", help="spread chunks on a running Dask scheduler")
    e.set_defaults(func=_cmd_eval)

    sw = sub.add_parser(
        "sweep", help="which radar is needed: logics over a grid of radar range and view"
    )
    sw.add_argument("scenarios", nargs="+", metavar="SCENARIO",
                    help="fisra-scenario/1 files, or folders of *.yaml")  # fmt: skip
    sw.add_argument("--logic", action="append", choices=[x for x in LOGICS if x != "none"],
                    help="a logic to sweep (repeat for several; default fis)")  # fmt: skip
    sw.add_argument(
        "--fis", metavar="FILE", help="FIS file of --logic fis (default: the shipped one)"
    )
    sw.add_argument(
        "--escape", choices=ESCAPES, help="the FIS's vertical escape (default vertical)"
    )
    sw.add_argument("--ranges", default="500,1000,2000,3000,4000", metavar="M,M,...",
                    help="radar ranges [m] (default 500,1000,2000,3000,4000)")  # fmt: skip
    sw.add_argument("--azimuths", default="60,90,110", metavar="DEG,...",
                    help="azimuth half-angles [deg] (default 60,90,110)")  # fmt: skip
    sw.add_argument("--elevations", default="30,45", metavar="DEG,...",
                    help="elevation half-angles [deg] (default 30,45)")  # fmt: skip
    sw.add_argument("--seed", type=int, default=0, help="seed of the sensor noise (default 0)")
    sw.add_argument("--config", metavar="FILE",
                    help="a fisra-companion config whose radar_* keys describe the radar's errors")  # fmt: skip
    add_aircraft_option(sw)
    sw.add_argument("--out", required=True, metavar="DIR", help="sweep.md, sweep.json, sweep-K.png")
    d = sw.add_mutually_exclusive_group()
    d.add_argument("--workers", type=int, metavar="N", help="spread tasks on a local Dask cluster")
    d.add_argument("--dask", metavar="ADDRESS", help="spread tasks on a running Dask scheduler")
    sw.set_defaults(func=_cmd_sweep)

    rp = sub.add_parser("replay", help="the service in shadow mode on a recorded flight (tlog)")
    rp.add_argument(
        "tlog", metavar="FLIGHT.tlog", help="a tlog from Mission Planner, QGC, MAVProxy"
    )
    rp.add_argument("--fis", metavar="FILE", help="FIS file (default: the shipped trained FIS)")
    rp.add_argument("--config", metavar="FILE", help="service config YAML (as fisra-companion)")
    rp.add_argument("--json", metavar="OUT", help="write position validity and the events here")
    rp.add_argument("--plot", metavar="PNG", help="draw the flight and its traffic here")
    rp.set_defaults(func=_cmd_replay)

    r = sub.add_parser("report", help="risk-ratio report (Markdown, HTML, plots) from eval JSON")
    r.add_argument("inputs", nargs="+", metavar="JSON_OR_DIR",
                   help="`fisra eval --json` files, or folders of them; one logic per label")  # fmt: skip
    r.add_argument("--out", default="report", metavar="DIR", help="output folder (default report)")
    r.add_argument("--title", default="fisra-companion evaluation", help="the report's title")
    r.set_defaults(func=_cmd_report)

    fis_cmd.add_parser(sub)
    detect_cmd.add_parser(sub)

    fa = sub.add_parser("fit-aircraft",
                        help="fit the aircraft response model to a tlog of GUIDED steps")  # fmt: skip
    fa.add_argument("tlog", metavar="TLOG",
                    help="the companion link's tlog: GUIDED heading/altitude/speed targets and the response")  # fmt: skip
    fa.add_argument(
        "--out", required=True, metavar="FILE", help="the fisra-aircraft/1 profile to write"
    )
    fa.add_argument("--name", default="fitted", help="the profile's name (default fitted)")
    fa.add_argument("--seed", type=int, default=0, help="seed of the optimiser (default 0)")
    fa.set_defaults(func=_cmd_fit_aircraft)

    pp = sub.add_parser(
        "paper", help="reproduce the paper's three result sets (figures 5-9, table)"
    )
    pp.add_argument(
        "--out",
        default="paper-results",
        metavar="DIR",
        help="output folder (default paper-results)",
    )
    pp.add_argument(
        "--fis", metavar="FILE", help="the optimised FIS (default: the shipped trained FIS)"
    )
    pp.add_argument(
        "--scenario", metavar="FILE", help="default: configs/scenarios/paper-head-on.yaml"
    )
    pp.set_defaults(func=_cmd_paper)

    train_cmd.add_parsers(sub)

    dm = sub.add_parser(
        "demo", help="fly the paper's head-on in the SITL with and without fisra-companion"
    )
    dm.add_argument(
        "--out",
        default="demo-output",
        metavar="DIR",
        help="truth CSVs, logs and the plot (default demo-output)",
    )
    dm.add_argument("--speedup", type=float, default=10.0, metavar="X")
    dm.add_argument("--port", type=int, default=14550, metavar="BASE")
    dm.add_argument(
        "--fis",
        metavar="FILE",
        help="FIS file for the companions (default: the shipped trained FIS)",
    )
    dm.add_argument(
        "--scenario", metavar="FILE", help="default: configs/scenarios/paper-head-on.yaml"
    )
    dm.set_defaults(func=_cmd_demo)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    return run_cli(args.func, args, "fisra")


if __name__ == "__main__":
    sys.exit(main())
