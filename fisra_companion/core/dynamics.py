"""Fixed-wing point-mass dynamics with its inner PD loops (paper eq. 7-15).

Frames and units: positions are NED [m] relative to the scenario origin,
``p_d`` is down (height ``h = -p_d``), angles are radians, speeds m/s.
The state is air-relative; a steady wind (``step``'s ``wind``, the air's
velocity over the ground) adds to the position's rate: ``V_g = V_a + W``
(``core/wind.py``). Without one, ground speed equals airspeed.

Integrator: semi-implicit (symplectic) Euler with a fixed step. Each step
first advances the attitude/speed states from the control laws (eq. 11-15),
then the position with the *new* speed and angles (eq. 7-10). It is
first-order like explicit Euler but stays stable for the stiff roll loop at
the default dt = 0.05 s, needs one evaluation per step, and (because every
operation is elementwise) gives bit-identical results whether one aircraft or
ten thousand are stepped together.

Every function is pure and elementwise: arrays of any common shape work,
``(n_aircraft,)`` or ``(n_encounters, n_aircraft)``.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.units import DEG, G


@dataclass(frozen=True)
class Gains:
    """Inner-loop gains of eq. 11-15 (floats, or arrays broadcastable to the state:
    one per aircraft). The defaults give a well-damped response for a 15-35 m/s
    small fixed-wing (see docs/dynamics.md for the step tests); an aircraft profile
    (``formats/aircraft.py``) fits them to a real autopilot's recorded responses."""

    k_h: float = 0.3  # altitude error -> climb-rate demand, eq. 11 [1/s]
    k_gamma: float = 2.0  # flight-path-angle loop, eq. 12 [1/s]
    k_psi: float = 0.6  # heading error -> turn-rate demand, eq. 14 [1/s]
    k_va: float = 0.3  # airspeed loop, eq. 13 [1/s]
    kp_phi: float = 12.0  # roll PD proportional gain, eq. 15 [1/s^2]
    kd_phi: float = 6.0  # roll PD derivative gain, eq. 15 [1/s]
    # The share of the speed loop's demand for kinetic energy, V dV/dt / g [m/s], that
    # is taken from the climb limit: a total-energy controller (ArduPilot's TECS)
    # climbs slower while it accelerates. 0: climb and speed independent.
    energy_share: float = 0.0
    # The airspeed at which eq. 14's turn-rate demand holds [m/s]. At other speeds the
    # same bank is demanded for the same heading error, so the turn is faster when
    # slower, as ArduPlane's heading controller flies it. 0: eq. 14 as the paper has
    # it (the turn rate independent of speed).
    heading_speed_ref_mps: float = 0.0
    # The share of the coordinated turn rate g tan(phi) / V that the heading shows
    # (eq. 10). A real ArduPlane turns at about 0.7 of it for its bank; the bank the
    # heading loop demands grows to match. 1: the paper's coordinated turn.
    turn_efficiency: float = 1.0


@dataclass(frozen=True)
class Limits:
    """Performance limits per aircraft (floats or arrays broadcastable to the state)."""

    v_min_mps: np.ndarray | float = 15.0
    v_max_mps: np.ndarray | float = 35.0
    bank_max_rad: np.ndarray | float = 45.0 * DEG
    gamma_max_rad: np.ndarray | float = 15.0 * DEG
    climb_max_mps: np.ndarray | float = 8.0
    # The speed loop's acceleration and deceleration [m/s^2]: thrust and drag bound
    # them on a real aircraft (the point mass of the paper has no bound).
    accel_max_mps2: np.ndarray | float = np.inf
    decel_max_mps2: np.ndarray | float = np.inf


