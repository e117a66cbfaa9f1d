"""``fisra-companion``: the avoidance service (SPEC §2, §4)."""

from __future__ import annotations

import sys

from fisra_companion import __version__
from fisra_companion.cli.common import Parser, UsageError, run_cli


def build_parser() -> Parser:
    p = Parser(prog="fisra-companion", description="MAVLink collision-avoidance service.")
    p.add_argument("--version", action="version", version=f"fisra-companion {__version__}")
    link = p.add_mutually_exclusive_group(required=True)
    link.add_argument(
        "--udp", type=int, metavar="PORT", help="listen on 0.0.0.0:PORT, answer the sender"
    )
    link.add_argument("--connect", metavar="URL", help="any pymavlink connection string")
    p.add_argument("--fis", metavar="FILE", help="FIS file (default: the shipped trained FIS)")
    p.add_argument("--config", metavar="FILE", help="YAML service configuration")
    return p


def _serve(args) -> int:
    raise UsageError("the service is not built yet in this version")


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.udp is not None and not 1 <= args.udp <= 65535:
        print(
            f"fisra-companion: error: --udp: expected a port in 1..65535, got {args.udp}",
            file=sys.stderr,
        )
        return 2
    return run_cli(_serve, args, "fisra-companion")


if __name__ == "__main__":
    sys.exit(main())
