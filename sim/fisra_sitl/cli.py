"""``fisra-sitl SCENARIO.yaml [--speedup X] [--port BASE] [--truth FILE]``."""

from __future__ import annotations

import sys
from pathlib import Path

from fisra_companion.cli.common import (
    Parser,
    add_aircraft_option,
    aircraft_profile,
    read_signing_key,
    run_cli,
)
from fisra_companion.errors import UsageError
from fisra_companion.service.config import load_config


def build_parser() -> Parser:
    p = Parser(
        prog="fisra-sitl", description="Pure-Python fixed-wing MAVLink SITL (ArduPlane-like)."
    )
    p.add_argument("scenario", metavar="SCENARIO.yaml")
    pace = p.add_mutually_exclusive_group()
    pace.add_argument(
        "--speedup",
        type=float,
        default=1.0,
        metavar="X",
        help="sim time runs X times the wall clock",
    )
    pace.add_argument(
        "--realtime", action="store_true", help="the same as --speedup 1 (the default)"
    )
    p.add_argument(
        "--port",
        type=int,
        default=14550,
        metavar="BASE",
        help="aircraft k sends to 127.0.0.1:BASE+k",
    )
    p.add_argument("--out", metavar="URL", help="a custom pymavlink endpoint for aircraft 0")
    p.add_argument("--config", metavar="FILE",
                   help="a fisra-companion config whose radar_* keys describe the radar (docs/config.md)")  # fmt: skip
    add_aircraft_option(p)
    p.add_argument("--truth", metavar="FILE", help="write the truth trajectory CSV here")
    p.add_argument(
        "--duration", type=float, metavar="S", help="simulated seconds (default: the scenario's)"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--loss", type=float, default=0.0, metavar="P", help="datagram loss probability")
    p.add_argument(
        "--latency", type=float, default=0.0, metavar="MS", help="one-way datagram delay"
    )
    p.add_argument("--adsb-dropout", type=float, default=0.0, metavar="P")
    p.add_argument(
        "--gps-noise", type=float, default=0.0, metavar="M", help="1-sigma position noise"
    )
    p.add_argument(
        "--autopilot",
        choices=["arduplane", "px4"],
        default="arduplane",
        help="whose MAVLink every aircraft speaks (docs/px4.md; default arduplane)",
    )
    p.add_argument(
        "--gps-delay",
        type=float,
        default=0.0,
        metavar="S",
        help="vehicle seconds before the GPS fix, booting as ArduPlane does (default 0)",
    )
    p.add_argument(
        "--signing-key", metavar="FILE", help="MAVLink 2 signing key; unsigned commands are ignored"
    )
    return p


def _run(args) -> int:
    from fisra_companion.formats.scenario import load_scenario
    from fisra_sitl.server import Faults, Sitl

    for name in ("loss", "adsb_dropout"):
        if not 0.0 <= getattr(args, name) <= 1.0:
            raise UsageError(
                f"--{name.replace('_', '-')}: expected a probability in [0, 1], got {getattr(args, name)}"
            )
    if args.speedup <= 0 or args.latency < 0 or args.gps_noise < 0 or not 1 <= args.port <= 65535:
        raise UsageError(
            "expected --speedup > 0, --latency >= 0, --gps-noise >= 0 and --port in 1..65535"
        )
    if not 0.0 <= args.gps_delay < 1e6:
        raise UsageError(f"--gps-delay: expected vehicle seconds >= 0, got {args.gps_delay}")
    scenario = load_scenario(args.scenario)
    if (profile := aircraft_profile(args.aircraft)) is not None:
        scenario = scenario.with_aircraft(profile)
    faults = Faults(args.loss, args.latency / 1000.0, args.adsb_dropout, args.gps_noise)
    key = read_signing_key(args.signing_key, private=False) if args.signing_key else None
    sitl = Sitl(scenario, speedup=args.speedup, base_port=args.port, truth=args.truth and Path(args.truth),
                out_url=args.out, duration_s=args.duration, seed=args.seed, faults=faults, signing_key=key,
                log=lambda m: print(m, file=sys.stderr), gps_delay_s=args.gps_delay,
                autopilot=args.autopilot, radar=load_config(args.config).radar)  # fmt: skip
    return sitl.run()


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return run_cli(_run, args, "fisra-sitl")


if __name__ == "__main__":
    sys.exit(main())
