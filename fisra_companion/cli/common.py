"""What every command shares: a parser whose errors are one line and exit 2."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable

from fisra_companion.schema import FileFormatError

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


class UsageError(Exception):
    """A bad argument found after parsing (a file that does not exist, ...)."""
