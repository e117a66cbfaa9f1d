"""What every command shares: a parser whose errors are one line and exit 2."""

from __future__ import annotations

import argparse
import stat
import sys
from collections.abc import Callable
from pathlib import Path

from fisra_companion.errors import UsageError
from fisra_companion.formats.schema import FileFormatError

EXIT_USAGE = 2


class Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (``prog: error: ...``) and exit 2."""

    def error(self, message: str):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see --help)\n")


def run_cli(func: Callable[[argparse.Namespace], int], args: argparse.Namespace, prog: str) -> int:
    """Run a command; expected failures become a one-line message and exit 2."""
    try:
        return func(args)
    except (FileFormatError, UsageError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # `fisra ... | head`: the reader left, which is fine
        sys.stderr.close()
        return 0
    except OSError as exc:
        print(f"{prog}: error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130


def read_signing_key(path: str, private: bool) -> bytes:
    """A MAVLink 2 signing key file: 32 raw bytes or 64 hex digits. With
    ``private``, a file that group or others may read is refused."""
    p = Path(path)
    try:
        mode = p.stat().st_mode
        data = p.read_bytes()
    except OSError as exc:
        raise UsageError(f"--signing-key: {path}: {exc.strerror}") from None
    if private and mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise UsageError(
            f"--signing-key: {path}: readable by others (mode {stat.filemode(mode)}); expected chmod 600"
        )
    text = data.strip()
    if len(text) == 64:
        try:
            return bytes.fromhex(text.decode())
        except ValueError:
            pass
    if len(data) != 32:
        raise UsageError(
            f"--signing-key: {path}: expected 32 bytes or 64 hex digits, got {len(data)} bytes"
        )
    return data


def add_aircraft_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--aircraft", metavar="PROFILE",
                   help="the response of every aircraft that avoids: a shipped profile "
                        "(arduplane, generic) or a fisra-aircraft/1 file (docs/dynamics.md)")  # fmt: skip


def aircraft_profile(text: str | None):
    """``--aircraft``'s profile, or None (the model's defaults, and any scenario's own)."""
    from fisra_companion.formats.aircraft import load_aircraft

    if text is None:
        return None
    try:
        return load_aircraft(text)
    except (FileFormatError, OSError) as exc:
        raise UsageError(f"--aircraft: {exc}") from None


def from_config(config: str | None) -> dict:
    """What fast time takes of a fisra-companion config file, as the service reads
    it: the radar (its radar_* keys), the well-clear layer (well_clear*) and
    ``fis_first`` and ``fis_reference``."""
    from fisra_companion.service.config import load_config

    cfg = load_config(config)
    return {"radar": cfg.radar, "well_clear": cfg.well_clear_config, "fis_first": cfg.fis_first,
            "fis_reference": cfg.fis_reference}  # fmt: skip
