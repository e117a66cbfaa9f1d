"""GDL90, as Stratux and uAvionix receivers send it on UDP port 4000 (docs/receivers.md).

After the GDL 90 Data Interface Specification (560-1058-00 Rev A): each message
is framed by 0x7e flags, 0x7d escapes a 0x7e or 0x7d inside (that byte XOR
0x20), and two CRC-16 bytes (least significant first) close it. Only the
Traffic Report (message 20) carries traffic; the rest is skipped.

Written by hand: no maintained Python package reads GDL90. Pure: bytes in,
``adsb.Report`` out; ``traffic_frame`` writes one, for tests and tools.
"""

from __future__ import annotations

import math

from fisra_companion.core.units import FPM, FT, KNOT
from fisra_companion.formats.adsb import Report

FLAG, ESCAPE = 0x7E, 0x7D
TRAFFIC = 20
_LATLON = 180.0 / (1 << 23)  # [deg] per count of the 24-bit signed lat/lon
_TRACK = 360.0 / 256.0  # [deg] per count


def _crc_table() -> list[int]:
    table = []
    for i in range(256):
        crc = i << 8
        for _ in range(8):
            crc = ((crc << 1) ^ (0x1021 if crc & 0x8000 else 0)) & 0xFFFF
        table.append(crc)
    return table


_TABLE = _crc_table()


def crc(msg: bytes) -> int:
    """The GDL90 frame check (the specification's §2.2.3 algorithm)."""
    c = 0
    for b in msg:
        c = (_TABLE[c >> 8] ^ (c << 8) ^ b) & 0xFFFF
    return c


def frame(msg: bytes) -> bytes:
    """One message (id and data) as it goes on the wire."""
    c = crc(msg)
    body = msg + bytes((c & 0xFF, c >> 8))
    out = bytearray([FLAG])
    for b in body:
        if b in (FLAG, ESCAPE):
            out += bytes((ESCAPE, b ^ 0x20))
        else:
            out.append(b)
    out.append(FLAG)
    return bytes(out)


def messages(buf: bytes) -> tuple[list[bytes], int]:
    """The CRC-valid messages of a datagram, and how many frames failed the check."""
    good, bad = [], 0
    for part in buf.split(bytes((FLAG,))):
        if not part:
            continue
        raw = bytearray()
        it = iter(part)
        for b in it:
            raw.append((next(it, 0) ^ 0x20) if b == ESCAPE else b)
        if len(raw) < 3 or crc(bytes(raw[:-2])) != raw[-2] | raw[-1] << 8:
            bad += 1
            continue
        good.append(bytes(raw[:-2]))
    return good, bad


def _signed(value: int, bits: int) -> int:
    return value - (1 << bits) if value & (1 << (bits - 1)) else value


def traffic(msg: bytes, t_s: float) -> Report | None:
    """A Traffic Report (id 20, 28 bytes) as a ``Report``; None for other messages
    and for traffic on the ground. Raises ValueError for a short report."""
    if not msg or msg[0] != TRAFFIC:
        return None
    if len(msg) < 28:
        raise ValueError(f"traffic report: expected 28 bytes, got {len(msg)}")
    icao = int.from_bytes(msg[2:5], "big")
    lat = _signed(int.from_bytes(msg[5:8], "big"), 24) * _LATLON
    lon = _signed(int.from_bytes(msg[8:11], "big"), 24) * _LATLON
    ddd = msg[11] << 4 | msg[12] >> 4
    misc = msg[12] & 0x0F
    if not misc & 0x08:
        return None  # on the ground
    alt = None if ddd == 0xFFF else (ddd * 25 - 1000) * FT  # pressure altitude
    hhh = msg[14] << 4 | msg[15] >> 4
    vvv = (msg[15] & 0x0F) << 8 | msg[16]
    vel = None
    if hhh != 0xFFF and misc & 0x03 == 0x01:  # a true track (not a heading): the ground path
        trk = math.radians(msg[17] * _TRACK)
        climb = 0.0 if vvv == 0x800 else _signed(vvv, 12) * 64 * FPM
        vel = (hhh * KNOT * math.cos(trk), hhh * KNOT * math.sin(trk), -climb)
    callsign = msg[19:27].decode("ascii", "replace").strip()
    return Report(icao, lat, lon, alt, vel, t_s, "gdl90", callsign)


def traffic_frame(icao: int, lat_deg: float, lon_deg: float, alt_ft: float, gs_kt: float,
                  track_deg: float, vrate_fpm: float, callsign: str = "") -> bytes:  # fmt: skip
    """A framed Traffic Report of an airborne aircraft with a true track."""

    def s24(x: float) -> bytes:
        return (round(x / _LATLON) & 0xFFFFFF).to_bytes(3, "big")

    ddd = max(0, min(0xFFE, round((alt_ft + 1000) / 25)))
    hhh = max(0, min(0xFFE, round(gs_kt)))
    vvv = max(-510, min(510, round(vrate_fpm / 64))) & 0xFFF
    msg = bytes((TRAFFIC, 0)) + icao.to_bytes(3, "big") + s24(lat_deg) + s24(lon_deg)
    msg += bytes((ddd >> 4, (ddd & 0x0F) << 4 | 0x09, 0xA9, hhh >> 4, (hhh & 0x0F) << 4 | vvv >> 8))
    msg += bytes((vvv & 0xFF, round(track_deg % 360 / _TRACK) % 256, 1))
    msg += callsign.encode("ascii")[:8].ljust(8) + b"\x00"
    return frame(msg)
