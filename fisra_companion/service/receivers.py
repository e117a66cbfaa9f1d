"""The companion's own traffic receivers, besides the autopilot's ADSB_VEHICLE
(docs/receivers.md): readsb / dump1090 over TCP, Beast (30005) or SBS
BaseStation (30003), and GDL90 over UDP (4000), as Stratux and uAvionix send it.

Each source is one asyncio task. A TCP source that refuses, drops or is silent
is retried every ``RETRY_S``; the failure is logged once, and again only after
it worked in between. What a source says is decoded by ``formats.adsb`` or
``formats.gdl90`` and handed on as ``Report``s; what it garbles is counted under
the source's name, never raised.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

from fisra_companion.formats import gdl90
from fisra_companion.formats.adsb import ModeS, Report, beast_frames

log = logging.getLogger("fisra_companion.service")

RETRY_S = 2.0
SILENT_S = 30.0  # a TCP source this long without a byte is reconnected
DEFAULT_PORTS = {"beast": 30005, "sbs": 30003, "gdl90": 4000}
_MAX_LINE = 4096  # an SBS line is about 120 bytes


@dataclass(frozen=True)
class Source:
    kind: str  # beast | sbs | gdl90
    host: str  # for gdl90, the address to listen on
    port: int

    def __str__(self) -> str:
        return f"{self.kind}://{self.host}:{self.port}"


def parse_source(text: str) -> Source:
    """``beast://HOST[:PORT]``, ``sbs://HOST[:PORT]`` or ``gdl90://[ADDR][:PORT]``.
    Raises ValueError with a one-line reason."""
    kind, sep, rest = text.partition("://")
    if not sep or kind not in DEFAULT_PORTS:
        raise ValueError(
            f"{text!r}: expected beast://HOST[:PORT], sbs://HOST[:PORT] or gdl90://[ADDR][:PORT]"
        )
    host, colon, port = rest.rpartition(":") if ":" in rest else (rest, "", "")
    try:
        number = int(port) if colon else DEFAULT_PORTS[kind]
    except ValueError:
        raise ValueError(f"{text!r}: expected a port number, got {port!r}") from None
    if not 1 <= number <= 65535:
        raise ValueError(f"{text!r}: expected a port in 1..65535, got {number}")
    if not host and kind != "gdl90":
        raise ValueError(f"{text!r}: expected a host to connect to")
    return Source(kind, host or "0.0.0.0", number)


class Receiver:
    """One source, delivering each ``Report`` to ``deliver`` and each garbled
    input to ``garbled(why, detail)``, ``why`` one of a few fixed strings."""

    def __init__(self, source: Source, deliver: Callable[[Report], None],
                 garbled: Callable[[str, str], None],
                 here: Callable[[], tuple[float, float] | None] = lambda: None):  # fmt: skip
        """``here``: the receiver's position (lat, lon) [deg], if known (``adsb.ModeS``)."""
        self.source = source
        self.deliver = deliver
        self.garbled = garbled
        self.modes = ModeS(here)
        self.failing = False

    def _fail(self, why: str) -> None:
        if not self.failing:
            log.warning("receiver %s: %s: retrying every %.0f s", self.source, why, RETRY_S)
        self.failing = True

    def _ok(self) -> None:
        if self.failing:
            log.warning("receiver %s: receiving again", self.source)
        self.failing = False

    def _hand_on(self, report: Report | None) -> None:
        if report is not None:
            self._ok()
            self.deliver(report)

    async def run(self) -> None:
        if self.source.kind == "gdl90":
            await self._listen()
            return
        while True:
            try:
                await self._connect()
            except (OSError, asyncio.IncompleteReadError, asyncio.LimitOverrunError) as exc:
                self._fail(getattr(exc, "strerror", None) or type(exc).__name__)
            except TimeoutError:
                self._fail(f"silent for {SILENT_S:.0f} s")
            await asyncio.sleep(RETRY_S)

    async def _connect(self) -> None:
        reader, writer = await asyncio.open_connection(
            self.source.host, self.source.port, limit=_MAX_LINE
        )
        try:
            if self.source.kind == "beast":
                await self._beast(reader)
            else:
                await self._sbs(reader)
            self._fail("closed by the receiver")
        finally:
            writer.close()
            with contextlib.suppress(OSError):
                await writer.wait_closed()

    async def _beast(self, reader: asyncio.StreamReader) -> None:
        tail = b""
        while chunk := await asyncio.wait_for(reader.read(65536), SILENT_S):
            frames, tail, skipped = beast_frames(tail + chunk)
            if len(tail) > 65536:  # no frame ends in this much: not a Beast stream
                skipped, tail = skipped + len(tail), b""
            if skipped:
                self.garbled(f"{self.source}: not Beast data", f"{skipped} bytes skipped")
            now = time.monotonic()
            for _ticks, frame in frames:
                self._hand_on(self.modes.frame(frame, now))
            if self.modes.garbled:
                self.garbled(f"{self.source}: Mode S frame failed its CRC", "")
                self.modes.garbled = 0

    async def _sbs(self, reader: asyncio.StreamReader) -> None:
        while line := await asyncio.wait_for(reader.readline(), SILENT_S):
            try:
                self._hand_on(self.modes.sbs(line.decode("ascii"), time.monotonic()))
            except (ValueError, UnicodeDecodeError) as exc:
                self.garbled(f"{self.source}: not an SBS line", str(exc)[:100])

    async def _listen(self) -> None:
        receiver = self
        heard = [time.monotonic()]

        class Protocol(asyncio.DatagramProtocol):
            def datagram_received(self, data: bytes, addr) -> None:
                msgs, bad = gdl90.messages(data)
                if bad:
                    receiver.garbled(f"{receiver.source}: GDL90 frame failed its CRC", "")
                if msgs:
                    heard[0] = time.monotonic()
                    receiver._ok()
                for msg in msgs:
                    try:
                        receiver._hand_on(gdl90.traffic(msg, heard[0]))
                    except ValueError as exc:
                        receiver.garbled(f"{receiver.source}: GDL90 message too short", str(exc))

        loop = asyncio.get_running_loop()
        while True:
            try:
                transport, _ = await loop.create_datagram_endpoint(
                    Protocol, local_addr=(self.source.host, self.source.port)
                )
                break
            except OSError as exc:
                self._fail(exc.strerror or str(exc))
                await asyncio.sleep(RETRY_S)
        try:
            while True:  # until cancelled
                await asyncio.sleep(RETRY_S)
                if time.monotonic() - heard[0] > SILENT_S:
                    self._fail(f"nothing heard for {SILENT_S:.0f} s")
        finally:
            transport.close()
