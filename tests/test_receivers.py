"""The companion's own traffic receivers: Beast and SBS over TCP, GDL90 over UDP.

The pure readers are checked against independent references: pyModeS's own
Beast parser on the shared dump1090 sample, and the worked examples of the
GDL 90 specification. The service is a real fisra-companion process, fed its
ownship over MAVLink and traffic over real sockets."""

from __future__ import annotations

import math
import socket
import threading
import time

import pytest
from conftest import REFERENCE
from mav import free_base_port
from test_hardening import _LAT0, _LON0, adsb, feed, listening, stats, stop

from fisra_companion.formats import gdl90
from fisra_companion.formats.adsb import ModeS, beast_frames
from fisra_companion.service.receivers import parse_source

BEAST = REFERENCE / "recorded" / "dump1090" / "sample_dump1090.bin"


# --- the readers ------------------------------------------------------------------------


def test_beast_frames_equal_pymodes_own_parser_in_any_chunking():
    from pyModeS.cli._source import _parse_beast_buffer  # independent, private to its CLI

    data = BEAST.read_bytes()
    theirs, _ = _parse_beast_buffer(data)
    ours, tail, skipped = beast_frames(data)
    assert [(t, f.hex().upper()) for t, f in ours] == theirs and len(ours) == 239
    assert tail == b"" and skipped == 0
    for size in (1, 7, 100):  # a TCP stream arrives in pieces
        got, rest = [], b""
        for k in range(0, len(data), size):
            frames, rest, skipped = beast_frames(rest + data[k : k + size])
            got += frames
            assert skipped == 0
        assert got == ours


def test_beast_escapes_and_garbage():
    frame = bytes.fromhex("8D48520A58C38118524B549E1B08")
    ticks = (0x1A1A).to_bytes(6, "big")  # two 0x1a bytes in the timestamp: sent doubled
    wire = b"\x1a\x33" + ticks.replace(b"\x1a", b"\x1a\x1a") + b"\x1a\x1a" + frame
    frames, tail, skipped = beast_frames(b"noise" + wire + b"\x1a\x33\x00\x01" + wire)
    assert frames == [(0x1A1A, frame), (0x1A1A, frame)] and tail == b""
    assert skipped == 5 + 4  # the noise, and the frame cut short by the next marker


def test_beast_sample_decodes_to_the_airliner_with_its_velocity():
    frames = beast_frames(BEAST.read_bytes())[0]
    paired = ModeS()  # no receiver position: the pairing holds positions till the end
    assert not [f for t, f in frames if paired.frame(f, t / 12e6)]
    held = paired.flush()
    here = ModeS(lambda: (43.6, 1.4))  # a receiver near Toulouse: each frame decodes at once
    local = [r for t, f in frames if (r := here.frame(f, t / 12e6))]
    assert len(local) == len(held) == 4 and {r.icao for r in local} == {0x48520A}
    for a, b in zip(local, held, strict=True):  # a pair dates both frames at the newer one
        assert (a.lat_deg, a.lon_deg) == pytest.approx((b.lat_deg, b.lon_deg), abs=0.02)
    # Decoded one frame at a time, the positions fly the reported velocity: 203 m/s at 354 deg.
    north = (local[-1].lat_deg - local[0].lat_deg) * 111_200
    east = (local[-1].lon_deg - local[0].lon_deg) * 111_200 * math.cos(math.radians(43.65))
    dt = local[-1].t_s - local[0].t_s
    assert math.hypot(north, east) / dt == pytest.approx(395 * 1852 / 3600, rel=0.05)
    assert math.degrees(math.atan2(east, north)) % 360 == pytest.approx(354, abs=3)
    r = local[1]  # the last is 5.4 s after the last velocity: it goes without one
    assert local[-1].vel_ned is None
    assert 43.6 < r.lat_deg < 43.7 and 1.2 < r.lon_deg < 1.25
    assert r.alt_amsl_m == pytest.approx((38000 + 250) * 0.3048)  # baro + geo_minus_baro
    north, east, _ = r.vel_ned
    assert math.hypot(north, east) == pytest.approx(395 * 1852 / 3600, rel=1e-6)
    assert math.degrees(math.atan2(east, north)) % 360 == pytest.approx(353.76, abs=0.01)
    assert here.garbled == 0
    bad = bytearray(next(f for _, f in frames if f[0] == 0x8D))  # an extended squitter
    bad[6] ^= 0xFF
    assert here.frame(bytes(bad), 0.0) is None and here.garbled == 1


