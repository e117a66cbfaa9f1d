"""The library's own error for a request it cannot carry out as asked.

The command-line shells turn it, like ``formats.schema.FileFormatError``, into
a one-line message and exit status 2; the library never imports its shells.
"""


class UsageError(Exception):
    """A bad request found after parsing: options that do not go together, an
    input that does not exist, an optional extra that is not installed."""