@dataclass(frozen=True)
class State:
    """Aircraft state y = [p_n p_e p_d V_a psi gamma phi phi_dot] (paper §2.3)."""

    p_n: np.ndarray  # north [m]
    p_e: np.ndarray  # east [m]
    p_d: np.ndarray  # down [m]
    v_a: np.ndarray  # airspeed [m/s]
    psi: np.ndarray  # heading, (-pi, pi] [rad]
    gamma: np.ndarray  # flight-path angle, up positive [rad]
    phi: np.ndarray  # roll, right wing down positive [rad]
    phi_dot: np.ndarray  # roll rate [rad/s]

    @classmethod
    def from_arrays(cls, **arrays) -> State:
        """Build a state, broadcasting every field to a common float64 shape."""
        names = [f.name for f in fields(cls)]
        values = np.broadcast_arrays(*(np.asarray(arrays[n], dtype=float) for n in names))
        return cls(**{n: np.array(v) for n, v in zip(names, values, strict=True)})

    @property
    def h(self) -> np.ndarray:
        """Height above the origin, up positive [m]."""
        return -self.p_d

    def velocity_ned(self) -> np.ndarray:
        """NED velocity [m/s], shape (..., 3), with SPEC §6 erratum 1 applied (eq. 21)."""
        return velocity_ned(self.v_a, self.psi, self.gamma)

    def take(self, index) -> State:
        """The sub-state at ``index`` (any numpy index)."""
        return replace(self, **{f.name: getattr(self, f.name)[index] for f in fields(self)})


@dataclass(frozen=True)
class Command:
    """Commanded [psi^c h^c V_a^c] given to the inner loops."""

    psi_c: np.ndarray  # heading [rad]
    h_c: np.ndarray  # height, up positive [m]
    va_c: np.ndarray  # airspeed [m/s]


COMMAND_FIELDS = tuple(f.name for f in fields(Command))


def velocity_ned(v_a, psi, gamma) -> np.ndarray:
    """NED velocity [m/s] of eq. 21 as corrected by erratum 1, shape (..., 3)."""
    horizontal = v_a * np.cos(gamma)
    return np.stack([horizontal * np.cos(psi), horizontal * np.sin(psi), -v_a * np.sin(gamma)], -1)


