"""Wind: a steady air-mass motion over the ground, and an aircraft seen over the ground.

Frames and units: NED metres and m/s, radians. A wind vector is the velocity of
the air over the ground, (north, east) [m/s], so it points where the wind blows
TO; scenario files give where it blows FROM, as a METAR does (SPEC §3). An
aircraft's state stays air-relative (``v_a``, ``psi``, ``gamma``); its ground
velocity is its air velocity plus the wind (``V_g = V_a + W``).

The decision logic reasons over the ground: what it predicts and commands is a
ground track. ``over_ground`` gives it the ownship as it moves over the ground
(speed, course and flight-path angle of the ground velocity), and ``ground_frame``
carries its commands and limits there, with the offset that takes its commanded
airspeed back into the air.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from fisra_companion.core.dynamics import Command, Limits, State
from fisra_companion.core.units import DEG


def wind_ne(speed_mps, from_deg) -> np.ndarray:
    """The wind vector (north, east) [m/s] of a wind blowing FROM ``from_deg``
    (true, clockwise from north) at ``speed_mps``; shape (..., 2)."""
    to = np.asarray(from_deg, dtype=float) * DEG + np.pi
    speed = np.asarray(speed_mps, dtype=float)
    return np.stack([speed * np.cos(to), speed * np.sin(to)], -1)


def ground_velocity(state: State, wind: np.ndarray | None) -> np.ndarray:
    """NED ground velocity [m/s], shape (..., 3): the air velocity plus ``wind``
    (..., 2), or the air velocity alone where ``wind`` is None."""
    vel = state.velocity_ned()
    if wind is None:
        return vel
    vel[..., :2] += wind
    return vel


def over_ground(own: State, ground_vel: np.ndarray) -> State:
    """``own`` with ``v_a``, ``psi`` and ``gamma`` of its ground velocity (..., 3):
    the speed over the ground (3-D), the course and the flight-path angle over the
    ground. Position and attitude (roll) are unchanged."""
    speed = np.maximum(np.sqrt((ground_vel * ground_vel).sum(-1)), 1.0)
    return replace(
        own,
        v_a=speed,
        psi=np.arctan2(ground_vel[..., 1], ground_vel[..., 0]),
        gamma=np.arcsin(np.clip(-ground_vel[..., 2] / speed, -1.0, 1.0)),
    )


def ground_frame(
    own: State, desired: Command, limits: Limits, ground_vel: np.ndarray
) -> tuple[State, Command, Limits, np.ndarray]:
    """The decision's inputs over the ground: ``own`` moving with ``ground_vel``
    (``over_ground``), and ``desired``'s airspeed and the limits' speed bounds raised
    by the speed offset, ground speed minus airspeed (along-track wind to first order:
    a resolution asks for a change of speed, and the wind adds the same to any). The
    offset (N,) is returned, to take the commanded airspeed back into the air, and
    for the decision's predictions: a climb comes out of the airspeed, not the ground
    speed (``core.resolution.command_velocity``).

    As the wind falls to nothing the frame becomes the air's, and the decision the
    calm one: nothing in it switches on at some wind."""
    over = over_ground(own, ground_vel)
    offset = over.v_a - own.v_a
    over_limits = replace(limits, v_min_mps=limits.v_min_mps + offset,
                          v_max_mps=limits.v_max_mps + offset)  # fmt: skip
    return over, replace(desired, va_c=desired.va_c + offset), over_limits, offset
