"""What a local 1090 MHz receiver sends, read into traffic reports (docs/receivers.md).

- **Beast** binary (readsb / dump1090 TCP 30005): ``beast_frames`` splits the
  stream into Mode S frames; ``ModeS`` decodes them with pyModeS.
- **SBS BaseStation** text (TCP 30003): ``ModeS.sbs`` reads one ``MSG`` line.

A Mode S transponder sends position and velocity in separate messages, as SBS
sends them on separate lines: ``ModeS`` keeps each address's latest velocity
and altitude and makes a ``Report`` when a position arrives.

The Beast framing is written here because pyModeS keeps its own parser private
to its command-line tool (``pyModeS.cli._source``); it is a byte-stuffing rule
and three lengths. No Mode S decoding is done here: that is pyModeS's.

Pure: bytes and text in, reports out. Units at the output: degrees, metres of
altitude above mean sea level, NED m/s.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import pyModeS

from fisra_companion.core.units import FPM, FT, KNOT

ESC = 0x1A
_BEAST_PAYLOAD = {0x31: 2, 0x32: 7, 0x33: 14}  # Mode A/C, Mode S short, Mode S long [bytes]
_BEAST_STATUS = 0x34
BEAST_HZ = 12e6  # the MLAT counter of dump1090 / readsb [ticks/s]
MAX_AGE_S = 5.0  # an older velocity or altitude is not joined to a new position


@dataclass(frozen=True)
class Report:
    """One position of one aircraft from a receiver."""

    icao: int  # 24-bit address
    lat_deg: float
    lon_deg: float
    alt_amsl_m: float | None  # None: no altitude known (taken as co-altitude)
    vel_ned: tuple[float, float, float] | None  # [m/s]; None: not known
    t_s: float  # the source's clock [s]
    source: str = ""  # "beast", "sbs", "gdl90"
    callsign: str = ""


def ned_velocity(gs_kt: float, track_deg: float, vrate_fpm: float) -> tuple[float, float, float]:
    """Ground speed [kt], true track [deg], vertical rate [ft/min, up] -> NED [m/s]."""
    gs, trk = gs_kt * KNOT, math.radians(track_deg)
    return (gs * math.cos(trk), gs * math.sin(trk), -vrate_fpm * FPM)


def beast_frames(buf: bytes) -> tuple[list[tuple[int, bytes]], bytes, int]:
    """Split Beast bytes into ``(MLAT ticks, Mode S frame)`` pairs.

    Returns the frames, the unparsed tail (an incomplete frame: prepend it to
    the next chunk) and how many bytes were skipped as garbage. Mode A/C and
    status frames are skipped silently. A 0x1a inside a frame is sent twice."""
    frames: list[tuple[int, bytes]] = []
    i, skipped, n = 0, 0, len(buf)
    while i < n:
        if buf[i] != ESC:
            i, skipped = i + 1, skipped + 1
            continue
        if i + 1 >= n:
            break
        kind = buf[i + 1]
        if kind == ESC:  # an escaped 0x1a outside a frame: noise
            i, skipped = i + 2, skipped + 2
            continue
        if kind == _BEAST_STATUS or kind not in _BEAST_PAYLOAD:
            j = _next_marker(buf, i + 2)
            if j < 0:
                break
            skipped += (j - i) if kind != _BEAST_STATUS else 0
            i = j
            continue
        body, j = _unescape(buf, i + 2, 7 + _BEAST_PAYLOAD[kind])
        if j < 0:
            break  # incomplete: wait for more bytes
        if body is None:  # another frame began inside this one: it was cut short
            skipped += j - i
            i = j
            continue
        if kind != 0x31:
            frames.append((int.from_bytes(body[:6], "big"), body[7:]))
        i = j
    return frames, buf[i:], skipped


def _next_marker(buf: bytes, i: int) -> int:
    """The index of the next unescaped 0x1a at or after ``i``; -1: not yet seen."""
    n = len(buf)
    while i < n:
        if buf[i] == ESC:
            if i + 1 >= n:
                return -1
            if buf[i + 1] != ESC:
                return i
            i += 2
        else:
            i += 1
    return -1


def _unescape(buf: bytes, i: int, length: int) -> tuple[bytes | None, int]:
    """``length`` unescaped bytes from ``i``: (body, next index); (None, j) if an
    unescaped marker at j cut the body; (None, -1) if the buffer ends first."""
    out = bytearray()
    n = len(buf)
    while len(out) < length:
        if i >= n:
            return None, -1
        b = buf[i]
        if b == ESC:
            if i + 1 >= n:
                return None, -1
            if buf[i + 1] != ESC:
                return None, i
            i += 1
        out.append(b)
        i += 1
    return bytes(out), i


@dataclass
class _Aircraft:
    vel: tuple[float, float, float] | None = None
    vel_t: float = -math.inf
    alt_m: float | None = None  # barometric [m]
    alt_t: float = -math.inf
    geo_minus_baro_m: float = 0.0
    callsign: str = ""


class ModeS:
    """Mode S / SBS traffic, one address at a time, into ``Report``s.

    Beast frames are decoded by a ``pyModeS.PipeDecoder``. It pairs the even and
    odd CPR positions of each address and gives no position until three pairs
    agree, which rejects phantoms but can take many seconds on a thin feed (the
    shared sample never gets there). So where ``reference()`` gives the
    receiver's own position, as the ownship's fix does for the service, a
    position is decoded from its one frame against it, as readsb does with a
    receiver location; pyModeS requires the reference within 180 NM, far beyond
    what a receiver hears of low traffic. Without one, ``flush`` releases at the
    end of a file what the pairing held.

    Altitudes are barometric; where the aircraft also reports its GNSS height
    difference (airborne velocity, ``geo_minus_baro``), it is added, since the
    ownship's height is GNSS."""

    def __init__(self, reference: Callable[[], tuple[float, float] | None] = lambda: None):
        self._pipe = pyModeS.PipeDecoder()
        self._aircraft: dict[int, _Aircraft] = {}
        self.reference = reference
        self.garbled = 0  # frames pyModeS could not use (bad CRC, bad length)
        self._held: list[tuple[dict, int, _Aircraft, float]] = []  # (result, address, state, t)

    def _state(self, icao: int) -> _Aircraft:
        ac = self._aircraft.get(icao)
        if ac is None:
            if len(self._aircraft) > 5000:  # a flood of addresses must not grow without bound
                self._aircraft.clear()
            ac = self._aircraft[icao] = _Aircraft()
        return ac

    def _position(self, icao, ac, t, lat, lon, source) -> Report | None:
        if not (isinstance(lat, float | int) and isinstance(lon, float | int)):
            return None
        vel = ac.vel if t - ac.vel_t <= MAX_AGE_S else None
        fresh = ac.alt_m is not None and t - ac.alt_t <= MAX_AGE_S
        alt = ac.alt_m + ac.geo_minus_baro_m if fresh else None
        return Report(icao, float(lat), float(lon), alt, vel, t, source, ac.callsign)

    def frame(self, frame: bytes, t_s: float) -> Report | None:
        """One Mode S frame (7 or 14 bytes) received at ``t_s``."""
        d = self._pipe.decode(frame.hex().upper(), timestamp=t_s)
        if "error" in d or d.get("crc_valid") is False:
            self.garbled += 1
            return None
        if d.get("df") not in (17, 18) or not d.get("icao"):
            return None  # only extended squitters carry positions
        icao = int(d["icao"], 16)
        ac = self._state(icao)
        tc = d.get("typecode") or 0
        if d.get("callsign"):
            ac.callsign = str(d["callsign"]).strip("_ ")
        if tc == 19:
            gs, trk, vr = d.get("groundspeed"), d.get("track"), d.get("vertical_rate")
            if None not in (gs, trk) and d.get("subtype") in (1, 2):  # ground velocity
                ac.vel, ac.vel_t = ned_velocity(gs, trk, vr or 0.0), t_s
            if isinstance(d.get("geo_minus_baro"), int | float):
                ac.geo_minus_baro_m = d["geo_minus_baro"] * FT
            return None
        if 9 <= tc <= 18 or 20 <= tc <= 22:  # airborne position, baro or GNSS height
            if isinstance(d.get("altitude"), int | float):
                alt = d["altitude"] * FT
                ac.alt_m = alt - ac.geo_minus_baro_m if tc >= 20 else alt
                ac.alt_t = t_s
            lat, lon = d.get("latitude"), d.get("longitude")
            if lat is None and (ref := self.reference()) is not None:
                local = pyModeS.decode(frame.hex().upper(), reference=ref)
                lat, lon = local.get("latitude"), local.get("longitude")
            elif lat is None:  # the pairing may fill it in later (``flush``)
                self._held.append((d, icao, _Aircraft(**vars(ac)), t_s))
            return self._position(icao, ac, t_s, lat, lon, "beast")
        return None

    def flush(self) -> list[Report]:
        """At the end of a recording: the positions the pairing held back, now
        released (pyModeS fills in the results it returned earlier)."""
        self._pipe.flush()
        held, self._held = self._held, []
        out = [self._position(icao, ac, t, d.get("latitude"), d.get("longitude"), "beast")
               for d, icao, ac, t in held]  # fmt: skip
        return [r for r in out if r is not None]

    def sbs(self, line: str, t_s: float) -> Report | None:
        """One SBS BaseStation line (``MSG,3,...``), received at ``t_s``.

        Raises ValueError naming the field for a line that is not SBS."""
        f = line.strip().split(",")
        if not f or f[0] != "MSG":
            if f and f[0] in ("SEL", "ID", "AIR", "STA", "CLK"):
                return None  # other BaseStation records: nothing to track
            raise ValueError(f"expected a BaseStation MSG line, got {line.strip()[:40]!r}")
        if len(f) < 17:
            raise ValueError(f"MSG line: expected 22 fields, got {len(f)}")
        try:
            icao = int(f[4], 16)
            kind = int(f[1])
            num = {k: float(f[k]) for k in (11, 12, 13, 14, 15, 16) if f[k].strip()}
        except ValueError:
            raise ValueError(
                "MSG line: expected a hex address and numbers in fields 11-16"
            ) from None
        if not 0 <= icao < 1 << 24:
            raise ValueError(f"MSG line: hex ident: expected 24 bits, got {f[4]}")
        ac = self._state(icao)
        if f[10].strip():
            ac.callsign = f[10].strip()
        if 11 in num:
            ac.alt_m, ac.alt_t = num[11] * FT, t_s
        if 12 in num and 13 in num:
            ac.vel, ac.vel_t = ned_velocity(num[12], num[13], num.get(16, 0.0)), t_s
        if kind == 3 and 14 in num and 15 in num:
            return self._position(icao, ac, t_s, num[14], num[15], "sbs")
        return None
