"""The service's MAVLink intake (``service.link``) on a real UDP socket: traffic waits
behind ownship messages, but only for a bounded time."""

from __future__ import annotations

import time

from mav import free_base_port, mav, mavutil

from fisra_companion.service.events import Counters
from fisra_companion.service.link import TRAFFIC_WAIT_S, Link


def test_traffic_waits_behind_ownship_messages_for_a_bounded_time():
    """A companion that cannot keep up: 150 fixes queued, each costing 2 ms (a
    decision), with a radar track after every tenth. The tracks may wait behind fixes
    that came after them, but no longer than TRAFFIC_WAIT_S: before, they waited for
    the whole batch, and behind the SITL at 10x, for 20 s of vehicle time."""
    port = free_base_port(1)
    rx = mavutil.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=255)
    tx = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=1, source_component=1)
    handled = []

    def handle(m, now):
        handled.append((m.get_type(), m.time_boot_ms))
        if m.get_type() == "GLOBAL_POSITION_INT":
            time.sleep(0.002)

    link = Link(rx, Counters(), handle, lambda: None)
    for k in range(150):
        tx.mav.global_position_int_send(100 * k, 0, 0, 0, 0, 0, 0, 0, 0)
        if k % 10 == 0:
            tx.mav.obstacle_distance_3d_send(100 * k, mav.MAV_DISTANCE_SENSOR_RADAR,
                                             mav.MAV_FRAME_BODY_FRD, 1, 500.0, 0.0, 0.0, 1.0, 741.0)  # fmt: skip
    time.sleep(0.2)  # all queued in the socket before the first drain
    link.drain(time.monotonic())
    fixes = [t for kind, t in handled if kind == "GLOBAL_POSITION_INT"]
    assert len(fixes) == 150 and sum(kind == "OBSTACLE_DISTANCE_3D" for kind, _ in handled) == 15
    # How many fixes sent after each track were handled before it:
    lag = [sum(k == "GLOBAL_POSITION_INT" and f > t for k, f in handled[:i])
           for i, (kind, t) in enumerate(handled) if kind == "OBSTACLE_DISTANCE_3D"]  # fmt: skip
    bound = TRAFFIC_WAIT_S / 0.002  # fixes in TRAFFIC_WAIT_S at 2 ms each: 25
    assert max(lag) <= bound + 5, lag
    assert max(lag) > 0, lag  # they did wait: the fixes go first
    rx.close()
    tx.close()
