"""Relative geometry of ownship-intruder pairs (paper eq. 20-27) and
straight-line closest point of approach.

Every function takes NED arrays of shape (..., 3) (positions [m], velocities
[m/s]) and works elementwise over the leading axes: pairs, or (encounters,
ownship, intruder) by broadcasting.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisra_companion.core.angles import wrap_pi

_EPS = 1e-9


@dataclass(frozen=True)
class Relative:
    """Ownship-relative geometry of an intruder; every field (...,)."""

    d_h_m: np.ndarray  # horizontal distance, eq. 24
    d_v_m: np.ndarray  # p_di - p_do, intruder below positive, eq. 25
    bearing_rad: np.ndarray  # psi_oi: absolute bearing to the intruder, eq. 22
    v_x_mps: np.ndarray  # horizontal closure rate, positive closing, eq. 27
    v_y_mps: np.ndarray  # across-line-of-sight component of V_o/i, eq. 27
    v_z_mps: np.ndarray  # down component of V_o/i = V_own - V_int, eq. 27
    v_zc_mps: np.ndarray  # vertical closure rate, positive closing
    tcpa_s: np.ndarray  # horizontal time of closest approach (may be < 0)
    dcpa_m: np.ndarray  # horizontal distance at tcpa
    hmd_m: np.ndarray  # horizontal miss distance: at max(tcpa, 0)

    @property
    def tau_range_s(self) -> np.ndarray:
        """eq. 28: d_h / V_x while closing, else inf."""
        return _tau(self.d_h_m, self.v_x_mps)

    @property
    def tau_vertical_s(self) -> np.ndarray:
        """eq. 29: |d_v| / vertical closure while closing, else inf."""
        return _tau(np.abs(self.d_v_m), self.v_zc_mps)


def _tau(distance, closure):
    closing = closure > _EPS
    return np.where(closing, distance / np.where(closing, closure, 1.0), np.inf)


def _tcpa(d, rel_v_h):
    """Horizontal CPA time [s] of the straight-line relative motion: ``d`` ownship ->
    intruder, ``rel_v_h`` the intruder's horizontal velocity relative to the ownship."""
    speed2 = (rel_v_h**2).sum(-1)
    moving = speed2 > _EPS
    return np.where(moving, -(d[..., :2] * rel_v_h).sum(-1) / np.where(moving, speed2, 1.0), 0.0)


def tcpa(own_pos, own_vel, int_pos, int_vel) -> np.ndarray:
    """``relative(...).tcpa_s`` alone, for where nothing else of it is needed."""
    return _tcpa(int_pos - own_pos, -(own_vel - int_vel)[..., :2])


def relative(own_pos, own_vel, int_pos, int_vel) -> Relative:
    """Geometry of the intruder relative to the ownship (NED, SI)."""
    d = int_pos - own_pos  # ownship -> intruder
    v = own_vel - int_vel  # V_o/i, eq. 20
    d_h = np.hypot(d[..., 0], d[..., 1])
    bearing = np.arctan2(d[..., 1], d[..., 0])
    c, s = np.cos(bearing), np.sin(bearing)
    v_x = c * v[..., 0] + s * v[..., 1]  # eq. 26-27: rotate by psi_oi about Down
    v_y = -s * v[..., 0] + c * v[..., 1]
    d_v = d[..., 2]
    v_zc = np.sign(d_v) * v[..., 2]
    rel_v_h = -v[..., :2]
    tcpa = _tcpa(d, rel_v_h)
    at_cpa = d[..., :2] + rel_v_h * tcpa[..., None]
    dcpa = np.hypot(at_cpa[..., 0], at_cpa[..., 1])
    ahead = np.maximum(tcpa, 0.0)[..., None]
    at_hmd = d[..., :2] + rel_v_h * ahead
    return Relative(
        d_h_m=d_h,
        d_v_m=d_v,
        bearing_rad=bearing,
        v_x_mps=v_x,
        v_y_mps=v_y,
        v_z_mps=v[..., 2],
        v_zc_mps=v_zc,
        tcpa_s=tcpa,
        dcpa_m=dcpa,
        hmd_m=np.hypot(at_hmd[..., 0], at_hmd[..., 1]),
    )


def relative_bearing(rel: Relative, own_psi) -> np.ndarray:
    """Bearing of the intruder from the ownship's nose, (-pi, pi], right positive."""
    return wrap_pi(rel.bearing_rad - own_psi)


def h_frame(bearing_rad) -> np.ndarray:
    """C_NED^H of eq. 26, shape (..., 3, 3)."""
    c, s = np.cos(bearing_rad), np.sin(bearing_rad)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack(
        [np.stack([c, s, z], -1), np.stack([-s, c, z], -1), np.stack([z, z, o], -1)], -2
    )
