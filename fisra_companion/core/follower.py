"""Target follower (paper §2.3, eq. 16-19) with SPEC §6 erratum 2.

Units: NED metres, radians, m/s. Elementwise over any array shape.
"""

from __future__ import annotations

import numpy as np

from fisra_companion.core.dynamics import Command, Limits, State


def speed_gain(v_opt_mps, start_slant_m):
    """k_{V_a^d} = V_opt / d_slant0 of eq. 18 [1/s]; d_slant0 is floored at 1 m."""
    return np.asarray(v_opt_mps, dtype=float) / np.maximum(start_slant_m, 1.0)


def slant_to_target(state: State, target_ned: np.ndarray) -> np.ndarray:
    """3-D distance from each aircraft to its target [m]; ``target_ned`` is (..., 3)."""
    return np.sqrt(
        (target_ned[..., 0] - state.p_n) ** 2
        + (target_ned[..., 1] - state.p_e) ** 2
        + (target_ned[..., 2] - state.p_d) ** 2
    )


def desired(state: State, target_ned: np.ndarray, k_vad: np.ndarray, limits: Limits) -> Command:
    """Desired [psi^d h^d V_a^d] toward the target.

    - psi^d (eq. 16) is the bearing to the target, via ``arctan2`` so that every
      quadrant is right;
    - h^d = -p_dT (the target height);
    - V_a^d = k_{V_a^d} d_slant (erratum 2: the paper's eq. 19 subtracts
      d_slant0 and is never positive), clamped to [v_min, v_max] because a
      fixed-wing cannot slow to zero.
    """
    psi_d = np.arctan2(target_ned[..., 1] - state.p_e, target_ned[..., 0] - state.p_n)
    h_d = -target_ned[..., 2] + np.zeros_like(state.p_d)
    va_d = np.clip(k_vad * slant_to_target(state, target_ned), limits.v_min_mps, limits.v_max_mps)
    return Command(psi_c=psi_d, h_c=h_d, va_c=va_d)


def height_to_target(state: State, target_ned: np.ndarray) -> np.ndarray:
    """Delta h_T = -(p_dT - p_dA) of eq. 17: target height above ownship [m]."""
    return -(target_ned[..., 2] - state.p_d)
