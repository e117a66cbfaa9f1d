"""``fisra-companion --udp PORT [--fis FILE] [--config FILE]``: the avoidance service (SPEC §2, §4)."""

from __future__ import annotations

import asyncio
import logging
import signal
import sys
from pathlib import Path

from fisra_companion import __version__
from fisra_companion.cli.common import Parser, read_signing_key, run_cli
from fisra_companion.errors import UsageError


def build_parser() -> Parser:
    p = Parser(prog="fisra-companion", description="MAVLink collision-avoidance service.")
    p.add_argument("--version", action="version", version=f"fisra-companion {__version__}")
    link = p.add_mutually_exclusive_group(required=True)
    link.add_argument(
        "--udp", type=int, metavar="PORT", help="listen on 0.0.0.0:PORT, answer the sender"
    )
    link.add_argument(
        "--connect", metavar="URL", help="any pymavlink connection string (serial, tcp, udpout)"
    )
    p.add_argument("--fis", metavar="FILE", help="FIS file (default: the shipped trained FIS)")
    p.add_argument("--config", metavar="FILE", help="YAML service configuration (docs/config.md)")
    p.add_argument(
        "--receiver", action="append", default=[], metavar="URL",
        help="also read traffic from a local receiver: beast://HOST[:30005], sbs://HOST[:30003] "
        "or gdl90://[ADDR][:4000] (repeatable; docs/receivers.md)",
    )  # fmt: skip
    p.add_argument("--advisory", action="store_true", help="alert, but send no commands")
    p.add_argument("--log", metavar="FILE", help="append events as JSON lines")
    p.add_argument(
        "--tlog", metavar="FILE", help="record the MAVLink traffic (MAVExplorer, Mission Planner)"
    )
    p.add_argument(
        "--signing-key", metavar="FILE", help="MAVLink 2 signing key (32 bytes; mode 600)"
    )
    p.add_argument("--quiet", action="store_true", help="log warnings only")
    return p


def _serve(args) -> int:
    from fisra_companion.fis import load_fis
    from fisra_companion.formats.resources import config_path, shipped_fis
    from fisra_companion.service.app import Service
    from fisra_companion.service.config import load_config
    from fisra_companion.service.receivers import parse_source

    logging.basicConfig(level=logging.WARNING if args.quiet else logging.INFO, stream=sys.stderr,
                        format="%(asctime)s fisra-companion %(levelname)s %(message)s")  # fmt: skip
    cfg = load_config(args.config)
    try:
        sources = tuple(parse_source(u) for u in (*cfg.receivers, *args.receiver))
    except ValueError as exc:
        raise UsageError(f"--receiver: {exc}") from None
    fis_path = Path(args.fis) if args.fis else shipped_fis()
    if not args.fis and fis_path == config_path("fis/manual.yaml"):
        logging.getLogger("fisra_companion.service").warning(
            "no trained FIS shipped: using the manual FIS"
        )
    fis = load_fis(fis_path)
    key = read_signing_key(args.signing_key, private=True) if args.signing_key else None
    url = f"udpin:0.0.0.0:{args.udp}" if args.udp is not None else args.connect
    for opt, path in (("--log", args.log), ("--tlog", args.tlog)):
        if path and not Path(path).resolve().parent.is_dir():
            raise UsageError(f"{opt}: {path}: the folder does not exist")
    try:
        service = Service(url, fis, cfg, advisory=args.advisory, log_path=args.log and Path(args.log),
                          tlog_path=args.tlog and Path(args.tlog), signing_key=key, fis_name=fis_path.name,
                          receivers=sources)  # fmt: skip
    except OSError as exc:
        raise UsageError(f"cannot open {url}: {exc.strerror or exc}") from None

    async def main() -> int:
        stop = asyncio.Event()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT):
            loop.add_signal_handler(sig, stop.set)
        return await service.run(stop)

    return asyncio.run(main())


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
