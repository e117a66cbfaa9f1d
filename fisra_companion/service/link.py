"""The service's MAVLink intake: what arrives on the link, parsed safely, with
traffic queued behind ownship and control messages, and replies only to the
autopilot's own addresses."""

from __future__ import annotations

import logging
import select
import time
from collections import deque
from collections.abc import Callable

from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.service.events import Counters
from fisra_companion.service.streams import MSG_IDS

log = logging.getLogger("fisra_companion.service")

_TRAFFIC_IDS = {MSG_IDS["ADSB_VEHICLE"], MSG_IDS["OBSTACLE_DISTANCE_3D"]}
_BACKLOG_MAX = 5000  # traffic datagrams held at most (10 s of 500 targets at 1 Hz)
_BATCH = 1000  # messages or datagrams per drain at most: never starve the housekeeping
# Traffic waits behind ownship messages at most this long [s, wall]. Unbounded, a
# companion that could not keep up (the SITL at 10x on a loaded machine) parsed its
# radar tracks 20 s of vehicle time late, and the RA cleared on a track that had vanished.
TRAFFIC_WAIT_S = 0.05


def is_traffic(data: bytes) -> bool:
    """Whether a datagram's first frame is a traffic report, from its header alone."""
    if len(data) >= 10 and data[0] == 0xFD:  # MAVLink 2: 24-bit id at bytes 7-9
        return (data[7] | data[8] << 8 | data[9] << 16) in _TRAFFIC_IDS
    return len(data) >= 6 and data[0] == 0xFE and data[5] in _TRAFFIC_IDS  # MAVLink 1


class Link:
    """Drains ``conn`` into ``handle(message, now)``. ``target()`` is the autopilot
    (system, component) once it is known, else None."""

    def __init__(self, conn, counters: Counters, handle: Callable, target: Callable):
        self.conn, self.counters, self.handle, self.target = conn, counters, handle, target
        self.backlog: deque = deque()  # (arrival [s], datagram, address) of traffic not yet parsed
        self.target_addrs: set = set()

    def drain(self, now: float) -> None:
        if isinstance(self.conn, mavutil.mavudp) and self.conn.udp_server:
            self._drain_udp(now)
            return
        for _ in range(_BATCH):
            try:
                m = self.conn.recv_msg()
            except Exception as exc:  # a malformed input must never stop the service
                self.counters.bad_data += 1
                log.debug("receive error: %s", exc)
                continue
            if m is None:
                return
            self.handle(m, now)

    def _drain_udp(self, now: float) -> None:
        """Datagrams one by one. A MAVLink frame never spans UDP datagrams, so the
        parser starts clean on each: a truncated or hostile datagram cannot swallow
        the next one. Replies go only to addresses that the autopilot spoke from."""
        sock = self.conn.port
        for _ in range(_BATCH):
            try:
                data, addr = sock.recvfrom(65535)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:
                log.debug("recvfrom: %s", exc)
                break
            arrived = time.monotonic()
            if is_traffic(data):
                if len(self.backlog) >= _BACKLOG_MAX:
                    self.backlog.popleft()
                    self.counters.reject("traffic backlog full: oldest report dropped")
                self.backlog.append((arrived, data, addr))
            else:
                self._overdue(arrived - TRAFFIC_WAIT_S, now)
                self._parse(data, addr, now)
        # Traffic waits behind ownship and control messages: a burst of hundreds of
        # ADS-B reports (~90 us each) must not delay the decision on a fix that comes
        # just after it. A slice at a time, while no new datagram is waiting, and
        # never past TRAFFIC_WAIT_S (``_overdue``).
        for k in range(len(self.backlog)):
            if k and k % 16 == 0 and select.select([sock], [], [], 0)[0]:
                return
            self._parse(*self.backlog.popleft()[1:], now)

    def _overdue(self, before: float, now: float) -> None:
        """Parse the traffic that arrived before ``before`` [s, monotonic], oldest first."""
        while self.backlog and self.backlog[0][0] < before:
            self._parse(*self.backlog.popleft()[1:], now)

    def _parse(self, data: bytes, addr, now: float) -> None:
        """One datagram, parsed on its own."""
        parser = self.conn.mav
        parser.buf, parser.buf_index = bytearray(), 0
        parser.expected_length = mav.HEADER_LEN_V1 + 2
        try:
            msgs = parser.parse_buffer(data) or []
        except Exception as exc:  # pymavlink raises on some malformed input
            self.counters.bad_data += 1
            log.debug("parse error: %s", exc)
            return
        for m in msgs:
            self.conn.post_message(m)
            self._reply_to(m, addr)
            self.handle(m, now)

    def _reply_to(self, m, addr) -> None:
        """Replies go to the autopilot's address(es) only; until it is known, to
        whoever sends an autopilot HEARTBEAT (we only send our heartbeat then)."""
        if m.get_type() == "BAD_DATA":
            return
        src = (m.get_srcSystem(), m.get_srcComponent())
        target = self.target()
        if target is None:
            ok = m.get_type() == "HEARTBEAT" and src[1] == mav.MAV_COMP_ID_AUTOPILOT1
        else:
            ok = src[0] == target[0]
            stale = [a for a in self.conn.clients if a not in self.target_addrs]
            for a in stale:  # the autopilot is known now: forget everybody else
                self.conn.clients.discard(a)
                self.conn.clients_last_alive.pop(a, None)
        if ok:
            if target is not None:
                self.target_addrs.add(addr)
            self.conn.clients.add(addr)
            self.conn.clients_last_alive[addr] = time.time()
