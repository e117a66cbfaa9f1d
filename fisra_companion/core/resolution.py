"""The CA controller (paper eq. 32-38, SPEC §6 erratum 4) and multi-threat
command selection. Pure, vectorised over ownship-intruder pairs.

Angles in radians, NED metres and m/s; the FIS speaks degrees at its edge.
"""

from __future__ import annotations

import numpy as np

from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import Command, Limits
from fisra_companion.core.geometry import Relative, h_frame, relative_bearing


def fis_inputs(
    rel: Relative, own_psi, int_vel_ned, desired_psi, dh_target_m
) -> dict[str, np.ndarray]:
    """The FIS tree's inputs (configs/fis/*.yaml ``inputs``) for each pair.

    ``v_x_mps`` is the horizontal closure V_x (SPEC §6 erratum 5: FIS-A uses
    V_x, not V_z); ``v_z_mps`` is the vertical closure, positive closing.
    """
    int_track = np.arctan2(int_vel_ned[..., 1], int_vel_ned[..., 0])
    return {
        "bearing_deg": np.degrees(relative_bearing(rel, own_psi)),
        "rel_heading_deg": np.degrees(wrap_pi(int_track - own_psi)),
        "desired_turn_deg": np.degrees(wrap_pi(desired_psi - own_psi)),
        "d_h_m": rel.d_h_m,
        "v_x_mps": rel.v_x_mps,
        "dh_target_m": dh_target_m,
        "d_v_m": rel.d_v_m,
        "abs_d_v_m": np.abs(rel.d_v_m),
        "v_z_mps": rel.v_zc_mps,
    }


def ca_command(
    rel: Relative, ref_psi, ref_h, int_vel_ned, fis_out: dict[str, np.ndarray]
) -> Command:
    """[psi^c h^c V_a^c] from the FIS outputs (eq. 32-38), before limits.

    - psi^c = psi + W_h dpsi_ca (eq. 32), h^c = h + W_v dh_ca (eq. 33), W_v = 1 - W_h,
      where psi and h [rad, m] are ``ref_psi`` and ``ref_h``: the paper's are the
      ownship's own, the default the desired command's (docs/errata.md, "the FIS's
      reference");
    - V_x^ca = V_x + W_h dV_x,ca, V_z^ca = V_z + W_v dV_z,ca, V_y^ca = V_y (eq. 34-35);
    - V_o/i^c = (C_NED^H)^T [V_x^ca V_y^ca V_z^ca] (eq. 36); V_o^c = V_o/i^c + V_i and
      V_a^c = |V_o^c| (eq. 37-38 with erratum 4's superscripts).
    The FIS's dV_z is a change of vertical *closure*; it becomes a change of the
    down component by the sign of d_v.
    """
    w_h = np.clip(fis_out["w_h"], 0.0, 1.0)
    w_v = 1.0 - w_h
    psi_c = wrap_pi(ref_psi + w_h * np.radians(fis_out["dpsi_ca_deg"]))
    h_c = ref_h + w_v * fis_out["dh_ca_m"]
    v_x = rel.v_x_mps + w_h * fis_out["dvx_ca_mps"]
    v_z = rel.v_z_mps + w_v * np.sign(rel.d_v_m) * fis_out["dvz_ca_mps"]
    v_h = np.stack([v_x, rel.v_y_mps, v_z], -1)
    v_rel_ned = np.einsum("...ji,...j->...i", h_frame(rel.bearing_rad), v_h)  # C^T v
    v_own = v_rel_ned + int_vel_ned
    return Command(psi_c=psi_c, h_c=h_c, va_c=np.sqrt((v_own * v_own).sum(-1)))


# A straight-line prediction looks this far ahead at least (and to the horizontal CPA
# if that is later), sampled at PREDICTION_SAMPLES + 1 times plus the CPA itself [s].
PREDICTION_HORIZON_S = 30.0
PREDICTION_SAMPLES = 20
_GRID = np.linspace(0.0, 1.0, PREDICTION_SAMPLES + 1)  # built once: predicted_miss runs often


