"""The telemetry log (``--tlog``), as Mission Planner and MAVProxy write it:
for every MAVLink frame either way, 8 bytes of big-endian microseconds since
the Unix epoch, then the frame. ``pymavlink.mavutil.mavlink_connection(FILE)``
and ``mavlogdump.py`` read it back."""

from __future__ import annotations

import struct
import time
from pathlib import Path


class Tlog:
    """Unbuffered: each record is one append, so a record never splits (two
    services may share a file) and a killed service loses nothing."""

    def __init__(self, path: str | Path):
        self.file = open(path, "ab", buffering=0)  # noqa: SIM115 (closed by close())

    def write(self, frame: bytes, wall_s: float | None = None) -> None:
        usec = int((time.time() if wall_s is None else wall_s) * 1e6)
        self.file.write(struct.pack(">Q", usec) + bytes(frame))

    def close(self) -> None:
        self.file.close()