def test_gdl90_reads_the_specification_examples():
    # §2.2.4: a heartbeat, framed, ends in the CRC bytes b3 8b.
    assert gdl90.frame(bytes.fromhex("008141dbd00802")).hex() == "7e008141dbd00802b38b7e"
    # §3.5.4: a traffic report, and what the specification says it means.
    msg = bytes.fromhex("1400ab45491fef15a889780f09a907b00120014e38323556202020" + "00")
    r = gdl90.traffic(msg, 0.0)
    assert r.icao == 0xAB4549 and r.callsign == "N825V"
    assert r.lat_deg == pytest.approx(44.90708, abs=2.2e-5)  # 1 LSB
    assert r.lon_deg == pytest.approx(-122.99488, abs=2.2e-5)
    assert r.alt_amsl_m == pytest.approx(5000 * 0.3048)
    north, east, down = r.vel_ned
    assert math.hypot(north, east) == pytest.approx(123 * 1852 / 3600)
    assert math.degrees(math.atan2(east, north)) == pytest.approx(45.0)
    assert -down == pytest.approx(64 * 0.3048 / 60)
    wire = gdl90.frame(msg)
    assert gdl90.messages(wire + wire) == ([msg, msg], 0)
    garbled = wire[:10] + bytes([wire[10] ^ 1]) + wire[11:]
    assert gdl90.messages(garbled) == ([], 1)
    with pytest.raises(ValueError, match="expected 28 bytes"):
        gdl90.traffic(msg[:20], 0.0)


def test_sbs_lines_and_their_errors():
    modes = ModeS()
    assert modes.sbs(sbs_velocity(0xABC123, 100, 90, -500), 0.0) is None  # no position yet
    r = modes.sbs(sbs_position(0xABC123, 45.0, 7.0, 1500), 1.0)
    assert (r.icao, r.lat_deg, r.lon_deg) == (0xABC123, 45.0, 7.0)
    assert r.alt_amsl_m == pytest.approx(1500 * 0.3048)
    assert r.vel_ned == pytest.approx((0.0, 100 * 1852 / 3600, 500 * 0.3048 / 60), abs=1e-9)
    later = modes.sbs(sbs_position(0xABC123, 45.0, 7.0, 1500), 10.0)
    assert later.vel_ned is None  # a 9 s old velocity is not joined to it
    for bad, why in (("hello", "expected a BaseStation MSG line"), ("MSG,3,1", "expected 22 fields"),
                     (sbs_position(0xABC123, 45, 7, 1500).replace("ABC123", "XYZ"), "hex address")):  # fmt: skip
        with pytest.raises(ValueError, match=why):
            modes.sbs(bad, 0.0)


def test_receiver_urls():
    assert str(parse_source("beast://127.0.0.1")) == "beast://127.0.0.1:30005"
    assert str(parse_source("sbs://radio.local:30103")) == "sbs://radio.local:30103"
    assert str(parse_source("gdl90://")) == "gdl90://0.0.0.0:4000"
    for bad, why in (("udp://x", "expected beast://"), ("sbs://h:p", "a port number"),
                     ("beast://:30005", "a host"), ("gdl90://:0", "1..65535")):  # fmt: skip
        with pytest.raises(ValueError, match=why):
            parse_source(bad)


# --- the service, over real sockets --------------------------------------------------------


def sbs_position(icao: int, lat: float, lon: float, alt_ft: float) -> str:
    stamp = "2026/12/17,12:00:00.000,2026/12/17,12:00:00.000"
    return f"MSG,3,1,1,{icao:06X},1,{stamp},,{alt_ft:.0f},,,{lat:.6f},{lon:.6f},,,0,0,0,0\r\n"


def sbs_velocity(icao: int, gs_kt: float, track_deg: float, vr_fpm: float) -> str:
    stamp = "2026/12/17,12:00:00.000,2026/12/17,12:00:00.000"
    return (
        f"MSG,4,1,1,{icao:06X},1,{stamp},,,{gs_kt:.1f},{track_deg:.1f},,,{vr_fpm:.0f},,0,0,0,0\r\n"
    )


class TcpFeed:
    """A receiver's TCP port (like readsb's 30003 / 30005): sends what it is given
    to every connected client."""

    def __init__(self):
        self.server = socket.create_server(("127.0.0.1", 0))
        self.port = self.server.getsockname()[1]
        self.clients: list[socket.socket] = []
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self):
        while True:
            try:
                c, _ = self.server.accept()
            except OSError:
                return
            self.clients.append(c)

    def send(self, data: bytes):
        for c in list(self.clients):
            try:
                c.sendall(data)
            except OSError:
                self.clients.remove(c)

    def close(self):
        self.server.close()
        for c in self.clients:
            c.close()


def _head_on(t: float) -> tuple[float, float]:
    """An intruder 700 m north of the ownship at t = 0, flying south at 30 m/s:
    its latitude and longitude."""
    return _LAT0 + (700.0 - 30.0 * t) / 111_320, _LON0


