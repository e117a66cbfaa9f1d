"""Angle helpers shared by every equation that compares headings."""

import numpy as np


def wrap_pi(angle_rad):
    """Wrap an angle to (-pi, pi] [rad] (SPEC §6 erratum 8)."""
    # ceil, not mod: numpy's ceil is SIMD, its mod is a scalar loop 15x slower.
    return angle_rad - 2.0 * np.pi * np.ceil((angle_rad - np.pi) / (2.0 * np.pi))


def wrap_2pi(angle_rad):
    """Wrap an angle to [0, 2 pi) [rad]; the range MAVLink headings use."""
    return np.mod(angle_rad, 2.0 * np.pi)
