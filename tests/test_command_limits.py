"""Property: no command ever leaves the service outside the aircraft's limits,
whatever the (finite) geometry. Runs the real decision path and ArduPlane
profile of a Service, capturing what it would put on the wire."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from mav import free_base_port, mav

from fisra_companion.core.geo import Origin
from fisra_companion.fis import load_fis
from fisra_companion.formats.resources import shipped_fis
from fisra_companion.service.app import Service
from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.traffic import Track

CFG = ServiceConfig()
FIS = load_fis(shipped_fis())

finite = dict(allow_nan=False, allow_infinity=False)
intruder = st.tuples(
    st.floats(-1500, 1500, **finite), st.floats(-1500, 1500, **finite), st.floats(-300, 300, **finite),
    st.floats(-60, 60, **finite), st.floats(-60, 60, **finite), st.floats(-10, 10, **finite),
)  # fmt: skip


def fly_decisions(alt, speed, yaw, roll, climb, target_alt, intruders) -> list:
    """Five decisions of a fresh Service in GUIDED; the messages it would send."""
    svc = Service(f"udpin:127.0.0.1:{free_base_port(1)}", FIS, CFG)
    sent = []
    svc.send = sent.append
    svc.profile.send = sent.append
    try:
        svc.target = (1, 1)
        own = svc.own
        own.origin = Origin(-35.36, 149.16, 0.0)
        own.alt_m, own.airspeed_mps, own.yaw_rad, own.roll_rad = alt, speed, yaw, roll
        own.vel_ned = (speed * math.cos(yaw), speed * math.sin(yaw), -climb)
        own.target_ne, own.target_alt_m = (3000.0, 0.0), target_alt
        own.mode = CFG.guided_mode  # already GUIDED: the profile streams at once
        svc.profile.state, svc.profile.remembered_mode = "active", 10
        for k, (n, e, d, vn, ve, vd) in enumerate(intruders):
            svc.traffic.tracks[("radar", k)] = Track(
                ("radar", k), np.array([n, e, -alt + d]), np.array([vn, ve, vd]), 0.0
            )
        for step in range(5):
            own.vehicle_time_s = step * 0.1
            svc.decide(now=step * 1.0)  # 1 s apart in wall time: every kind may be sent
    finally:
        svc.conn.close()
    return [m for m in sent if m.get_type() == "COMMAND_INT"]


def check_limits(commands) -> None:
    for m in commands:
        if m.command == mav.MAV_CMD_GUIDED_CHANGE_HEADING:
            assert 0.0 <= m.param2 < 360.0 and math.isfinite(m.param2)
        elif m.command == mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE:
            assert m.z >= CFG.min_alt_m and math.isfinite(m.z)
        elif m.command == mav.MAV_CMD_GUIDED_CHANGE_SPEED:
            assert CFG.v_min_mps <= m.param2 <= CFG.v_max_mps


def test_a_head_on_threat_is_commanded_within_limits():
    # 400 m ahead, closing at 50 m/s, 10 m below, while the aircraft flies at 40 m/s (above v_max).
    cmds = fly_decisions(20.0, 40.0, 0.0, 0.0, 0.0, 5.0, [(400.0, 5.0, 10.0, -25.0, 0.0, 0.0)])
    kinds = {m.command for m in cmds}
    assert kinds == {
        mav.MAV_CMD_GUIDED_CHANGE_HEADING,
        mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE,
        mav.MAV_CMD_GUIDED_CHANGE_SPEED,
    }
    check_limits(cmds)


@settings(max_examples=150, deadline=None)
@given(
    alt=st.floats(0, 1000, **finite),
    speed=st.floats(5, 60, **finite),
    yaw=st.floats(-math.pi, math.pi, **finite),
    roll=st.floats(-1.2, 1.2, **finite),
    climb=st.floats(-15, 15, **finite),
    target_alt=st.floats(-200, 1500, **finite),
    intruders=st.lists(intruder, min_size=1, max_size=5),
)
def test_every_command_within_limits(alt, speed, yaw, roll, climb, target_alt, intruders):
    check_limits(fly_decisions(alt, speed, yaw, roll, climb, target_alt, intruders))
