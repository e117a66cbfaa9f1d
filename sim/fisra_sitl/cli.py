"""``fisra-sitl SCENARIO.yaml [--speedup X] [--port BASE] [--truth FILE]``."""

from __future__ import annotations

import sys

from fisra_companion.cli.common import Parser, UsageError, run_cli


def build_parser() -> Parser:
    p = Parser(prog="fisra-sitl", description="Pure-Python fixed-wing MAVLink SITL.")
    p.add_argument("scenario", metavar="SCENARIO.yaml")
    p.add_argument("--speedup", type=float, default=1.0, metavar="X")
    p.add_argument("--port", type=int, default=14550, metavar="BASE")
    p.add_argument("--truth", metavar="FILE")
    return p


def _run(args) -> int:
    raise UsageError("the SITL is not built yet in this version")


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return run_cli(_run, args, "fisra-sitl")


if __name__ == "__main__":
    sys.exit(main())