def predicted_miss(
    own_pos, cand_vel, int_pos, int_vel, dmod_m: float, zthr_m: float, dz_max_m=None
) -> np.ndarray:
    """Normalised straight-line miss of a candidate ownship velocity against an
    intruder: the least over time of max(h / DMOD, v / ZTHR) (>= 1 is clear), from
    now to the horizontal CPA or PREDICTION_HORIZON_S, whichever is later.

    The horizontal CPA alone is not enough: a pair flying parallel, or one
    overtaking the other slowly, has its horizontal CPA now, and an ownship that
    climbs back toward its level after passing under it meets it later (release
    6's evaluation: an NMAC at 30 m vertical, with the intruder 80 m ahead).
    With ``dz_max_m``, the ownship's climb or descent stops after that height change
    (a height command's level-off). Broadcasts (..., 3) NED arrays [m, m/s]."""
    d = int_pos - own_pos
    v = int_vel - cand_vel
    (dn, de, dd), (vn, ve, vd) = (np.moveaxis(x, -1, 0)[..., None] for x in (d, v))  # (..., 1)
    speed2 = (vn * vn + ve * ve)[..., 0]
    closing = -(dn * vn + de * ve)[..., 0]
    t_cpa = np.maximum(np.where(speed2 > 1e-9, closing / np.maximum(speed2, 1e-9), 0.0), 0.0)
    t = np.concatenate(
        [t_cpa[..., None], np.maximum(t_cpa, PREDICTION_HORIZON_S)[..., None] * _GRID], -1
    )
    # In place where it can be: the prediction is the decision's main cost.
    h = np.hypot(dn + vn * t, de + ve * t)
    z = dd + vd * t
    if dz_max_m is not None:
        climb = cand_vel[..., None, 2] * t  # the ownship's own height change, down positive
        dz = np.asarray(dz_max_m)[..., None]
        z += climb
        z -= np.clip(climb, -dz, dz, out=climb)
    h /= dmod_m
    z = np.abs(z, out=z)
    z /= zthr_m
    return np.maximum(h, z, out=h).min(-1)


def flyable_climb(v_air_mps, limits: Limits) -> np.ndarray:
    """The climb rate [m/s] an aircraft at airspeed ``v_air_mps`` can hold: the climb
    limit, or the flight-path-angle limit at that speed, V sin(gamma_max), whichever
    binds first (eq. 11-12's saturations, as ``core.dynamics.step`` flies them)."""
    return np.minimum(limits.climb_max_mps, v_air_mps * np.sin(limits.gamma_max_rad))


def climb_speed(v_mps, limits: Limits, offset_mps=0.0) -> np.ndarray:
    """The airspeed [m/s] at which an aircraft flying at ``v_mps`` climbs or descends
    fastest without slowing down: the speed at which the flight-path-angle limit
    stops binding, V sin(gamma_max) = climb_max (``flyable_climb``), within
    [``v_mps``, v_max]. Faster than that buys no climb; where the climb limit already
    binds it is ``v_mps`` itself. ``offset_mps``: speeds and the limits' speed bounds
    are in a frame this much above the air's (``core.wind.ground_frame``)."""
    best = np.asarray(limits.climb_max_mps) / np.sin(limits.gamma_max_rad) + offset_mps
    return np.minimum(np.maximum(best, v_mps), limits.v_max_mps)


def command_velocity(cmd: Command, own_h, k_h: float, climb_max_mps, offset_mps=0.0) -> np.ndarray:
    """The NED velocity a command asks for, for CPA prediction: airspeed along
    psi^c and the climb rate of eq. 11 toward h^c, within +-``climb_max_mps`` (the
    climb the aircraft can hold, ``flyable_climb``).

    ``offset_mps``: where the decision reasons over the ground (``core.wind``), its
    speeds are ground speeds, this much above the airspeeds. The climb comes out of
    the airspeed, the wind adds the offset to what is left: a UAV at 16 m/s in a
    7 m/s headwind, climbing at 4 m/s, covers 15.5 - 7 = 8.5 m/s over the ground, not
    the 8.1 m/s of a 9 m/s "airspeed". 0 (calm) is the plain split."""
    air = np.maximum(cmd.va_c - offset_mps, 0.0)
    climb = np.clip(k_h * (cmd.h_c - own_h), -climb_max_mps, climb_max_mps)
    climb = np.clip(climb, -air, air)
    horizontal = np.sqrt(np.maximum(air**2 - climb**2, 0.0)) + offset_mps
    return np.stack([horizontal * np.cos(cmd.psi_c), horizontal * np.sin(cmd.psi_c), -climb], -1)


def command_miss(
    own_pos, own_h, cmd: Command, int_pos, int_vel, k_h: float, climb_max_mps, dmod_m, zthr_m,
    offset_mps=0.0,
) -> np.ndarray:  # fmt: skip
    """``predicted_miss`` of flying ``cmd``: its velocity (``command_velocity``), the
    climb or descent levelling off at h^c. Every argument broadcasts as in
    ``predicted_miss``; ``own_h``, ``cmd`` and ``climb_max_mps`` have its shape less
    the vector axis, as ``offset_mps`` (``command_velocity``)."""
    vel = command_velocity(cmd, own_h, k_h, climb_max_mps, offset_mps)
    dz = np.abs(cmd.h_c - own_h)
    return predicted_miss(own_pos, vel, int_pos, int_vel, dmod_m, zthr_m, dz)
