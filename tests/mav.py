"""A minimal pymavlink ground station for tests, and process helpers."""

from __future__ import annotations

import os
import random
import subprocess
import time
from collections.abc import Iterable

os.environ.setdefault("MAVLINK20", "1")

from conftest import script
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.studies.demo import free_port_block


def free_base_port(count: int = 4) -> int:
    """A base port with ``count`` consecutive free UDP ports (a random place to start)."""
    return free_port_block(random.randint(20000, 50000), count)


def start(name: str, *args, **kw) -> subprocess.Popen:
    return subprocess.Popen(
        [script(name), *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


class Gcs:
    """Listens on a UDP port (udpin), like a GCS or companion the SITL sends to."""

    def __init__(self, port: int, sysid: int = 255, compid: int = 190, key: bytes | None = None):
        self.conn = mavutil.mavlink_connection(
            f"udpin:127.0.0.1:{port}",
            source_system=sysid,
            source_component=compid,
            dialect="ardupilotmega",
        )
        if key is not None:
            self.conn.setup_signing(key, sign_outgoing=True)
        self.target = None

    def wait(self, kind: str | list[str], timeout: float = 10.0, cond=None):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            m = self.conn.recv_match(type=kind, blocking=True, timeout=0.2)
            if m is not None and (cond is None or cond(m)):
                return m
        return None

    def connect(self, timeout: float = 10.0):
        hb = self.wait("HEARTBEAT", timeout)
        assert hb is not None, "no HEARTBEAT from the vehicle"
        self.target = (hb.get_srcSystem(), hb.get_srcComponent())
        return hb

    def command_int(
        self,
        cmd: int,
        p1=0.0,
        p2=0.0,
        p3=0.0,
        p4=0.0,
        x=0,
        y=0,
        z=0.0,
        frame=mav.MAV_FRAME_GLOBAL_RELATIVE_ALT,
    ):
        self.conn.mav.command_int_send(*self.target, frame, cmd, 0, 0, p1, p2, p3, p4, x, y, z)

    def command_long(self, cmd: int, *params: float):
        p = [*params, *[0.0] * (7 - len(params))]
        self.conn.mav.command_long_send(*self.target, cmd, 0, *p)

    def ack(self, cmd: int, timeout: float = 5.0):
        m = self.wait("COMMAND_ACK", timeout, cond=lambda a: a.command == cmd)
        return None if m is None else m.result

    def set_mode(self, mode: int) -> int | None:
        self.command_long(mav.MAV_CMD_DO_SET_MODE, mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, mode)
        return self.ack(mav.MAV_CMD_DO_SET_MODE)

    def request_streams(self, rate_hz: int = 10):
        self.conn.mav.request_data_stream_send(*self.target, mav.MAV_DATA_STREAM_ALL, rate_hz, 1)

    def close(self):
        self.conn.close()


def wait_bound(*ports: int, procs: Iterable[subprocess.Popen] = (), timeout: float = 60.0) -> None:
    """Until a process listens on each UDP port (a companion has started): what a
    peer sends before that is lost. A fixed sleep raced a slow start (1.2 s here).

    ``procs`` are the processes expected to bind: one that exits first fails at once
    with its stderr, rather than as a timeout. The timeout is generous because a
    start takes about 1 s idle but far longer on a loaded CI machine."""
    import socket

    end = time.monotonic() + timeout
    for port in ports:
        while True:
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                break  # taken: it listens
            finally:
                s.close()
            for p in procs:
                if p.poll() is not None:
                    err = p.stderr.read() if p.stderr else ""
                    raise AssertionError(
                        f"{p.args[0]} exited {p.returncode} before binding: {err[-500:]}"
                    )
            if time.monotonic() > end:
                raise AssertionError(f"nothing listens on UDP port {port} after {timeout} s")
            time.sleep(0.05)
