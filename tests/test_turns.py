"""Turning traffic: the turn rate a track shows, the arc it predicts, and a
decision that alerts on a turn the straight line says will miss."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fisra_companion.core import turns
from fisra_companion.core.dynamics import Command, Limits, State
from fisra_companion.core.units import NMAC_HORIZONTAL_M, NMAC_VERTICAL_M
from fisra_companion.decision.avoidance import Avoidance
from fisra_companion.fis import load_fis
from fisra_companion.formats.resources import shipped_fis


def velocity(speed, heading_rad, climb=0.0):
    return np.array([speed * math.cos(heading_rad), speed * math.sin(heading_rad), -climb])


def test_the_arc_is_the_integrated_turn():
    pos, vel, rate = np.array([100.0, -50.0, -200.0]), velocity(30.0, 2.5, 1.0), math.radians(-4.0)
    p, v, t, dt = pos.copy(), vel.copy(), 0.0, 1e-3  # an independent Euler integration
    while t < 25.0 - 1e-9:
        heading = math.atan2(v[1], v[0]) + rate * dt
        v = velocity(30.0, heading, 1.0)
        p += v * dt
        t += dt
    got_p, got_v = turns.arc(pos, vel, rate, 25.0)
    assert got_p == pytest.approx(p, abs=0.1)
    assert got_v == pytest.approx(v, abs=1e-3)
    full = 2 * math.pi / abs(rate)  # one whole circle comes back, 1 m/s higher per second
    back, _ = turns.arc(pos, vel, rate, full)
    assert back == pytest.approx(pos + np.array([0, 0, -full]), abs=1e-6)
    straight, _ = turns.arc(pos, vel, 0.0, 10.0)
    assert straight == pytest.approx(pos + vel * 10.0)


def test_turn_rate_filters_to_the_rate_flown_and_wraps_north():
    rate, heading, v_prev = 0.0, math.radians(170.0), None
    for _ in range(30):  # 3 deg/s to the right, through 180 deg, reported each second
        v = velocity(40.0, heading)
        if v_prev is not None:
            rate = turns.turn_rate(v_prev, v, 1.0, rate)
        v_prev, heading = v, heading + math.radians(3.0)
    assert math.degrees(rate) == pytest.approx(3.0, abs=0.01)
    assert (
        turns.turn_rate(velocity(40, 0), velocity(40, 0), 1.0, rate) < rate
    )  # decays when straight
    assert (
        turns.turn_rate(velocity(2, 0), velocity(2, 1), 1.0, 0.1) == 0.0
    )  # too slow for a direction
    assert turns.turn_rate(velocity(40, 0), velocity(40, 1), 0.0, 0.1) == 0.0  # no time passed


def first_ra(pos, vel, rate, use_rate: bool) -> float | None:
    """When the decision first calls an RA, deciding each 0.5 s while the UAV flies
    straight north at 22 m/s and the intruder flies its arc (it avoids nothing)."""
    avoid = Avoidance(load_fis(shipped_fis()), 1)
    desired = Command(np.array([0.0]), np.array([150.0]), np.array([22.0]))
    for t in np.arange(0.0, 30.0, 0.5):
        own = State.from_arrays(p_n=[22.0 * t], p_e=[0.0], p_d=[-150.0], v_a=[22.0], psi=[0.0],
                                gamma=[0.0], phi=[0.0], phi_dot=[0.0])  # fmt: skip
        p, v = turns.arc(pos, vel, rate, t)
        d = avoid.decide(own, desired, np.zeros(1), Limits(), np.array([True]), p[None, None],
                         v[None, None], np.ones((1, 1), bool),
                         int_rate=np.array([[rate]]) if use_rate else None)  # fmt: skip
        assert d.level.shape == (1, 1)
        if d.level[0, 0] == 2:
            assert d.avoiding[0] and d.threat[0] == 0
            return float(t)
    return None


def test_a_turn_onto_the_uav_alerts_where_the_straight_line_misses():
    """A glider 600 m ahead and 350 m right, flying north and turning left at
    8 deg/s: its straight line passes 350 m abeam and is not closing, but it turns
    across the UAV's path in 25 s."""
    pos, vel, rate = np.array([600.0, 350.0, -150.0]), velocity(25.0, 0.0), math.radians(-8.0)
    t = np.arange(0.0, 40.0, 0.1)
    p = np.array([turns.arc(pos, vel, rate, x)[0] for x in t])
    miss = np.hypot(p[:, 0] - 22.0 * t, p[:, 1])
    assert miss.min() < NMAC_HORIZONTAL_M and abs(p[0, 2] + 150) < NMAC_VERTICAL_M
    cpa = t[miss.argmin()]
    seeing_the_turn = first_ra(pos, vel, rate, use_rate=True)
    straight = first_ra(pos, vel, rate, use_rate=False)
    assert seeing_the_turn is not None and cpa - seeing_the_turn >= 15.0, (seeing_the_turn, cpa)
    assert straight is None or straight - seeing_the_turn >= 5.0, (straight, seeing_the_turn)
    # Turning right, away from the UAV, no RA while it turns away; (it circles back
    # later, to pass 350 m abeam, inside the paper's 593 m DMOD: an RA then is due).
    away = first_ra(pos, vel, -rate, use_rate=True)
    assert away is None or away >= 20.0, away