def step(
    state: State,
    cmd: Command,
    limits: Limits,
    gains: Gains,
    dt_s: float,
    wind: np.ndarray | None = None,
    track_course=True,
) -> State:
    """Advance every aircraft by ``dt_s`` seconds under command ``cmd``.

    ``wind`` (..., 2) is the air's velocity over the ground (north, east) [m/s];
    None is calm, and then the step is the paper's exactly. In wind, ``psi_c`` is a
    ground course where ``track_course`` (a bool, or an array broadcasting to the
    state) holds, as ArduPlane's navigation and its HEADING_TYPE_COURSE_OVER_GROUND
    fly it: eq. 14's error is taken against the course over the ground. Elsewhere it
    is a heading (HEADING_TYPE_HEADING).

    The command is first saturated to the aircraft's limits: airspeed to
    [v_min, v_max], the climb demand of eq. 11 to +-min(V, climb_max),
    gamma to +-gamma_max, the bank demand of eq. 14 to +-bank_max and the speed
    loop's acceleration to [-decel_max, accel_max]. The terms a profile adds
    (``Gains.energy_share``, ``heading_speed_ref_mps``, ``turn_efficiency``) are
    off at their defaults, which give the paper's equations exactly.
    """
    v = state.v_a
    va_c = _clip(cmd.va_c, limits.v_min_mps, limits.v_max_mps)
    # eq. 13's first-order airspeed loop, its acceleration bounded.
    accel = _clip(gains.k_va * (va_c - v), -limits.decel_max_mps2, limits.accel_max_mps2)
    # eq. 11: V sin(gamma^c) = sat(k_h (h^c - h)); the climb limit tightens the paper's
    # +-V_g, and gives up to a total-energy controller what the speed loop demands.
    accel_energy = np.maximum(v * accel / G, 0.0)  # V dV/dt / g [m/s]
    sink_lim = np.minimum(limits.climb_max_mps, v)
    climb_lim = np.minimum(
        np.maximum(limits.climb_max_mps - gains.energy_share * accel_energy, 0.0), v
    )
    climb_demand = _clip(gains.k_h * (cmd.h_c - state.h), -sink_lim, climb_lim)
    gamma_c = _clip(np.arcsin(climb_demand / v), -limits.gamma_max_rad, limits.gamma_max_rad)
    # eq. 14: (g / V) tan(phi^c) = k_psi (psi^c - psi), heading error wrapped (erratum 8).
    flown = state.psi if wind is None else np.where(track_course, _course(state, wind), state.psi)
    turn_demand = gains.k_psi * wrap_pi(cmd.psi_c - flown)
    v_turn = np.where(gains.heading_speed_ref_mps > 0, gains.heading_speed_ref_mps, v)
    turn_g = gains.turn_efficiency * G
    phi_c = _clip(
        np.arctan(turn_demand * v_turn / turn_g), -limits.bank_max_rad, limits.bank_max_rad
    )

    # eq. 15: roll PD; the bank is held inside its limit (no overshoot past it).
    phi_ddot = gains.kp_phi * (phi_c - state.phi) - gains.kd_phi * state.phi_dot
    phi_dot = state.phi_dot + dt_s * phi_ddot
    phi = state.phi + dt_s * phi_dot
    inside = np.abs(phi) <= limits.bank_max_rad
    phi = _clip(phi, -limits.bank_max_rad, limits.bank_max_rad)
    phi_dot = phi_dot * inside
    # eq. 13 and 12: first-order airspeed and flight-path-angle loops.
    v_a = _clip(v + dt_s * accel, limits.v_min_mps, limits.v_max_mps)
    gamma = _clip(
        state.gamma + dt_s * gains.k_gamma * (gamma_c - state.gamma),
        -limits.gamma_max_rad,
        limits.gamma_max_rad,
    )
    sin_gamma = np.sin(gamma)
    # The climb limit at the new airspeed; arcsin only where it binds (it rarely does).
    over = np.abs(v_a * sin_gamma) > limits.climb_max_mps
    if over.any():
        capped = np.copysign(np.broadcast_to(limits.climb_max_mps, over.shape)[over], gamma[over])
        sin_gamma[over] = capped / v_a[over]
        gamma[over] = np.arcsin(sin_gamma[over])
    # eq. 10: coordinated turn (at the profile's turn efficiency).
    psi = wrap_pi(state.psi + dt_s * turn_g * np.tan(phi) / v_a)
    # eq. 7-9 with the new speed and angles (semi-implicit Euler).
    # |gamma| <= 15 deg, so cos(gamma) > 0: sqrt is exact to rounding and 5x cheaper.
    horizontal = v_a * np.sqrt(1.0 - sin_gamma * sin_gamma)
    v_n, v_e = horizontal * np.cos(psi), horizontal * np.sin(psi)
    if wind is not None:
        v_n, v_e = v_n + wind[..., 0], v_e + wind[..., 1]
    return State(
        p_n=state.p_n + dt_s * v_n,
        p_e=state.p_e + dt_s * v_e,
        p_d=state.p_d - dt_s * v_a * sin_gamma,
        v_a=v_a,
        psi=psi,
        gamma=gamma,
        phi=phi,
        phi_dot=phi_dot,
    )


def _course(state: State, wind: np.ndarray) -> np.ndarray:
    """The course over the ground [rad] of an air-relative state in ``wind`` (..., 2)."""
    horizontal = state.v_a * np.cos(state.gamma)
    return np.arctan2(
        horizontal * np.sin(state.psi) + wind[..., 1], horizontal * np.cos(state.psi) + wind[..., 0]
    )


def _clip(x, lo, hi):
    """np.clip, but as minimum/maximum: 3x faster on numpy 1.26 for small arrays."""
    return np.minimum(np.maximum(x, lo), hi)