def test_one_aircraft_heard_on_sbs_gdl90_and_adsb_vehicle_is_one_track_and_is_avoided(tmp_path):
    sbs, icao = TcpFeed(), 0x3C6444
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    gdl_port = free_base_port(1)
    alt_ft = (584 + 300) / 0.3048

    def each(ap, t):
        lat, lon = _head_on(t)
        sbs.send(
            (
                sbs_velocity(icao, 30 / 0.514444, 180, 0) + sbs_position(icao, lat, lon, alt_ft)
            ).encode()
        )
        udp.sendto(
            gdl90.traffic_frame(icao, lat, lon, alt_ft, 30 / 0.514444, 180, 0, "GDL"),
            ("127.0.0.1", gdl_port),
        )
        adsb(ap, icao, north_m=700.0 - 30.0 * t, vn=-30.0)  # the autopilot's copy

    try:
        evs, st, _, _ = feed(tmp_path, 6.0, each, "--receiver", f"sbs://127.0.0.1:{sbs.port}",
                           "--receiver", f"gdl90://127.0.0.1:{gdl_port}")  # fmt: skip
    finally:
        sbs.close()
    rejected = st["counters"]["rejected"]
    assert st["tracks"] == 1, st
    assert not [k for k in rejected if "does not fit" in k], rejected
    assert [e for e in evs if e["event"] == "ra"], "no RA on the head-on"


@pytest.mark.parametrize("kind", ["sbs", "gdl90"])
def test_each_receiver_alone_brings_the_ra(tmp_path, kind):
    icao, alt_ft = 0x3C6445, (584 + 300) / 0.3048
    tcp = TcpFeed() if kind == "sbs" else None
    udp, port = socket.socket(socket.AF_INET, socket.SOCK_DGRAM), free_base_port(1)

    def each(ap, t):
        lat, lon = _head_on(t)
        if tcp:
            tcp.send(
                (sbs_velocity(icao, 58.3, 180, 0) + sbs_position(icao, lat, lon, alt_ft)).encode()
            )
        else:
            udp.sendto(
                gdl90.traffic_frame(icao, lat, lon, alt_ft, 58.3, 180, 0), ("127.0.0.1", port)
            )

    url = f"sbs://127.0.0.1:{tcp.port}" if tcp else f"gdl90://127.0.0.1:{port}"
    try:
        evs, st, _, _ = feed(tmp_path, 5.0, each, "--receiver", url)
    finally:
        if tcp:
            tcp.close()
    assert st["tracks"] == 1, st
    assert set(st["counters"]["rejected"]) <= {f"{kind}: no ownship fix yet"}, st
    ra = [e for e in evs if e["event"] == "ra"]
    assert ra and ra[0]["threat"] == f"{icao:06X}", evs


def test_the_beast_sample_over_tcp_is_one_track_validated_like_adsb_vehicle(tmp_path):
    """The dump1090 sample replayed in ten pieces over 6 s, with the ownship near
    Toulouse under the airliner: tracked once. Its 203 m/s is beyond small-UAS
    traffic, so its velocity is estimated from positions, as an ADSB_VEHICLE
    report's would be."""
    tcp, data = TcpFeed(), BEAST.read_bytes()
    pieces = [data[k * len(data) // 10 : (k + 1) * len(data) // 10] for k in range(10)]
    try:
        p, ap, log, _ = listening(tmp_path, "--receiver", f"beast://127.0.0.1:{tcp.port}")
        end = time.monotonic() + 10
        while not tcp.clients and time.monotonic() < end:
            time.sleep(0.05)
        assert tcp.clients, "the companion did not connect to the Beast port"
        for k in range(80):
            if k % 10 == 0:
                ap.heartbeat()
            ap.position(1000 + 100 * k, lat=43.65, lon=1.23)
            if k % 6 == 5 and pieces:
                tcp.send(pieces.pop(0))
            ap.messages(0.1)
        assert p.poll() is None
        assert stop(p)[0] == 0
    finally:
        tcp.close()
    st = stats(log)
    assert st["tracks"] == 1, st
    assert st["counters"]["rejected"].get(
        "beast: velocity not plausible: estimated from positions"
    ), st


def test_a_dead_and_a_garbled_receiver_are_logged_once_and_the_service_keeps_avoiding(tmp_path):
    garbage = TcpFeed()
    dead = free_base_port(1)  # nobody listens on this TCP port either

    def each(ap, t):
        garbage.send(b"\x00\xffnot a receiver\r\n")
        adsb(ap, 0x3C6446, north_m=700.0 - 30.0 * t, vn=-30.0)

    try:
        evs, st, err, _ = feed(tmp_path, 6.0, each, "--receiver", f"beast://127.0.0.1:{dead}",
                             "--receiver", f"sbs://127.0.0.1:{garbage.port}")  # fmt: skip
    finally:
        garbage.close()
    assert err.count(f"receiver beast://127.0.0.1:{dead}") == 1, err
    key = f"sbs://127.0.0.1:{garbage.port}: not an SBS line"
    assert st["counters"]["rejected"].get(key, 0) >= 20, st
    assert err.count(key) == 1, err
    assert [e for e in evs if e["event"] == "ra"], "no RA while the receivers failed"