def test_fast_time_radar_and_adsb_tracks_show_the_turn_flown():
    """An intruder circling 500 m ahead at 6 deg/s, seen by the ownship's radar (and
    by ADS-B in the second run): the perceived turn rate is the one flown."""
    from fisra_companion.core.sensing import AdsbConfig, RadarConfig
    from fisra_companion.fasttime.perception import SimulatedSensors

    rate, speed, centre = math.radians(6.0), 25.0, np.array([500.0, 0.0])
    radius = speed / rate
    active = np.ones((1, 2), bool)
    for radar in (True, False):
        sensors = SimulatedSensors(active & radar, active & (not radar), active, active,
                                   RadarConfig(), AdsbConfig(), seed=0)  # fmt: skip
        for t in np.arange(0.0, 30.0, 0.1):
            psi = rate * t  # flying north at t = 0, on the circle's west side
            n, e = centre + radius * np.array([math.sin(psi), -math.cos(psi)])
            s = State.from_arrays(p_n=[[0.0, n]], p_e=[[0.0, e]], p_d=-300.0, v_a=[[22.0, speed]],
                                  psi=[[0.0, psi]], gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip
            _, _, seen, perceived = sensors.perceive(float(t), s)
        assert seen[0, 0, 1]
        assert math.degrees(perceived[0, 0, 1]) == pytest.approx(6.0, abs=0.3), radar


def test_a_circling_intruder_out_of_view_is_coasted_on_its_circle():
    """The recorded gliders' NMACs: the UAV passes a glider circling in its thermal,
    the glider leaves the radar's view, and a straight-line coast puts it hundreds of
    metres away from where it circles. Coasted on its arc, the track stays where the
    glider is."""
    from fisra_companion.core.sensing import AdsbConfig, RadarConfig
    from fisra_companion.fasttime.perception import SimulatedSensors

    rate, speed, centre = math.radians(6.0), 25.0, np.array([500.0, 0.0])
    radius = speed / rate
    active = np.ones((1, 2), bool)
    none = np.zeros((1, 2), bool)
    sensors = SimulatedSensors(active, none, none, active, RadarConfig(), AdsbConfig(), seed=0)
    errors = []
    for t in np.arange(0.0, 50.0, 0.1):
        psi = rate * t
        n, e = centre + radius * np.array([math.sin(psi), -math.cos(psi)])
        own_psi = 0.0 if t < 30.0 else math.pi  # then the glider is behind, out of view
        s = State.from_arrays(p_n=[[0.0, n]], p_e=[[0.0, e]], p_d=-300.0, v_a=[[22.0, speed]],
                              psi=[[own_psi, psi]], gamma=0.0, phi=0.0, phi_dot=0.0)  # fmt: skip
        pos, _, seen, _ = sensors.perceive(float(t), s)
        if t >= 30.0:
            assert seen[0, 0, 1], t  # kept: predicted out of view
            errors.append(math.hypot(pos[0, 0, 1, 0] - n, pos[0, 0, 1, 1] - e))
    assert max(errors) < 40.0, max(errors)  # 20 s coasted, 120 deg of the circle
    # The straight line from the same last update ends far from the glider (the tracks
    # are per observer, here aircraft 0 of encounter 0, and target).
    age = t - sensors.radar_t[0, 1]
    line = sensors.radar_pos[0, 1] + sensors.radar_vel[0, 1] * age
    assert age > 19.0 and math.hypot(line[0] - n, line[1] - e) > 300.0
    straight = turns.coast(np.zeros(3), velocity(speed, 0.0), 0.0, 20.0)[0]
    assert straight == pytest.approx([speed * 20.0, 0.0, 0.0])  # below the turn rate: a line
